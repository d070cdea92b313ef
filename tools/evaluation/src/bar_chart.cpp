#include "trot/evaluation/bar_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace trot::evaluation {
namespace {
constexpr int kWidth = 900;
constexpr int kPanelHeight = 320;
constexpr int kLeft = 60, kRight = 20, kTop = 40, kBottom = 50;
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kGrid(215, 215, 215);

double chartMax(const BarChart& chart) {
  if (chart.yMax > 0.0) return chart.yMax;
  double top = 0.0;
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.values.size(); ++i)
      top = std::max(top, s.values[i] + (i < s.errors.size() ? s.errors[i] : 0.0));
  if (top <= 0.0) return 1.0;
  // A round top: 1, 2 or 5 times a power of ten.
  const double step = std::pow(10.0, std::floor(std::log10(top)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * step >= top) return m * step;
  return 10.0 * step;
}

std::string tick(double v) {
  char text[32];
  std::snprintf(text, sizeof text, v >= 10.0 || v == std::floor(v) ? "%.0f" : "%.3g", v);
  return text;
}

void drawPanel(cv::Mat& image, const BarChart& chart, int y0) {
  const int plotW = kWidth - kLeft - kRight, plotH = kPanelHeight - kTop - kBottom;
  const int base = y0 + kTop + plotH;
  const double top = chartMax(chart);
  cv::putText(image, chart.title, {kLeft, y0 + 24}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kInk, 1, cv::LINE_AA);
  for (int g = 0; g <= 4; ++g) {
    const int y = base - plotH * g / 4;
    cv::line(image, {kLeft, y}, {kLeft + plotW, y}, kGrid, 1);
    cv::putText(image, tick(top * g / 4.0), {6, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk, 1, cv::LINE_AA);
  }
  const int groups = std::max<int>(1, static_cast<int>(chart.labels.size()));
  const int groupW = plotW / groups;
  const int bars = std::max<int>(1, static_cast<int>(chart.series.size()));
  const int barW = std::max(2, (groupW - 8) / bars);
  for (int g = 0; g < groups; ++g) {
    const int gx = kLeft + g * groupW + 4;
    for (int b = 0; b < static_cast<int>(chart.series.size()); ++b) {
      const BarSeries& s = chart.series[static_cast<std::size_t>(b)];
      if (g >= static_cast<int>(s.values.size())) continue;
      const double v = s.values[static_cast<std::size_t>(g)];
      const int h = static_cast<int>(std::lround(plotH * std::clamp(v / top, 0.0, 1.0)));
      const int x = gx + b * barW;
      const cv::Scalar colour(s.bgr[0], s.bgr[1], s.bgr[2]);
      cv::rectangle(image, {x, base - h}, {x + barW - 2, base}, colour, cv::FILLED);
      if (g < static_cast<int>(s.errors.size())) {
        const double e = s.errors[static_cast<std::size_t>(g)];
        const int lo = base - static_cast<int>(std::lround(plotH * std::clamp((v - e) / top, 0.0, 1.0)));
        const int hi = base - static_cast<int>(std::lround(plotH * std::clamp((v + e) / top, 0.0, 1.0)));
        const int cx = x + (barW - 2) / 2;
        cv::line(image, {cx, lo}, {cx, hi}, kInk, 1);
        cv::line(image, {cx - 3, hi}, {cx + 3, hi}, kInk, 1);
      }
    }
    if (g < static_cast<int>(chart.labels.size()))
      cv::putText(image, chart.labels[static_cast<std::size_t>(g)], {gx, base + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  kInk, 1, cv::LINE_AA);
  }
  cv::line(image, {kLeft, base}, {kLeft + plotW, base}, kInk, 1);
  int lx = kLeft;
  for (const BarSeries& s : chart.series) {
    cv::rectangle(image, {lx, base + 30}, {lx + 12, base + 42}, cv::Scalar(s.bgr[0], s.bgr[1], s.bgr[2]), cv::FILLED);
    cv::putText(image, s.name, {lx + 18, base + 41}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
    lx += 30 + 9 * static_cast<int>(s.name.size());
  }
}
}  // namespace

void writeBarCharts(const std::string& path, const std::vector<BarChart>& panels) {
  cv::Mat image(kPanelHeight * std::max<int>(1, static_cast<int>(panels.size())), kWidth, CV_8UC3,
                cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < panels.size(); ++i) drawPanel(image, panels[i], static_cast<int>(i) * kPanelHeight);
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

}  // namespace trot::evaluation
