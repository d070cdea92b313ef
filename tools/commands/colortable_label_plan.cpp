// trot colortable label-plan: the label-tool session a careful labeller would need to paint given
// labels (the simulator's truth of `trot venue render`), as a script for `trot colortable label
// --script`: a region click wherever one of the tool's regions (the same segmentRegions, the
// same thresholds) is mostly one colour, then brush dabs for what the clicks left, each dab as
// large as fits inside that colour. It counts the actions, so that labelling time can be
// estimated from a stated time per action; the script, run through the tool, gives the masks
// whose agreement with the truth says how good such a session is.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "colortable_images.hpp"
#include "command_registry.hpp"
#include "trot/representations/symbolic_color.hpp"
#include "trot/vision/region_segmentation.hpp"

namespace {
using trot::kSymbolicColorCount;

struct PlanOptions {
  std::string images;
  std::string script;
  bool yuvPng = false;
  double purity = 0.9;   // a region is clicked when this share of it is one colour
  int maxBrush = 20;     // largest brush radius used (the tool's largest)
  double recall = 0.98;  // stop a colour of an image once this share of its pixels has it
  trot::vision::RegionParameters regions;
};

struct Counts {
  int images = 0, colourChoices = 0, regionClicks = 0, brushDabs = 0;
  std::array<int, 3> dabsByRadius{};  // radius 0-3, 4-10, 11-20
  int radiusKeys = 0;                 // [ and ] presses to change the brush radius
  int strokes = 0;                    // dabs in a row of one colour and radius, each touching the last
};

// Labels the plan has painted so far, and the script lines that paint them.
struct Session {
  const cv::Mat& truth;
  cv::Mat painted;
  std::ostream& script;
  Counts& counts;
  std::array<std::int64_t, kSymbolicColorCount + 1> target{};  // per colour, its pixels to reach
  std::array<std::int64_t, kSymbolicColorCount + 1> agreeing{};
  int colour = -1;
  int radius = 2;                    // the tool's starting brush radius
  int lastX = -1000, lastY = -1000;  // the last dab's centre
  bool done(int c) const { return agreeing[static_cast<std::size_t>(c)] >= target[static_cast<std::size_t>(c)]; }
  void paint(int i, int c) {
    const std::uint8_t t = truth.data[i];
    if (t != 0 && painted.data[i] != t && c == t) ++agreeing[t];
    if (t != 0 && painted.data[i] == t && c != t) --agreeing[t];
    painted.data[i] = static_cast<std::uint8_t>(c);
  }
  void choose(int c) {
    if (c == colour) return;
    colour = c;
    ++counts.colourChoices;
    script << "color " << trot::kSymbolicColorNames[static_cast<std::size_t>(c)] << "\n";
  }
};

// Regions mostly of one colour, largest first, while their colour is short of its target.
void clickRegions(Session& s, const std::vector<std::int32_t>& regionOf, int regions, double purity) {
  const int w = s.truth.cols;
  std::vector<std::array<int, kSymbolicColorCount + 1>> votes(static_cast<std::size_t>(regions));
  std::vector<int> firstPixel(static_cast<std::size_t>(regions), -1);
  for (int i = 0; i < s.truth.rows * w; ++i) {
    const auto r = static_cast<std::size_t>(regionOf[static_cast<std::size_t>(i)]);
    ++votes[r][s.truth.data[i]];
    if (firstPixel[r] < 0) firstPixel[r] = i;
  }
  struct Click {
    int colour, pixels, region;
  };
  std::vector<Click> clicks;
  for (std::size_t r = 0; r < votes.size(); ++r) {
    int size = 0;
    for (const int v : votes[r]) size += v;
    for (int c = 1; c <= static_cast<int>(kSymbolicColorCount); ++c)
      if (votes[r][static_cast<std::size_t>(c)] >= purity * size)
        clicks.push_back({c, votes[r][static_cast<std::size_t>(c)], static_cast<int>(r)});
  }
  std::stable_sort(clicks.begin(), clicks.end(), [](const Click& a, const Click& b) { return a.pixels > b.pixels; });
  for (const Click& k : clicks) {
    if (s.done(k.colour)) continue;
    s.choose(k.colour);
    ++s.counts.regionClicks;
    const int first = firstPixel[static_cast<std::size_t>(k.region)];
    s.script << "region " << first % w << " " << first / w << "\n";
    for (int i = 0; i < s.truth.rows * w; ++i)
      if (regionOf[static_cast<std::size_t>(i)] == k.region) s.paint(i, k.colour);
  }
}

// Per pixel of colour c, the largest brush radius (up to `most`) whose disc around it lies
// wholly on c: the distance to the nearest other pixel (the image's outside counts as other).
cv::Mat inscribedRadii(const cv::Mat& truth, int c, int most) {
  cv::Mat mask = truth == c, padded, distance;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat radii(truth.size(), CV_32SC1);
  for (int y = 0; y < truth.rows; ++y)
    for (int x = 0; x < truth.cols; ++x)
      radii.at<int>(y, x) = std::clamp(static_cast<int>(std::ceil(distance.at<float>(y + 1, x + 1))) - 1, -1, most);
  return radii;
}

// Dabs for the truth pixels the clicks did not give their colour, in scan order: for each such
// pixel, the largest disc inside its colour that covers it (the nearest centre of those).
void brushRest(Session& s, int most) {
  for (int c = 1; c <= static_cast<int>(kSymbolicColorCount); ++c) {
    if (cv::countNonZero(s.truth == c) == 0) continue;
    const cv::Mat radii = inscribedRadii(s.truth, c, most);
    for (int y = 0; y < s.truth.rows; ++y)
      for (int x = 0; x < s.truth.cols; ++x) {
        if (s.done(c)) break;
        if (s.truth.at<std::uint8_t>(y, x) != c || s.painted.at<std::uint8_t>(y, x) == c) continue;
        int bestX = x, bestY = y, bestR = 0, bestD2 = 0;
        for (int qy = std::max(0, y - most); qy <= std::min(s.truth.rows - 1, y + most); ++qy)
          for (int qx = std::max(0, x - most); qx <= std::min(s.truth.cols - 1, x + most); ++qx) {
            const int r = radii.at<int>(qy, qx);
            const int d2 = (qx - x) * (qx - x) + (qy - y) * (qy - y);
            if (r < 0 || d2 > r * r) continue;
            if (r > bestR || (r == bestR && d2 < bestD2)) bestX = qx, bestY = qy, bestR = r, bestD2 = d2;
          }
        const bool sameColour = s.colour == c;
        s.choose(c);
        ++s.counts.brushDabs;
        const int reach = 2 * bestR + 1;  // discs this far apart touch: one drag of the brush
        if (!sameColour || bestR != s.radius || std::abs(bestX - s.lastX) > reach || std::abs(bestY - s.lastY) > reach)
          ++s.counts.strokes;
        s.lastX = bestX;
        s.lastY = bestY;
        s.counts.radiusKeys += std::abs(bestR - s.radius);
        s.radius = bestR;
        ++s.counts.dabsByRadius[bestR <= 3 ? 0 : bestR <= 10 ? 1 : 2];
        s.script << "brush " << bestX << " " << bestY << " " << bestR << "\n";
        for (int dy = -bestR; dy <= bestR; ++dy)
          for (int dx = -bestR; dx <= bestR; ++dx)
            if (dx * dx + dy * dy <= bestR * bestR) s.paint((bestY + dy) * s.truth.cols + bestX + dx, c);
      }
  }
}

int plan(const PlanOptions& o) {
  const auto paths = trot::tools::listImages(o.images);
  if (paths.empty()) throw std::runtime_error(o.images + ": no images (*.png)");
  std::ofstream script(o.script);
  if (!script) throw std::runtime_error(o.script + ": cannot write");
  Counts counts;
  std::int64_t truthPixels = 0, agreeing = 0, painted = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto li = trot::tools::readLabelledImage(paths[i], "", o.yuvPng);
    for (int p = 0; p < li.labels.rows * li.labels.cols; ++p)
      if (li.labels.data[p] > kSymbolicColorCount)
        throw std::runtime_error(li.labelsPath + ": pixel " + std::to_string(p) + ": label " +
                                 std::to_string(li.labels.data[p]) + " is no colour (1-9 or 0)");
    std::vector<std::int32_t> regionOf;
    const cv::Mat continuous = li.yuv.clone();
    const int regions = trot::vision::segmentRegions(continuous.data, li.yuv.cols, li.yuv.rows, o.regions, regionOf);
    Session s{li.labels, cv::Mat::zeros(li.labels.size(), CV_8UC1), script, counts};
    for (int c = 1; c <= static_cast<int>(kSymbolicColorCount); ++c)
      s.target[static_cast<std::size_t>(c)] =
          static_cast<std::int64_t>(std::ceil(o.recall * static_cast<double>(cv::countNonZero(li.labels == c))));
    clickRegions(s, regionOf, regions, o.purity);
    brushRest(s, o.maxBrush);
    script << (i + 1 < paths.size() ? "next\n" : "save\nquit\n");
    ++counts.images;
    for (int p = 0; p < li.labels.rows * li.labels.cols; ++p) {
      truthPixels += li.labels.data[p] != 0 ? 1 : 0;
      painted += s.painted.data[p] != 0 ? 1 : 0;
      agreeing += li.labels.data[p] != 0 && s.painted.data[p] == li.labels.data[p] ? 1 : 0;
    }
  }
  const int actions = counts.colourChoices + counts.regionClicks + counts.brushDabs + counts.radiusKeys + counts.images;
  std::cout << nlohmann::json{{"images", counts.images},
                              {"script", o.script},
                              {"actions", actions},
                              {"colour_choices", counts.colourChoices},
                              {"region_clicks", counts.regionClicks},
                              {"brush_dabs", counts.brushDabs},
                              {"brush_dabs_radius_0_3_4_10_11_20", counts.dabsByRadius},
                              {"brush_radius_keys", counts.radiusKeys},
                              {"brush_strokes", counts.strokes},
                              {"image_changes", counts.images},
                              {"colour_pixels_in_truth", truthPixels},
                              {"colour_recall", truthPixels == 0 ? 1.0 : static_cast<double>(agreeing) / truthPixels},
                              {"colour_precision", painted == 0 ? 1.0 : static_cast<double>(agreeing) / painted}}
                   .dump()
            << std::endl;
  return 0;
}

