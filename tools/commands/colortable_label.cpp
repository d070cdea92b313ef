// trot colortable label: the interactive labelling tool (Jolly Pochie ch. 2). Pick a symbolic
// colour (keys 1-9, 0 erases, b paints "background": negative samples for training), then click a
// point, drag a rectangle, paint with the brush (right button; [ and ] change its radius), or, in
// region mode (key r), click a region of the pre-segmented image; u undoes the last action;
// s saves NAME.labels.png, n / p save and move to the next / previous image, q quits. --script
// FILE drives the very same actions from a file, one per line (color NAME|N|background, point X
// Y, drag X0 Y0 X1 Y1, brush X Y R, region X Y, undo, save, next, prev, quit), so a test can run
// the tool under Xvfb.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "colortable_images.hpp"
#include "command_registry.hpp"
#include "trot/representations/symbolic_color.hpp"
#include "trot/vision/color_learning.hpp"
#include "trot/vision/region_segmentation.hpp"

namespace {
using trot::SymbolicColor;
constexpr const char* kWindow = "trot colortable label";

// BGR overlay colour of each label code.
const cv::Vec3b kOverlay[] = {{0, 0, 0},       {255, 255, 255}, {0, 160, 0},   {140, 0, 0},
                              {255, 200, 80},  {0, 128, 255},   {0, 230, 230}, {0, 0, 210},
                              {200, 100, 255}, {40, 40, 40},    {160, 0, 160}};
constexpr std::size_t kUndoSteps = 32;

std::string labelName(std::uint8_t code) {
  return code == trot::vision::kBackgroundLabel
             ? "background"
             : std::string(trot::symbolicColorName(static_cast<SymbolicColor>(code)));
}

struct LabelOptions {
  std::string images;
  std::string labels;
  std::string script;
  bool yuvPng = false;
  bool noWindow = false;
  int scale = 3;
  trot::vision::RegionParameters regions;
};

class LabelTool {
 public:
  explicit LabelTool(const LabelOptions& o) : o_(o), paths_(trot::tools::listImages(o.images)) {
    if (paths_.empty()) throw std::runtime_error(o.images + ": no images (*.png)");
    open(0);
  }

  void selectColor(int code) { color_ = static_cast<std::uint8_t>(std::clamp(code, 0, 10)); }
  void point(int x, int y) {
    remember();
    if (inside(x, y)) labels_.at<std::uint8_t>(y, x) = color_;
  }
  // A disc of radius r; `stroke` continues the last brush action (one undo step per stroke).
  void brush(int x, int y, int r, bool stroke = false) {
    if (!stroke) remember();
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r && inside(x + dx, y + dy)) labels_.at<std::uint8_t>(y + dy, x + dx) = color_;
  }
  void undo() {
    if (undo_.empty()) return;
    labels_ = undo_.back();
    undo_.pop_back();
  }
  int brushRadius() const { return brushRadius_; }
  void setBrushRadius(int r) { brushRadius_ = std::clamp(r, 0, 20); }
  void drag(int x0, int y0, int x1, int y1) {
    remember();
    for (int y = std::max(0, std::min(y0, y1)); y <= std::min(labels_.rows - 1, std::max(y0, y1)); ++y)
      for (int x = std::max(0, std::min(x0, x1)); x <= std::min(labels_.cols - 1, std::max(x0, x1)); ++x)
        labels_.at<std::uint8_t>(y, x) = color_;
  }
  void region(int x, int y) {
    if (!inside(x, y)) return;
    if (regionOf_.empty()) {
      const cv::Mat continuous = yuv_.clone();
      trot::vision::segmentRegions(continuous.data, yuv_.cols, yuv_.rows, o_.regions, regionOf_);
    }
    remember();
    const std::int32_t id = regionOf_[static_cast<std::size_t>(y * yuv_.cols + x)];
    for (int i = 0; i < yuv_.cols * yuv_.rows; ++i)
      if (regionOf_[static_cast<std::size_t>(i)] == id) labels_.data[i] = color_;
  }
  void save() {
    if (!cv::imwrite(labelsPath_, labels_)) throw std::runtime_error(labelsPath_ + ": cannot write");
    std::cout << "{\"saved\": \"" << labelsPath_ << "\", \"labelled_pixels\": " << cv::countNonZero(labels_) << "}"
              << std::endl;
  }
  void step(int delta) {
    save();
    const auto n = static_cast<int>(paths_.size());
    open(static_cast<std::size_t>(((static_cast<int>(index_) + delta) % n + n) % n));
  }
  void toggleRegionMode() { regionMode_ = !regionMode_; }
  bool regionMode() const { return regionMode_; }
  int scale() const { return o_.scale; }

