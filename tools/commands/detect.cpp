// trot detect: runs the onboard vision (segmentation and recognition) on image files and prints
// one JSON object per image and line. A file that cannot be read gives an error line of its own.
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "colortable_images.hpp"
#include "command_registry.hpp"
#include "trot/motion/kinematics.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_table_file.hpp"
#include "trot/vision/recognition.hpp"

namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct DetectOptions {
  std::string table;
  std::string robot;
  std::vector<double> headAngles;
  std::string size;
  bool yuvPng = false;
  double cameraHeight = 250.0;
  std::vector<std::string> images;
};

const char* kindName(trot::vision::ObjectKind k) {
  switch (k) {
    case trot::vision::ObjectKind::Ball:
      return "ball";
    case trot::vision::ObjectKind::Beacon:
      return "beacon";
    case trot::vision::ObjectKind::Goal:
      return "goal";
    case trot::vision::ObjectKind::Player:
      return "player";
    case trot::vision::ObjectKind::GoalPostLeft:
    case trot::vision::ObjectKind::GoalPostRight:
      return "goal_post";
  }
  return "?";
}

trot::CameraPose poseFrom(const DetectOptions& o) {
  if (o.robot.empty() && o.headAngles.empty())
    return trot::vision::cameraPoseFromAngles(static_cast<float>(o.cameraHeight), 0.0F, 0.0F);
  const auto model = trot::motion::loadRobotModel(o.robot.empty() ? trot::motion::defaultRobotModelPath() : o.robot);
  trot::motion::JointArray joints{};
  if (!o.headAngles.empty()) {
    joints[static_cast<std::size_t>(trot::hal::Joint::HeadTilt)] = static_cast<float>(o.headAngles[0]);
    joints[static_cast<std::size_t>(trot::hal::Joint::HeadPan)] = static_cast<float>(o.headAngles[1]);
    joints[static_cast<std::size_t>(trot::hal::Joint::HeadNod)] = static_cast<float>(o.headAngles[2]);
  }
  const auto body = trot::motion::bodyPoseFromFeet(model, joints);
  const Eigen::Isometry3d camera = trot::motion::cameraInGround(model, joints, body);
  trot::CameraPose pose;
  for (int r = 0; r < 3; ++r) {
    pose.translation[static_cast<std::size_t>(r)] = static_cast<float>(camera.translation()(r));
    for (int c = 0; c < 3; ++c)
      pose.rotation[static_cast<std::size_t>(r * 3 + c)] = static_cast<float>(camera.linear()(r, c));
  }
  pose.valid = true;
  return pose;
}

