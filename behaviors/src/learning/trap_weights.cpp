#include "trot/behaviors/trap_weights.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "trot/framework/field_model.hpp"

namespace trot::learning {
namespace {
constexpr const char* kMagic = "trot-trap-weights";

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw WeightsError(path + ": cannot open the trap weights file");
  }
  // The next line, split off its first word, which must be `key`.
  std::istringstream next(const std::string& what) {
    std::string text;
    if (!std::getline(in_, text)) fail("the file ends where " + what + " should be");
    ++line_;
    return std::istringstream(text);
  }
  bool atEnd() {
    std::string text;
    while (std::getline(in_, text)) {
      ++line_;
      if (text.find_first_not_of(" \t\r") != std::string::npos) return false;
    }
    return true;
  }
  std::istringstream expect(const std::string& key) {
    std::istringstream words = next("line '" + key + "'");
    std::string word;
    words >> word;
    if (word != key) fail("expected '" + key + "', found '" + word + "'");
    return words;
  }
  template <typename T>
  T value(std::istringstream& words, const std::string& field) {
    T v{};
    if (!(words >> v)) fail(field + ": not a number");
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw WeightsError(path_ + ":" + std::to_string(line_) + ": " + what);
  }

 private:
  std::string path_;
  std::ifstream in_;
  int line_ = 0;
};

void matchInt(Reader& r, const std::string& field, long long want) {
  auto words = r.expect(field);
  const auto got = r.value<long long>(words, field);
  if (got != want)
    r.fail(field + " is " + std::to_string(got) + ", the learner's tile coding has " + std::to_string(want));
}

void matchRow(Reader& r, const std::string& field, const TileCoding& c, const std::array<double, kMaxStateDims>& want) {
  auto words = r.expect(field);
  for (int d = 0; d < c.dims; ++d) {
    const double got = r.value<double>(words, field);
    const double w = want[static_cast<std::size_t>(d)];
    if (std::abs(got - w) > 1e-9 * std::max(1.0, std::abs(w)))
      r.fail(field + "[" + std::to_string(d) + "] is " + std::to_string(got) + ", the learner's tile coding has " +
             std::to_string(w));
  }
}

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

void writeRow(std::ostream& out, const char* key, const TileCoding& c, const std::array<double, kMaxStateDims>& row) {
  out << key;
  for (int d = 0; d < c.dims; ++d) out << ' ' << row[static_cast<std::size_t>(d)];
  out << '\n';
}
}  // namespace

std::string defaultTrapWeightsPath() { return dataPath("trap/trained.weights"); }

std::uint64_t weightsChecksum(std::span<const float> weights) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const float w : weights) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(w);
    for (int byte = 0; byte < 4; ++byte) {
      h ^= (bits >> (8 * byte)) & 0xFFU;
      h *= 0x100000001b3ULL;
    }
  }
  return h;
}

void saveTrapWeights(const std::string& path, const TileCoding& c, std::span<const float> weights) {
  if (weights.size() != c.memory)
    throw WeightsError(path + ": " + std::to_string(weights.size()) + " weights for memory " +
                       std::to_string(c.memory));
  std::ofstream out(path);
  if (!out) throw WeightsError(path + ": cannot write the trap weights file");
  out.precision(17);
  out << kMagic << ' ' << kTrapWeightsVersion << "\ntilings " << c.tilings << "\ndims " << c.dims << '\n';
  writeRow(out, "low", c, c.low);
  writeRow(out, "high", c, c.high);
  writeRow(out, "width", c, c.width);
  out << "memory " << c.memory << "\nchecksum " << hex(weightsChecksum(weights)) << "\nweights\n";
  char text[32];
  for (const float w : weights) {
    std::snprintf(text, sizeof text, "%.9g\n", static_cast<double>(w));  // 9 digits: every float exactly
    out << text;
  }
  if (!out) throw WeightsError(path + ": writing the trap weights file failed");
}

void loadTrapWeights(const std::string& path, const TileCoding& c, std::span<float> out) {
  Reader r(path);
  {
    auto words = r.expect(kMagic);
    const int version = r.value<int>(words, "version");
    if (version != kTrapWeightsVersion)
      r.fail("version " + std::to_string(version) + " is not supported (this build reads " +
             std::to_string(kTrapWeightsVersion) + ")");
  }
  matchInt(r, "tilings", c.tilings);
  matchInt(r, "dims", c.dims);
  matchRow(r, "low", c, c.low);
  matchRow(r, "high", c, c.high);
  matchRow(r, "width", c, c.width);
  matchInt(r, "memory", c.memory);
  if (out.size() != c.memory)
    r.fail("memory " + std::to_string(c.memory) + " but the learner holds " + std::to_string(out.size()) + " weights");
  std::string checksum;
  {
    auto words = r.expect("checksum");
    if (!(words >> checksum) || checksum.size() != 16) r.fail("checksum: not 16 hex digits");
  }
  r.expect("weights");
  std::vector<float> w(c.memory);  // loading is start-up work, not the decision loop
  for (std::size_t i = 0; i < w.size(); ++i) {
    auto words = r.next("weight " + std::to_string(i) + " of " + std::to_string(c.memory));
    double v = 0.0;  // read as double: the smallest floats would underflow a float read
    if (!(words >> v) || !std::isfinite(v) || std::abs(v) > 3.4e38)
      r.fail("weight " + std::to_string(i) + ": not a finite number");
    w[i] = static_cast<float>(v);
  }
  if (!r.atEnd()) r.fail("more than " + std::to_string(c.memory) + " weights (memory)");
  if (hex(weightsChecksum(w)) != checksum)
    r.fail("checksum " + checksum + " does not match the weights (" + hex(weightsChecksum(w)) +
           "): the file is damaged or was edited");
  std::copy(w.begin(), w.end(), out.begin());
}

}  // namespace trot::learning
