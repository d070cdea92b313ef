#include "colortable_confusion.hpp"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "trot/representations/symbolic_color.hpp"

namespace trot::tools {
namespace {
using vision::ColorConfusion;

std::string rowName(std::size_t row) { return row == 0 ? "background" : std::string(kSymbolicColorNames[row]); }
std::string columnName(std::size_t column) { return column == 0 ? "none" : std::string(kSymbolicColorNames[column]); }

double share(std::uint64_t part, std::uint64_t whole) {
  return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
}
}  // namespace

nlohmann::json confusionJson(const ColorConfusion& c) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t r = 0; r < ColorConfusion::kSize; ++r) {
    const std::uint64_t total = c.rowTotal(r);
    if (total == 0) continue;
    nlohmann::json row = {{"pixels", total}, {"multi", share(c.multi[r], total)}};
    for (std::size_t k = 0; k < ColorConfusion::kSize; ++k)
      if (c.counts[r][k] != 0) row[columnName(k)] = share(c.counts[r][k], total);
    out[rowName(r)] = row;
  }
  return out;
}

std::string confusionText(const ColorConfusion& c) {
  std::string text = "label \\ table (% of the label's pixels)\n";
  char cell[32];
  std::snprintf(cell, sizeof cell, "%-11s", "");
  text += cell;
  for (std::size_t k = 0; k < ColorConfusion::kSize; ++k) {
    std::snprintf(cell, sizeof cell, "%11s", columnName(k).c_str());
    text += cell;
  }
  text += "      multi\n";
  for (std::size_t r = 0; r < ColorConfusion::kSize; ++r) {
    const std::uint64_t total = c.rowTotal(r);
    if (total == 0) continue;
    std::snprintf(cell, sizeof cell, "%-11s", rowName(r).c_str());
    text += cell;
    for (std::size_t k = 0; k < ColorConfusion::kSize; ++k) {
      std::snprintf(cell, sizeof cell, "%11.2f", 100.0 * share(c.counts[r][k], total));
      text += cell;
    }
    std::snprintf(cell, sizeof cell, "%11.2f\n", 100.0 * share(c.multi[r], total));
    text += cell;
  }
  return text;
}

void writeConfusionPng(const ColorConfusion& c, const std::string& path) {
  constexpr int kCell = 66;
  constexpr int kLabel = 96;
  const int n = static_cast<int>(ColorConfusion::kSize);
  cv::Mat image(kLabel + n * kCell, kLabel + n * kCell, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto text = [&](const std::string& s, int x, int y, const cv::Scalar& colour) {
    cv::putText(image, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.34, colour, 1, cv::LINE_AA);
  };
  text("label \\ table", 4, 16, {0, 0, 0});
  for (int k = 0; k < n; ++k) {
    text(columnName(static_cast<std::size_t>(k)), kLabel + k * kCell + 3, kLabel - 8, {0, 0, 0});
    text(rowName(static_cast<std::size_t>(k)), 4, kLabel + k * kCell + kCell / 2 + 4, {0, 0, 0});
  }
  for (std::size_t r = 0; r < ColorConfusion::kSize; ++r) {
    const std::uint64_t total = c.rowTotal(r);
    for (std::size_t k = 0; k < ColorConfusion::kSize; ++k) {
      const double s = share(c.counts[r][k], total);
      // The diagonal in green shades, the rest in red: a mistake stands out however small.
      const auto level = static_cast<int>(255.0 * (1.0 - std::min(1.0, s * (r == k ? 1.0 : 5.0))));
      const cv::Scalar fill = total == 0 ? cv::Scalar(230, 230, 230)
                              : r == k   ? cv::Scalar(level, 255, level)
                                         : cv::Scalar(level, level, 255);
      const cv::Point corner(kLabel + static_cast<int>(k) * kCell, kLabel + static_cast<int>(r) * kCell);
      cv::rectangle(image, corner, corner + cv::Point(kCell - 1, kCell - 1), fill, cv::FILLED);
      cv::rectangle(image, corner, corner + cv::Point(kCell - 1, kCell - 1), {180, 180, 180}, 1);
      if (total != 0 && c.counts[r][k] != 0) {
        char value[16];
        std::snprintf(value, sizeof value, "%.1f", 100.0 * s);
        text(value, corner.x + 6, corner.y + kCell / 2 + 4, {0, 0, 0});
      }
    }
  }
  if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the confusion picture");
}

}  // namespace trot::tools
