#include "trot/vision/vision_module.hpp"

#include <spdlog/spdlog.h>

#include <numbers>

#include "trot/representations/frame.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_table_file.hpp"
#include "trot/vision/segmentation.hpp"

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
    if (!segmenter_.segment(image.yuyv, image.width, image.height, table_,
                            skyLineRow(camera_, parameters_.recognition)))
      ++refusedFrames_;
    recognizer_.recognize(segmenter_, image.yuyv, table_, camera_, result_);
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
           ", \"segment_overflows\": " + std::to_string(segmenter_.overflows()) + "}";
  }

 private:
  VisionParameters parameters_;
  ColorTable table_;
  bool tableLoaded_ = false;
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
