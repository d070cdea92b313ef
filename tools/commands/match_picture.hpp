#pragma once
// What makes a match picture explain itself: a title band above the field (teams, score, seed,
// length), and below it a legend or a colour scale.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace trot::tools {

struct LegendEntry {
  cv::Scalar colour;
  std::string text;
  bool line = false;  // drawn as a line (a path), else as a dot
};

// `picture` with the title above and the legend below, as one image.
cv::Mat withLegend(const cv::Mat& picture, const std::string& title, const std::vector<LegendEntry>& legend);

// `picture` with the title above and, below, the colour map's scale from 0 to `peak` in `unit`;
// `fractionToValue` maps a position on the scale (0..1, the map's input) to the value shown there.
cv::Mat withColourScale(const cv::Mat& picture, const std::string& title, int colourMap, double peak,
                        const std::string& unit, double (*fractionToValue)(double fraction, double peak));

}  // namespace trot::tools
