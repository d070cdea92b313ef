#include "match_picture.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace trot::tools {
namespace {
constexpr int kTitleBand = 34;
constexpr int kFootBand = 40;
constexpr int kMargin = 10;
const cv::Scalar kPaper(255, 255, 255);
const cv::Scalar kInk(30, 30, 30);

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.5) {
  cv::putText(image, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

int textWidth(const std::string& s, double scale = 0.5) {
  int baseline = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
}

// The picture on paper with a title band above and an empty band of `foot` pixels below.
cv::Mat framed(const cv::Mat& picture, const std::string& title, int foot) {
  cv::Mat out(picture.rows + kTitleBand + foot, picture.cols, picture.type(), kPaper);
  picture.copyTo(out(cv::Rect(0, kTitleBand, picture.cols, picture.rows)));
  text(out, title, {kMargin, kTitleBand - 12}, 0.55);
  return out;
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, v >= 10.0 ? "%.0f" : "%.1f", v);
  return s;
}

}  // namespace

cv::Mat withLegend(const cv::Mat& picture, const std::string& title, const std::vector<LegendEntry>& legend) {
  cv::Mat out = framed(picture, title, kFootBand);
  const int y = out.rows - kFootBand / 2;
  int x = kMargin;
  for (const LegendEntry& e : legend) {
    if (e.line)
      cv::line(out, {x, y}, {x + 22, y}, e.colour, 2, cv::LINE_AA);
    else
      cv::circle(out, {x + 11, y}, 7, e.colour, cv::FILLED, cv::LINE_AA);
    text(out, e.text, {x + 28, y + 5});
    x += 28 + textWidth(e.text) + 24;
  }
  return out;
}

cv::Mat withColourScale(const cv::Mat& picture, const std::string& title, int colourMap, double peak,
                        const std::string& unit, double (*fractionToValue)(double fraction, double peak)) {
  cv::Mat out = framed(picture, title, kFootBand + 10);
  const int x0 = kMargin;
  const int width = out.cols - 2 * kMargin - textWidth(unit) - 12;
  const int y0 = out.rows - kFootBand - 4;
  cv::Mat ramp(1, width, CV_8UC1);
  for (int i = 0; i < width; ++i)
    ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(255 * i / std::max(1, width - 1));
  cv::Mat coloured;
  cv::applyColorMap(ramp, coloured, colourMap);
  cv::resize(coloured, coloured, {width, 14}, 0, 0, cv::INTER_NEAREST);
  coloured.copyTo(out(cv::Rect(x0, y0, width, 14)));
  for (int t = 0; t <= 4; ++t) {
    const int x = x0 + (width - 1) * t / 4;
    cv::line(out, {x, y0 + 14}, {x, y0 + 19}, kInk, 1);
    const std::string label = number(fractionToValue(t / 4.0, peak));
    text(out, label, {std::clamp(x - textWidth(label, 0.45) / 2, 0, out.cols - textWidth(label, 0.45)), y0 + 34}, 0.45);
  }
  text(out, unit, {x0 + width + 12, y0 + 12}, 0.5);
  return out;
}

}  // namespace trot::tools
