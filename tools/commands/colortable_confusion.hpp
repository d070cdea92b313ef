#pragma once
// The confusion table of a colour table on labelled images, as JSON, as text and as a picture.
#include <nlohmann/json.hpp>
#include <string>

#include "trot/vision/color_learning.hpp"

namespace trot::tools {

// {"background": {"pixels": n, "none": share, "orange": share, ..., "multi": share}, ...}: each
// row's shares of its pixels, rows without pixels left out.
nlohmann::json confusionJson(const vision::ColorConfusion& confusion);
// Rows and columns as a fixed-width table of per cent, one row per line.
std::string confusionText(const vision::ColorConfusion& confusion);
// A heat map (row shares), labelled rows and columns, each cell's per cent written in it.
void writeConfusionPng(const vision::ColorConfusion& confusion, const std::string& path);

}  // namespace trot::tools
