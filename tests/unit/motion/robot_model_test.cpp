// The robot model's camera size: any even width up to the HAL's 640 and height up to 480 loads
// (the size the simulator renders), an odd, fractional or larger one is refused with file:line.
#include "trot/motion/robot_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

namespace trot::motion {
namespace {

// ers7.yaml with the camera's width and height replaced, in a file of this test process.
std::string modelWithCamera(const std::string& width, const std::string& height) {
  std::ifstream in(defaultRobotModelPath());
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = yaml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) yaml.replace(at, from.size(), to);
  };
  replace("\n  width: 208\n", "\n  width: " + width + "\n");
  replace("\n  height: 160\n", "\n  height: " + height + "\n");
  const auto path =
      std::filesystem::temp_directory_path() / ("trot_robot_camera_" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << yaml;
  return path.string();
}

std::string refusal(const std::string& path) {
  try {
    loadRobotModel(path);
  } catch (const RobotModelError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModel, CameraSizeUpToTheFrameBuffers) {
  const RobotModel vga = loadRobotModel(modelWithCamera("640", "480"));
  EXPECT_EQ(vga.camera.width, 640);
  EXPECT_EQ(vga.camera.height, 480);
  EXPECT_EQ(loadRobotModel(defaultRobotModelPath()).camera.width, 208);
}

// The camera's width and height are lines 56 and 57 of ers7.yaml.
TEST(RobotModel, CameraSizeOutsideTheFrameBuffersIsRefused) {
  for (const auto& [width, height, where] : {std::tuple{"642", "480", ":56: camera.width"},
                                             {"640", "482", ":57: camera.height"},
                                             {"209", "160", ":56: camera.width"},
                                             {"208.5", "160", ":56: camera.width"},
                                             {"208", "159.5", ":57: camera.height"}}) {
    const std::string path = modelWithCamera(width, height);
    const std::string error = refusal(path);
    EXPECT_NE(error.find(path + where), std::string::npos) << width << "x" << height << ": " << error;
  }
}

}  // namespace
}  // namespace trot::motion
