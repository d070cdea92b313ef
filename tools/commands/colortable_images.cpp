#include "colortable_images.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "trot/representations/symbolic_color.hpp"
#include "trot/vision/color_learning.hpp"

namespace trot::tools {
namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::vector<std::string> listImages(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a directory");
  std::vector<std::string> images;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && endsWith(name, ".png") && !endsWith(name, ".labels.png"))
      images.push_back(entry.path().string());
  }
  std::sort(images.begin(), images.end());
  return images;
}

std::string labelsPathFor(const std::string& imagePath, const std::string& labelsDir) {
  const std::filesystem::path image(imagePath);
  const std::filesystem::path dir = labelsDir.empty() ? image.parent_path() : std::filesystem::path(labelsDir);
  return (dir / (image.stem().string() + ".labels.png")).string();
}

cv::Mat readYuvPng(const std::string& path, bool yuvPng) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error(path + ": cannot read as an image");
  if (yuvPng) return image;
  cv::Mat yuv;
  cv::cvtColor(image, yuv, cv::COLOR_BGR2YUV);
  return yuv;
}

cv::Mat readLabels(const std::string& path, const cv::Size& size) {
  const cv::Mat labels = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (labels.empty()) throw std::runtime_error(path + ": cannot read the label mask");
  if (labels.type() != CV_8UC1)
    throw std::runtime_error(path + ": label mask must be 8-bit with one channel (got " +
                             std::to_string(labels.channels()) + " channels, depth " + std::to_string(labels.depth()) +
                             ")");
  if (labels.size() != size)
    throw std::runtime_error(path + ": label mask is " + std::to_string(labels.cols) + "x" +
                             std::to_string(labels.rows) + ", the image " + std::to_string(size.width) + "x" +
                             std::to_string(size.height));
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (labels.at<std::uint8_t>(y, x) > vision::kBackgroundLabel)
        throw std::runtime_error(path + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): label " +
                                 std::to_string(labels.at<std::uint8_t>(y, x)) + " out of range [0, " +
                                 std::to_string(vision::kBackgroundLabel) + "]");
  return labels;
}

LabelledImage readLabelledImage(const std::string& imagePath, const std::string& labelsDir, bool yuvPng) {
  LabelledImage li;
  li.path = imagePath;
  li.labelsPath = labelsPathFor(imagePath, labelsDir);
  li.yuv = readYuvPng(imagePath, yuvPng);
  li.labels = readLabels(li.labelsPath, li.yuv.size());
  return li;
}

std::vector<std::uint8_t> toYuyv(const cv::Mat& yuv) {
  const int w = yuv.cols & ~1;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(yuv.rows) * 2);
  std::size_t i = 0;
  for (int y = 0; y < yuv.rows; ++y) {
    const auto* row = yuv.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; x += 2) {
      out[i++] = row[x][0];
      out[i++] = static_cast<std::uint8_t>((row[x][1] + row[x + 1][1] + 1) / 2);
      out[i++] = row[x + 1][0];
      out[i++] = static_cast<std::uint8_t>((row[x][2] + row[x + 1][2] + 1) / 2);
    }
  }
  return out;
}

cv::Mat yuyvToBgr(const std::uint8_t* yuyv, int width, int height) {
  cv::Mat packed(height, width, CV_8UC2, const_cast<std::uint8_t*>(yuyv));
  cv::Mat bgr;
  cv::cvtColor(packed, bgr, cv::COLOR_YUV2BGR_YUYV);
  return bgr;
}

// BGR display colour of a symbolic colour (first of a mask), for the diagnostic overlays.
cv::Vec3b displayColor(SymbolicColor c) {
  switch (c) {
    case SymbolicColor::White:
      return {235, 235, 235};
    case SymbolicColor::Green:
      return {60, 140, 40};
    case SymbolicColor::DarkBlue:
      return {150, 40, 25};
    case SymbolicColor::LightBlue:
      return {230, 170, 80};
    case SymbolicColor::Orange:
      return {10, 120, 255};
    case SymbolicColor::Yellow:
      return {40, 210, 230};
    case SymbolicColor::Red:
      return {40, 30, 205};
    case SymbolicColor::Pink:
      return {175, 100, 240};
    case SymbolicColor::Black:
      return {25, 25, 25};
    default:
      return {90, 90, 90};
  }
}
cv::Vec3b displayMask(vision::ColorMask m) {
  if (m == 0) return {90, 90, 90};
  // Several colours: the first, tinted magenta so multi-label cells stand out.
  for (std::size_t c = 1; c <= kSymbolicColorCount; ++c)
    if (vision::hasColor(m, static_cast<SymbolicColor>(c))) {
      cv::Vec3b v = displayColor(static_cast<SymbolicColor>(c));
      if ((m & (m - 1)) != 0)
        v = {static_cast<std::uint8_t>(v[0] / 2 + 127), static_cast<std::uint8_t>(v[1] / 2),
             static_cast<std::uint8_t>(v[2] / 2 + 127)};
      return v;
    }
  return {90, 90, 90};
}

cv::Mat classificationStrip(const std::uint8_t* yuyv, const std::uint8_t* labels, int width, int height,
                            const vision::ColorTable& table, int scale) {
  cv::Mat classified(height, width, CV_8UC3), labelled(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const auto p = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
      const std::size_t pair = p & ~std::size_t{1};
      classified.at<cv::Vec3b>(y, x) = displayMask(table.lookup(yuyv[p * 2], yuyv[pair * 2 + 1], yuyv[pair * 2 + 3]));
      labelled.at<cv::Vec3b>(y, x) = displayColor(static_cast<SymbolicColor>(labels[p]));
    }
  cv::Mat row;
  cv::hconcat(std::vector<cv::Mat>{yuyvToBgr(yuyv, width, height), classified, labelled}, row);
  cv::resize(row, row, {}, scale, scale, cv::INTER_NEAREST);
  return row;
}

}  // namespace trot::tools
