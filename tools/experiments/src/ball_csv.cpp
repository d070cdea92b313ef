#include "trot/experiments/ball_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

namespace trot::worldmodel {
namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw BallCsvError(source + ":" + std::to_string(line) + ": " + what);
}

double parseCoordinate(std::string_view field, const char* name, const std::string& source, std::size_t line) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size())
    fail(source, line, std::string(name) + ": '" + std::string(field) + "' is not a number (mm, or empty when not seen)");
  if (!std::isfinite(value) || std::fabs(value) > kBallCsvMaxMm)
    fail(source, line, std::string(name) + ": " + std::string(field) + " is out of range (allowed -1e6..1e6 mm)");
  return value;
}
}  // namespace

std::vector<BallObservationRow> parseBallCsv(const std::string& text, const std::string& sourceName) {
  std::vector<BallObservationRow> rows;
  std::size_t lineNumber = 0;
  std::size_t pos = 0;
  bool sawData = false;
  while (pos <= text.size()) {
    const std::size_t newline = text.find('\n', pos);
    const std::size_t end = newline == std::string::npos ? text.size() : newline;
    const std::string_view raw(text.data() + pos, end - pos);
    pos = end + 1;
    ++lineNumber;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') {
      if (newline == std::string::npos) break;
      continue;
    }
    std::string_view fields[4];
    std::size_t count = 0;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      if (count == 3) fail(sourceName, lineNumber, "expected 3 columns frame,x,y, found more");
      fields[count++] = trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (!sawData && fields[0] == "frame") {
      if (count != 3 || fields[1] != "x" || fields[2] != "y") fail(sourceName, lineNumber, "header: expected 'frame,x,y'");
      sawData = true;
      if (newline == std::string::npos) break;
      continue;
    }
    sawData = true;
    if (count != 3) fail(sourceName, lineNumber, "expected 3 columns frame,x,y, found " + std::to_string(count));
    BallObservationRow row;
    const auto [end2, ec] = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), row.frame);
    if (ec != std::errc() || end2 != fields[0].data() + fields[0].size() || row.frame < 0 || row.frame > 1'000'000'000)
      fail(sourceName, lineNumber, "frame: '" + std::string(fields[0]) + "' is not a frame number (allowed 0..1e9)");
    if (!rows.empty() && row.frame <= rows.back().frame)
      fail(sourceName, lineNumber, "frame: " + std::to_string(row.frame) + " does not follow frame " + std::to_string(rows.back().frame) + " (frames must increase)");
    const bool xEmpty = fields[1].empty();
    const bool yEmpty = fields[2].empty();
    if (xEmpty != yEmpty) fail(sourceName, lineNumber, std::string(xEmpty ? "x" : "y") + ": empty while the other coordinate is given (both empty means not seen)");
    if (!xEmpty) {
      const double x = parseCoordinate(fields[1], "x", sourceName, lineNumber);
      const double y = parseCoordinate(fields[2], "y", sourceName, lineNumber);
      row.position = Vec2{static_cast<float>(x), static_cast<float>(y)};
    }
    rows.push_back(row);
    if (newline == std::string::npos) break;
  }
  return rows;
}

std::vector<BallObservationRow> readBallCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BallCsvError(path + ": cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseBallCsv(buffer.str(), path);
}

void writeBallEstimateHeader(std::ostream& out) { out << "frame,x,y,vx,vy\n"; }

void writeBallEstimate(std::ostream& out, std::int64_t frame, const BallEstimate& estimate) {
  out << frame << ',';
  if (estimate.valid)
    out << estimate.position.x << ',' << estimate.position.y << ',' << estimate.velocity.x << ',' << estimate.velocity.y << '\n';
  else
    out << ",,,\n";
}

}  // namespace trot::worldmodel
