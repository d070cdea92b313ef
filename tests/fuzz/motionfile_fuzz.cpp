// Fuzzes the keyframe motion parser with arbitrary text: it may refuse, never crash, and what
// it accepts must play back inside the joint limits.
#include <cstdint>
#include <string_view>

#include "trot/motion/motion_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const trot::motion::RobotModel model = trot::motion::loadRobotModel(trot::motion::defaultRobotModelPath());
  try {
    const auto motion = trot::motion::parseMotion(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.motion", model);
    trot::motion::JointArray start{};
    for (int step = 0; step < motion.totalSteps; step += 7) {
      const auto pose = motion.poseAt(step, start);
      if (!model.withinLimits(pose, 1e-4)) __builtin_trap();
    }
  } catch (const trot::motion::MotionFileError&) {
  }
  return 0;
}
