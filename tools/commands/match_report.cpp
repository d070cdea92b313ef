#include "match_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "match_picture.hpp"

namespace trot::tools {
namespace {
constexpr double kPxPerMm = 0.15;
constexpr double kCellMm = 100.0;
const cv::Scalar kRedTeam(40, 40, 220);
const cv::Scalar kBlueTeam(200, 60, 20);
const cv::Scalar kBall(0, 120, 255);

// The heat map's colours stand for the square root of the time (so that the rarely visited cells
// still show): the scale's labels undo it.
double heatSeconds(double fraction, double peakS) { return peakS * fraction * fraction; }

struct Canvas {
  const FieldModel& field;
  cv::Mat image;
  explicit Canvas(const FieldModel& f) : field(f) {
    const int w = static_cast<int>((f.length + 2 * f.fringeEnd) * kPxPerMm);
    const int h = static_cast<int>((f.width + 2 * f.fringeSide) * kPxPerMm);
    image = cv::Mat(h, w, CV_8UC3, cv::Scalar(60, 140, 40));
  }
  cv::Point px(double x, double y) const {
    return {static_cast<int>(std::lround((x + field.halfLength() + field.fringeEnd) * kPxPerMm)),
            static_cast<int>(std::lround((field.halfWidth() + field.fringeSide - y) * kPxPerMm))};
  }
  void drawField() {
    const cv::Scalar white(255, 255, 255);
    for (const auto& l : field.lines()) cv::line(image, px(l.from.x, l.from.y), px(l.to.x, l.to.y), white, 2);
    cv::circle(image, px(0, 0), static_cast<int>(field.centerCircleDiameter / 2.0 * kPxPerMm), white, 2);
    for (const auto& g : field.goals) {
      const double out = g.x > 0 ? 1.0 : -1.0;
      const cv::Scalar colour = g.colour == SymbolicColor::Yellow ? cv::Scalar(40, 210, 230) : cv::Scalar(230, 170, 80);
      cv::rectangle(image, px(g.x, g.width / 2.0), px(g.x + out * g.depth, -g.width / 2.0), colour, cv::FILLED);
    }
    for (const auto& b : field.beacons)
      cv::circle(image, px(b.position.x, b.position.y), static_cast<int>(field.beaconRadius * kPxPerMm * 2), cv::Scalar(180, 100, 240), cv::FILLED);
  }
};
}  // namespace

void MatchTrack::init(const FieldModel& field) {
  cellsX = static_cast<int>(std::ceil((field.length + 2 * field.fringeEnd) / kCellMm));
  cellsY = static_cast<int>(std::ceil((field.width + 2 * field.fringeSide) / kCellMm));
  heat.assign(static_cast<std::size_t>(cellsX * cellsY), 0);
}

void MatchTrack::addHeat(const FieldModel& field, double x, double y) {
  const int cx = static_cast<int>((x + field.halfLength() + field.fringeEnd) / kCellMm);
  const int cy = static_cast<int>((field.halfWidth() + field.fringeSide - y) / kCellMm);
  if (cx >= 0 && cx < cellsX && cy >= 0 && cy < cellsY) ++heat[static_cast<std::size_t>(cy * cellsX + cx)];
}

void writeFieldPng(const std::string& path, const FieldModel& field, const MatchTrack& track, const sim::World& world,
                   const std::string& title) {
  Canvas c(field);
  c.drawField();
  for (std::size_t i = 1; i < track.samples.size(); ++i)
    cv::line(c.image, c.px(track.samples[i - 1].ballX, track.samples[i - 1].ballY),
             c.px(track.samples[i].ballX, track.samples[i].ballY), kBall, 1, cv::LINE_AA);
  for (int i = 0; i < world.robotCount(); ++i) {
    const auto& r = world.robot(i);
    const cv::Scalar colour = r.team == sim::Uniform::Red ? kRedTeam : kBlueTeam;
    const cv::Point p = c.px(r.x, r.y);
    cv::circle(c.image, p, 12, r.removed ? cv::Scalar(120, 120, 120) : colour, cv::FILLED);
    cv::line(c.image, p, c.px(r.x + 150 * std::cos(r.theta), r.y + 150 * std::sin(r.theta)), cv::Scalar(0, 0, 0), 2);
    cv::putText(c.image, std::to_string(r.player), p + cv::Point(-5, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1);
  }
  cv::circle(c.image, c.px(world.ballX(), world.ballY()), 6, cv::Scalar(0, 120, 255), cv::FILLED);
  cv::imwrite(path, withLegend(c.image, title,
                               {{kRedTeam, "red team"},
                                {kBlueTeam, "blue team"},
                                {cv::Scalar(120, 120, 120), "off the field"},
                                {kBall, "ball's path", true},
                                {kBall, "ball at the end"}}));
}

void writeHeatmapPng(const std::string& path, const FieldModel& field, const MatchTrack& track,
                     const std::string& title, double stepS) {
  Canvas c(field);
  const int peak = std::max(1, *std::max_element(track.heat.begin(), track.heat.end()));
  cv::Mat cells(track.cellsY, track.cellsX, CV_8UC1);
  for (int y = 0; y < track.cellsY; ++y)
    for (int x = 0; x < track.cellsX; ++x)
      cells.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(
          255.0 * std::sqrt(static_cast<double>(track.heat[static_cast<std::size_t>(y * track.cellsX + x)]) / peak));
  cv::Mat big;
  cv::resize(cells, big, c.image.size(), 0, 0, cv::INTER_NEAREST);
  cv::applyColorMap(big, c.image, cv::COLORMAP_JET);
  const cv::Scalar white(255, 255, 255);
  for (const auto& l : field.lines()) cv::line(c.image, c.px(l.from.x, l.from.y), c.px(l.to.x, l.to.y), white, 1);
  const std::string cell = std::to_string(static_cast<int>(kCellMm));
  cv::imwrite(path, withColourScale(c.image, title, cv::COLORMAP_JET, peak * stepS,
                                    "s of play with the ball in a " + cell + " mm cell", heatSeconds));
}

void writeTrackCsv(const std::string& path, const MatchTrack& track, int robots) {
  std::ofstream out(path);
  out << "t_s,ball_x,ball_y";
  for (int i = 0; i < robots; ++i) out << ",r" << i << "_x,r" << i << "_y,r" << i << "_theta";
  out << ",match_time_s,red_score,blue_score\n";
  for (const auto& s : track.samples) {
    out << s.t << "," << s.ballX << "," << s.ballY;
    for (int i = 0; i < robots; ++i)
      for (double v : s.robots[static_cast<std::size_t>(i)]) out << "," << v;
    out << "," << s.matchTime << "," << s.redScore << "," << s.blueScore << "\n";
  }
}

}  // namespace trot::tools
