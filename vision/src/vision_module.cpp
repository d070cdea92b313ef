#include "trot/vision/vision_module.hpp"

#include <spdlog/spdlog.h>

#include <numbers>
#include <optional>
#include <stdexcept>

#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_table_file.hpp"
#include "trot/vision/segmentation.hpp"
#include "trot/vision/table_switch.hpp"

namespace trot::vision {
namespace {
constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0F;

class Vision final : public Module {
 public:
  explicit Vision(const VisionParameters& parameters)
      : parameters_(parameters), recognizer_(parameters.recognition, SegmenterLimits{}.maxBlobs) {
    fixedPose_ =
        cameraPoseFromAngles(parameters.fixedCameraHeightMm, parameters.fixedCameraTiltDownDeg * kDegToRad, 0.0F);
  }
  std::string_view name() const override { return "Vision"; }
  void declare(Declarations& d) const override {
    d.reads<CameraImage>()
        .writes<BallPercept>()
        .writes<LandmarkPercepts>()
        .writes<PlayerPercepts>()
        .writes<LinePointPercepts>();
    if (parameters_.useCameraPose) d.reads<CameraPose>();
    if (!parameters_.dimColorTablePath.empty()) d.reads<ImageSummary>();
  }
  void start(Blackboard& /*blackboard*/) override {
    try {
      loadColorTable(parameters_.colorTablePath, table_);
      tableLoaded_ = true;
      spdlog::info("vision: colour table {} ({} cells labelled, {} multi-label)", parameters_.colorTablePath,
                   table_.labelledCells(), table_.multiLabelCells());
    } catch (const ColorTableError& e) {
      // A robot that cannot see must not look as if it played: it starts blind only when told to.
      if (!parameters_.allowNoColorTable)
        throw ColorTableError(std::string(e.what()) +
                              " (vision.allow_no_color_table=true, or trot-firmware --degraded, "
                              "starts without percepts)");
      spdlog::warn("vision: degraded, no colour table, no percepts until one is given: {}", e.what());
    }
    if (!parameters_.dimColorTablePath.empty()) startDimTable();
  }
  void run(const ModuleContext& context) override {
    const auto& image = context.read<CameraImage>();
    auto& ball = context.write<BallPercept>();
    auto& landmarks = context.write<LandmarkPercepts>();
    auto& players = context.write<PlayerPercepts>();
    auto& lines = context.write<LinePointPercepts>();
    ++frames_;
    if (!tableLoaded_ || image.yuyv == nullptr || image.width == 0 || image.height == 0) {
      ball = {};
      landmarks.landmarks.clear();
      players.players.clear();
      lines.points.clear();
      return;
    }
    const CameraPose* pose = &fixedPose_;
    if (parameters_.useCameraPose) {
      const auto& measured = context.read<CameraPose>();
      if (measured.valid) pose = &measured;
    }
    camera_.setImageSize(image.width, image.height);
    camera_.setPose(*pose);
    const ColorTable& table = tableFor(context);
    if (!segmenter_.segment(image.yuyv, image.width, image.height, table, skyLineRow(camera_, parameters_.recognition)))
      ++refusedFrames_;
    recognizer_.recognize(segmenter_, image.yuyv, table, camera_, result_);
    ball = result_.ball;
    landmarks = result_.landmarks;
    players = result_.players;
    lines = result_.linePoints;
    if (ball.seen) ++balls_;
  }
  std::string_view statsKey() const override { return "vision"; }
  std::string statsJson() const override {
    return "{\"table_loaded\": " + std::string(tableLoaded_ ? "true" : "false") +
           ", \"frames\": " + std::to_string(frames_) + ", \"frames_with_ball\": " + std::to_string(balls_) +
           ", \"refused_frames\": " + std::to_string(refusedFrames_) +
           ", \"segment_overflows\": " + std::to_string(segmenter_.overflows()) +
           ", \"dim_table_loaded\": " + std::string(dimLoaded_ ? "true" : "false") +
           ", \"dim_frames\": " + std::to_string(dimFrames_) +
           ", \"table_switches\": " + std::to_string(switch_ ? switch_->switches() : 0) + "}";
  }

 private:
  // Both tables are checked by the loader at start-up; a broken dim table stops the start as a
  // broken main table does (or, when degraded starts are allowed, leaves one table).
  void startDimTable() {
    try {
      switch_.emplace(
          LightSwitchSettings{parameters_.dimLumaBelow, parameters_.normalLumaAbove, parameters_.lightSwitchFrames});
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("vision.dim_luma_below / vision.normal_luma_above / vision.light_switch_frames: ") +
                        e.what());
    }
    try {
      dimTable_ = std::make_unique<ColorTable>();
      loadColorTable(parameters_.dimColorTablePath, *dimTable_);
      dimLoaded_ = true;
      spdlog::info("vision: dim colour table {} ({} cells labelled), taken under mean luma {} until over {}",
                   parameters_.dimColorTablePath, dimTable_->labelledCells(), parameters_.dimLumaBelow,
                   parameters_.normalLumaAbove);
    } catch (const ColorTableError& e) {
      if (!parameters_.allowNoColorTable)
        throw ColorTableError(std::string("vision.dim_color_table: ") + e.what() +
                              " (vision.allow_no_color_table=true starts with vision.color_table alone)");
      spdlog::warn("vision: no dim colour table, vision.color_table under every light: {}", e.what());
    }
  }
  const ColorTable& tableFor(const ModuleContext& context) {
    if (!switch_) return table_;
    const bool dim = switch_->update(static_cast<float>(context.read<ImageSummary>().meanY));
    if (!dim || !dimLoaded_) return table_;
    ++dimFrames_;
    return *dimTable_;
  }

  VisionParameters parameters_;
  ColorTable table_;
  bool tableLoaded_ = false;
  std::unique_ptr<ColorTable> dimTable_;  // only with vision.dim_color_table: a table is 512 KB
  bool dimLoaded_ = false;
  std::optional<LightTableSwitch> switch_;
  std::uint64_t dimFrames_ = 0;
  CameraPose fixedPose_;
  CameraModel camera_;
  Segmenter segmenter_;
  Recognizer recognizer_;
  VisionResult result_;
  std::uint64_t frames_ = 0;
  std::uint64_t balls_ = 0;
  std::uint64_t refusedFrames_ = 0;
};
}  // namespace

void declareVisionConfig(ConfigSchema& s) {
  param::declare<VisionParameters>(s);
  param::declare<RecognitionParameters>(s);
}

VisionParameters visionParametersFrom(const Config& config) {
  auto p = param::load<VisionParameters>(config);
  param::load(config, p.recognition);
  return p;
}

std::unique_ptr<Module> makeVision(const VisionParameters& parameters) { return std::make_unique<Vision>(parameters); }

}  // namespace trot::vision