  cv::Mat picture() const {
    cv::Mat bgr;
    cv::cvtColor(yuv_, bgr, cv::COLOR_YUV2BGR);
    for (int y = 0; y < bgr.rows; ++y)
      for (int x = 0; x < bgr.cols; ++x) {
        const std::uint8_t l = labels_.at<std::uint8_t>(y, x);
        if (l != 0) bgr.at<cv::Vec3b>(y, x) = bgr.at<cv::Vec3b>(y, x) / 2 + kOverlay[l] / 2;
      }
    cv::Mat shown;
    cv::resize(bgr, shown, {}, o_.scale, o_.scale, cv::INTER_NEAREST);
    const std::string status = labelName(color_) + (regionMode_ ? "  [region]" : "  [point/drag]") + "  brush " +
                               std::to_string(brushRadius_) + "  " +
                               std::filesystem::path(paths_[index_]).filename().string();
    cv::putText(shown, status, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 255, 255}, 1);
    return shown;
  }

 private:
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < labels_.cols && y < labels_.rows; }
  void remember() {
    if (undo_.size() == kUndoSteps) undo_.erase(undo_.begin());
    undo_.push_back(labels_.clone());
  }
  void open(std::size_t i) {
    index_ = i;
    yuv_ = trot::tools::readYuvPng(paths_[i], o_.yuvPng);
    labelsPath_ = trot::tools::labelsPathFor(paths_[i], o_.labels);
    labels_ = std::filesystem::exists(labelsPath_) ? trot::tools::readLabels(labelsPath_, yuv_.size())
                                                   : cv::Mat::zeros(yuv_.size(), CV_8UC1);
    regionOf_.clear();
    undo_.clear();
  }

  LabelOptions o_;
  std::vector<std::string> paths_;
  std::size_t index_ = 0;
  cv::Mat yuv_;
  cv::Mat labels_;
  std::string labelsPath_;
  std::vector<std::int32_t> regionOf_;
  std::vector<cv::Mat> undo_;  // the labels before each of the last actions
  std::uint8_t color_ = 1;
  int brushRadius_ = 2;
  bool regionMode_ = false;
};

int colorCode(const std::string& word) {
  if (!word.empty() && std::isdigit(static_cast<unsigned char>(word[0]))) return std::stoi(word);
  if (word == "background") return trot::vision::kBackgroundLabel;
  for (std::size_t c = 0; c < trot::kSymbolicColorNames.size(); ++c)
    if (trot::kSymbolicColorNames[c] == word) return static_cast<int>(c);
  return -1;
}

// One scripted action; false at quit. Errors name the script line.
bool runLine(LabelTool& tool, const std::string& line, const std::string& where) {
  std::istringstream in(line);
  std::string verb;
  if (!(in >> verb) || verb[0] == '#') return true;
  int a = 0, b = 0, c = 0, d = 0;
  const auto need = [&](int n) {
    const bool ok = n == 2 ? static_cast<bool>(in >> a >> b) : static_cast<bool>(in >> a >> b >> c >> d);
    if (!ok) throw std::runtime_error(where + ": '" + verb + "' needs " + std::to_string(n) + " integer coordinates");
  };
  if (verb == "color") {
    std::string name;
    in >> name;
    const int code = colorCode(name);
    if (code < 0 || code > 10)
      throw std::runtime_error(where + ": colour '" + name +
                               "' unknown (a name such as orange or background, or 0 to 10)");
    tool.selectColor(code);
  } else if (verb == "point") {
    need(2);
    tool.point(a, b);
  } else if (verb == "drag") {
    need(4);
    tool.drag(a, b, c, d);
  } else if (verb == "brush") {
    if (!(in >> a >> b >> c)) throw std::runtime_error(where + ": 'brush' needs x, y and a radius");
    tool.brush(a, b, c);
  } else if (verb == "undo") {
    tool.undo();
  } else if (verb == "region") {
    need(2);
    tool.region(a, b);
  } else if (verb == "save") {
    tool.save();
  } else if (verb == "next" || verb == "prev") {
    tool.step(verb == "next" ? 1 : -1);
  } else if (verb == "quit") {
    return false;
  } else {
    throw std::runtime_error(where + ": unknown action '" + verb +
                             "' (color, point, drag, brush, region, undo, save, next, prev, quit)");
  }
  return true;
}

