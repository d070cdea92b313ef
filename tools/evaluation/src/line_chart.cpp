#include "trot/evaluation/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace trot::evaluation {
namespace {
constexpr int kWidth = 640, kHeight = 400;
constexpr int kLeft = 64, kRight = 16, kTop = 36, kBottom = 64;
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kGrid(220, 220, 220);
const std::array<cv::Scalar, 3> kMarkerColour{cv::Scalar(40, 160, 40), cv::Scalar(40, 40, 210),
                                              cv::Scalar(200, 120, 30)};

struct Frame {
  int x0, y0, w, h;
  double xMin, xMax, yMin, yMax;
  cv::Point at(double x, double y) const {
    const double fx = (x - xMin) / std::max(1e-9, xMax - xMin), fy = (y - yMin) / std::max(1e-9, yMax - yMin);
    return {x0 + static_cast<int>(std::lround(w * std::clamp(fx, 0.0, 1.0))),
            y0 + h - static_cast<int>(std::lround(h * std::clamp(fy, 0.0, 1.0)))};
  }
};

std::string tick(double v) {
  char text[32];
  std::snprintf(text, sizeof text, std::abs(v) >= 10.0 || v == std::floor(v) ? "%.0f" : "%.2g", v);
  return text;
}

void text(cv::Mat& image, const std::string& s, cv::Point p, double scale = 0.42) {
  cv::putText(image, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

void drawMarker(cv::Mat& image, cv::Point p, Marker m) {
  const cv::Scalar c = kMarkerColour[static_cast<std::size_t>(m)];
  if (m == Marker::Circle) cv::circle(image, p, 4, c, 1, cv::LINE_AA);
  if (m == Marker::Cross) cv::drawMarker(image, p, c, cv::MARKER_TILTED_CROSS, 8, 1, cv::LINE_AA);
  if (m == Marker::Triangle) cv::drawMarker(image, p, c, cv::MARKER_TRIANGLE_UP, 8, 1, cv::LINE_AA);
}

void drawAxes(cv::Mat& image, const LinePanel& panel, const Frame& f) {
  text(image, panel.title, {f.x0, f.y0 - 14}, 0.5);
  for (int g = 0; g <= 4; ++g) {
    const double vy = panel.yMin + (panel.yMax - panel.yMin) * g / 4.0;
    const double vx = panel.xMin + (panel.xMax - panel.xMin) * g / 4.0;
    const cv::Point py = f.at(panel.xMin, vy), px = f.at(vx, panel.yMin);
    cv::line(image, py, {f.x0 + f.w, py.y}, kGrid, 1);
    cv::line(image, px, {px.x, f.y0}, kGrid, 1);
    text(image, tick(vy), {f.x0 - 44, py.y + 4});
    text(image, tick(vx), {px.x - 10, f.y0 + f.h + 16});
  }
  cv::rectangle(image, {f.x0, f.y0}, {f.x0 + f.w, f.y0 + f.h}, kInk, 1);
  text(image, panel.xLabel, {f.x0 + f.w / 2 - 40, f.y0 + f.h + 34});
  text(image, panel.yLabel, {f.x0 + 6, f.y0 + 16});
}

void drawCurve(cv::Mat& image, const Curve& c, const Frame& f) {
  const cv::Scalar colour(c.bgr[0], c.bgr[1], c.bgr[2]);
  const std::size_t n = std::min(c.x.size(), c.y.size());
  if (c.low.size() >= n && c.high.size() >= n && n > 1) {
    std::vector<cv::Point> band;
    for (std::size_t i = 0; i < n; ++i) band.push_back(f.at(c.x[i], c.high[i]));
    for (std::size_t i = n; i-- > 0;) band.push_back(f.at(c.x[i], c.low[i]));
    cv::Mat overlay = image.clone();
    cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{band}, colour, cv::LINE_AA);
    cv::addWeighted(overlay, 0.25, image, 0.75, 0.0, image);
  }
  for (std::size_t i = 1; i < n; ++i)
    cv::line(image, f.at(c.x[i - 1], c.y[i - 1]), f.at(c.x[i], c.y[i]), colour, 2, cv::LINE_AA);
}

void drawLegend(cv::Mat& image, const LinePanel& panel, const Frame& f) {
  int lx = f.x0;
  const int ly = f.y0 + f.h + 52;
  for (const Curve& c : panel.curves) {
    cv::line(image, {lx, ly - 4}, {lx + 16, ly - 4}, cv::Scalar(c.bgr[0], c.bgr[1], c.bgr[2]), 2);
    text(image, c.name, {lx + 20, ly});
    lx += 34 + 8 * static_cast<int>(c.name.size());
  }
  for (std::size_t m = 0; m < panel.markerNames.size(); ++m) {
    if (panel.markerNames[m].empty()) continue;
    drawMarker(image, {lx + 5, ly - 4}, static_cast<Marker>(m));
    text(image, panel.markerNames[m], {lx + 14, ly});
    lx += 30 + 8 * static_cast<int>(panel.markerNames[m].size());
  }
}

void drawPanel(cv::Mat& image, const LinePanel& panel, int x0, int y0) {
  const Frame f{x0 + kLeft, y0 + kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom, panel.xMin, panel.xMax,
                panel.yMin, panel.yMax};
  drawAxes(image, panel, f);
  for (const Curve& c : panel.curves) drawCurve(image, c, f);
  for (const Point& p : panel.points) drawMarker(image, f.at(p.x, p.y), p.marker);
  drawLegend(image, panel, f);
}
}  // namespace

void writeLinePanels(const std::string& path, const std::vector<LinePanel>& panels, int columns) {
  columns = std::max(1, std::min<int>(columns, static_cast<int>(std::max<std::size_t>(1, panels.size()))));
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  cv::Mat image(kHeight * std::max(1, rows), kWidth * columns, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < panels.size(); ++i)
    drawPanel(image, panels[i], static_cast<int>(i) % columns * kWidth, static_cast<int>(i) / columns * kHeight);
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

}  // namespace trot::evaluation