void setup(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "colortable", "colour tables: train, score, label, auto");
  auto* cmd = group.add_subcommand("label-plan",
                                   "the label-tool script (region clicks, brush dabs) that paints "
                                   "given labels, and its action counts");
  auto o = std::make_shared<PlanOptions>();
  cmd->add_option("--images", o->images, "folder of images with NAME.labels.png (the labels to reproduce)")->required();
  cmd->add_option("-o,--script", o->script, "the script to write, for `trot colortable label --script`")->required();
  cmd->add_flag("--yuv-png", o->yuvPng, "the PNG channels already hold Y, U, V");
  cmd->add_option("--purity", o->purity, "click a region when this share of it is one colour")
      ->check(CLI::Range(0.5, 1.0));
  cmd->add_option("--recall", o->recall, "stop a colour of an image once this share of its pixels is painted")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--max-brush", o->maxBrush, "largest brush radius")->check(CLI::Range(0, 20));
  cmd->add_option("--pixel-threshold", o->regions.pixelThreshold, "as the label tool's")->check(CLI::Range(0, 765));
  cmd->add_option("--region-threshold", o->regions.regionThreshold, "as the label tool's")->check(CLI::Range(0, 765));
  cmd->callback(
      trot::tools::reportingErrors("trot colortable label-plan", [o] { trot::tools::exitCode() = plan(*o); }));
}
}  // namespace

TROT_COMMAND("colortable label-plan", setup);