struct MouseState {
  LabelTool* tool = nullptr;
  int x0 = 0;
  int y0 = 0;
  bool down = false;
  bool painting = false;  // the right button is down: the brush paints
};

void onMouse(int event, int x, int y, int /*flags*/, void* data) {
  auto& m = *static_cast<MouseState*>(data);
  const int s = m.tool->scale();
  if (event == cv::EVENT_RBUTTONDOWN || (event == cv::EVENT_MOUSEMOVE && m.painting)) {
    m.tool->brush(x / s, y / s, m.tool->brushRadius(), event == cv::EVENT_MOUSEMOVE);
    m.painting = true;
  } else if (event == cv::EVENT_RBUTTONUP) {
    m.painting = false;
  } else if (event == cv::EVENT_LBUTTONDOWN) {
    m.down = true;
    m.x0 = x / s;
    m.y0 = y / s;
  } else if (event == cv::EVENT_LBUTTONUP && m.down) {
    m.down = false;
    const int x1 = x / s;
    const int y1 = y / s;
    if (std::abs(x1 - m.x0) <= 1 && std::abs(y1 - m.y0) <= 1) {
      if (m.tool->regionMode())
        m.tool->region(x1, y1);
      else
        m.tool->point(x1, y1);
    } else {
      m.tool->drag(m.x0, m.y0, x1, y1);
    }
  }
}

int label(const LabelOptions& o) {
  LabelTool tool(o);
  MouseState mouse{&tool};
  if (!o.noWindow) {
    cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE);
    cv::setMouseCallback(kWindow, onMouse, &mouse);
  }
  const auto show = [&] {
    if (o.noWindow) return -1;
    cv::imshow(kWindow, tool.picture());
    return cv::waitKey(o.script.empty() ? 30 : 1);
  };
  if (!o.script.empty()) {
    std::ifstream script(o.script);
    if (!script) throw std::runtime_error(o.script + ": cannot open script");
    std::string line;
    int number = 0;
    while (std::getline(script, line)) {
      ++number;
      if (!runLine(tool, line, o.script + ":" + std::to_string(number))) break;
      show();
    }
    if (!o.noWindow) cv::destroyAllWindows();
    return 0;
  }
  for (;;) {
    const int key = show();
    if (key < 0) continue;
    if (key == 'q' || key == 27) break;
    if (key >= '0' && key <= '9') tool.selectColor(key - '0');
    if (key == 'b') tool.selectColor(trot::vision::kBackgroundLabel);
    if (key == 'u') tool.undo();
    if (key == '[' || key == ']') tool.setBrushRadius(tool.brushRadius() + (key == ']' ? 1 : -1));
    if (key == 'r') tool.toggleRegionMode();
    if (key == 's') tool.save();
    if (key == 'n') tool.step(1);
    if (key == 'p') tool.step(-1);
  }
  cv::destroyAllWindows();
  return 0;
}

void setup(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "colortable", "colour tables: train, score, label, auto");
  auto* cmd = group.add_subcommand("label", "label images by hand (OpenCV window; --script for scripted input)");
  auto o = std::make_shared<LabelOptions>();
  cmd->add_option("--images", o->images, "folder of images to label")->required();
  cmd->add_option("--labels", o->labels, "folder for NAME.labels.png (default: the images folder)");
  cmd->add_option("--script", o->script, "run these actions instead of reading the mouse and keys");
  cmd->add_flag("--yuv-png", o->yuvPng, "the PNG channels already hold Y, U, V");
  cmd->add_flag("--no-window", o->noWindow, "with --script: do not open the window");
  cmd->add_option("--scale", o->scale, "display magnification")->check(CLI::Range(1, 8));
  cmd->add_option("--pixel-threshold", o->regions.pixelThreshold, "region step 1: YUV difference of neighbours")
      ->check(CLI::Range(0, 765));
  cmd->add_option("--region-threshold", o->regions.regionThreshold, "region step 2: YUV difference of region means")
      ->check(CLI::Range(0, 765));
  cmd->callback(trot::tools::reportingErrors("trot colortable label", [o] { trot::tools::exitCode() = label(*o); }));
}
}  // namespace

TROT_COMMAND("colortable label", setup);
