#pragma once
// The ball observation files of `trot balltrack`: `frame,x,y` in, `frame,x,y,vx,vy` out.
// Empty x and y mean "not seen".
#include <cstdint>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "trot/worldmodel/ball_tracker.hpp"

namespace trot::worldmodel {

class BallCsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BallObservationRow {
  std::int64_t frame = 0;
  std::optional<Vec2> position;
};

// Accepts an optional `frame,x,y` header, blank lines and `#` comments. Frames must increase.
// Throws BallCsvError "NAME:LINE: field: problem (allowed ...)".
std::vector<BallObservationRow> parseBallCsv(const std::string& text, const std::string& sourceName);
std::vector<BallObservationRow> readBallCsv(const std::string& path);

// Largest accepted coordinate magnitude (mm): far beyond any field, small enough to stay exact.
constexpr double kBallCsvMaxMm = 1.0e6;

void writeBallEstimateHeader(std::ostream& out);
void writeBallEstimate(std::ostream& out, std::int64_t frame, const BallEstimate& estimate);

}  // namespace trot::worldmodel