std::vector<std::uint8_t> readFrame(const std::string& path, const DetectOptions& o, int& width, int& height) {
  if (o.size.empty()) {
    const cv::Mat yuv = trot::tools::readYuvPng(path, o.yuvPng);
    width = yuv.cols & ~1;
    height = yuv.rows;
    return trot::tools::toYuyv(yuv);
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 2;
  if (bytes.size() != expected)
    throw std::runtime_error(path + ": " + std::to_string(bytes.size()) + " bytes, a " + std::to_string(width) + "x" +
                             std::to_string(height) + " YUYV frame has " + std::to_string(expected));
  return bytes;
}

int detect(const DetectOptions& o) {
  trot::vision::ColorTable table;
  trot::vision::loadColorTable(o.table, table);
  int rawWidth = 0;
  int rawHeight = 0;
  if (!o.size.empty()) {
    const auto x = o.size.find('x');
    try {
      rawWidth = std::stoi(o.size.substr(0, x));
      rawHeight = std::stoi(o.size.substr(x + 1));
    } catch (const std::exception&) {
      rawWidth = 0;
    }
    if (x == std::string::npos || rawWidth <= 0 || rawHeight <= 0 || rawWidth > 640 || rawHeight > 480 ||
        rawWidth % 2 != 0)
      throw std::runtime_error("--size " + o.size + ": must be WxH with an even W up to 640 and H up to 480");
  }
  const trot::CameraPose pose = poseFrom(o);
  trot::vision::Segmenter segmenter;
  trot::vision::Recognizer recognizer;
  trot::vision::VisionResult result;
  int failures = 0;
  for (const auto& path : o.images) {
    nlohmann::json line = {{"file", path}};
    try {
      int width = rawWidth;
      int height = rawHeight;
      const auto yuyv = readFrame(path, o, width, height);
      if (width > 640 || height > 480) throw std::runtime_error(path + ": frames up to 640x480 only");
      trot::vision::CameraModel camera(trot::vision::CameraIntrinsics{width, height}, pose);
      segmenter.segment(yuyv.data(), width, height, table, trot::vision::skyLineRow(camera, recognizer.parameters()));
      recognizer.recognize(segmenter, yuyv.data(), table, camera, result);
      nlohmann::json percepts = nlohmann::json::array();
      for (const auto& obj : result.objects) {
        nlohmann::json p = {{"type", kindName(obj.kind)},
                            {"bbox", {obj.x, obj.y, obj.w, obj.h}},
                            {"bearing_deg", obj.bearing * kRadToDeg},
                            {"distance_mm", obj.distanceMm},
                            {"distance_sigma_mm", obj.distanceSigmaMm},
                            {"confidence", obj.confidence}};
        nlohmann::json colors = nlohmann::json::array();
        for (const auto c : obj.colors)
          if (c != trot::SymbolicColor::None) colors.push_back(std::string(trot::symbolicColorName(c)));
        p["colors"] = colors;
        if (obj.kind == trot::vision::ObjectKind::Beacon || obj.kind == trot::vision::ObjectKind::Goal)
          p["id"] = obj.id;
        if (obj.kind == trot::vision::ObjectKind::GoalPostLeft || obj.kind == trot::vision::ObjectKind::GoalPostRight) {
          p["id"] = obj.id;  // which goal; left and right as seen from the field looking at it
          p["side"] = obj.kind == trot::vision::ObjectKind::GoalPostLeft ? "left" : "right";
        }
        if (obj.kind == trot::vision::ObjectKind::Ball) {
          p["center"] = {obj.centerPx.x, obj.centerPx.y};
          p["diameter_px"] = obj.diameterPx;
          p["three_point_circle"] = obj.threePointCircle;
        }
        percepts.push_back(p);
      }
      nlohmann::json lines = nlohmann::json::array();
      for (const auto& point : result.linePoints.points) lines.push_back({point.x, point.y});
      line["width"] = width;
      line["height"] = height;
      line["percepts"] = percepts;
      line["line_points_mm"] = lines;
    } catch (const std::exception& e) {
      line["error"] = e.what();
      std::cerr << "trot detect: " << e.what() << "\n";
      ++failures;
    }
    std::cout << line.dump() << "\n";
  }
  std::cout.flush();
  return failures == 0 ? 0 : 1;
}

void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("detect", "run the vision on images; one JSON line of percepts per image");
  auto o = std::make_shared<DetectOptions>();
  cmd->add_option("--table", o->table, "colour-table file")->required();
  cmd->add_option("--robot", o->robot,
                  "robot model for the camera pose (default data/robots/ers7.yaml with --head-angles)");
  cmd->add_option("--head-angles", o->headAngles, "head tilt,pan,nod in rad (legs at zero)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--camera-height", o->cameraHeight, "mm, for a level camera when no robot pose is given")
      ->check(CLI::Range(10.0, 2000.0));
  cmd->add_flag("--yuv-png", o->yuvPng, "the PNG channels already hold Y, U, V");
  cmd->add_option("--size", o->size, "the images are raw YUYV frames of WxH");
  cmd->add_option("IMAGE", o->images, "PNG files (or raw YUYV with --size)")->required();
  cmd->callback(trot::tools::reportingErrors("trot detect", [o] { trot::tools::exitCode() = detect(*o); }));
}
}  // namespace

TROT_COMMAND("detect", setup);
