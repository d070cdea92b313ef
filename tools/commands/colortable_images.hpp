#pragma once
// Labelled image sets for `trot colortable` and frames for `trot detect`: PNG reading, the
// NAME.png / NAME.labels.png convention and the checks on masks.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "trot/vision/color_table.hpp"

namespace trot::tools {

struct LabelledImage {
  std::string path;
  std::string labelsPath;
  cv::Mat yuv;     // CV_8UC3, channels Y, U, V
  cv::Mat labels;  // CV_8UC1, SymbolicColor codes, 0 unlabelled, 10 background (vision::kBackgroundLabel)
};

// Training images of a folder, sorted by name: every *.png that is not a *.labels.png.
std::vector<std::string> listImages(const std::string& dir);
// The mask of DIR/NAME.png: LABELDIR/NAME.labels.png (LABELDIR defaults to DIR).
std::string labelsPathFor(const std::string& imagePath, const std::string& labelsDir);

// Reads a PNG as Y, U, V: converted from colour with OpenCV's BGR to YUV, or, with yuvPng,
// taken as it is (the channels cv::imread returns are Y, U, V; a YUV cv::Mat written with
// cv::imwrite reads back that way). Throws std::runtime_error naming the file.
cv::Mat readYuvPng(const std::string& path, bool yuvPng);
// Reads and checks a mask: 8-bit, one channel, `size`, values 0..10. Throws naming the file
// and the first bad pixel.
cv::Mat readLabels(const std::string& path, const cv::Size& size);
LabelledImage readLabelledImage(const std::string& imagePath, const std::string& labelsDir, bool yuvPng);

// YUV (CV_8UC3) to YUYV: the two pixels of a pair share the mean of their U and V.
std::vector<std::uint8_t> toYuyv(const cv::Mat& yuv);
// YUYV back to a BGR picture (for drawing).
cv::Mat yuyvToBgr(const std::uint8_t* yuyv, int width, int height);

// BGR display colour of a symbolic colour, and of a table cell's mask (its first colour, tinted
// magenta when the cell has several; grey when none), for the diagnostic pictures.
cv::Vec3b displayColor(SymbolicColor c);
cv::Vec3b displayMask(vision::ColorMask m);

// Camera picture | the table's classification | the labels (label codes), side by side, `scale`x.
cv::Mat classificationStrip(const std::uint8_t* yuyv, const std::uint8_t* labels, int width, int height,
                            const vision::ColorTable& table, int scale);

}  // namespace trot::tools
