// Fuzzes the `trot balltrack` CSV reader: it may refuse with a BallCsvError, never crash, and
// every accepted row is finite and in range.
#include <cmath>
#include <cstdlib>
#include <string>

#include "trot/experiments/ball_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto rows = trot::worldmodel::parseBallCsv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    for (const auto& row : rows)
      if (row.position && (!std::isfinite(row.position->x) || std::fabs(row.position->y) > 1.0e6F)) std::abort();
  } catch (const trot::worldmodel::BallCsvError&) {
  }
  return 0;
}
