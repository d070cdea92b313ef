#pragma once
// Keyframe motions (data/motions/*.motion, format in data/motions/README.md) and the ball-effect
// table the simulator applies during a motion's contact phase.
//
//   MotionLibrary library = loadMotionLibrary(defaultMotionDir(), model);
//   BallEffectQuery q = library.ballEffect("shot_fc_forward", step);  // step = JointTargets.motionStep
//
// Loading checks every line against the robot model and throws MotionFileError naming
// file:line, the field and the allowed range. Playback (poseAt, ballEffect) never allocates.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "trot/motion/kinematics.hpp"
#include "trot/motion/robot_model.hpp"

namespace trot::motion {

class MotionFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr int kMotionStepMs = 5;
constexpr std::size_t kMaxMotionNameLength = 31;  // fits MotionName / JointTargets.motion

enum class MotionCategory : std::uint8_t { Shot, Trap, Judge, Save, GetUp, Other };
std::string_view categoryName(MotionCategory category);

enum class Interpolation : std::uint8_t { Linear, Smooth, Step };

struct Keyframe {
  int duration = 0;  // motion steps to reach this pose from the previous one
  Interpolation interpolation = Interpolation::Linear;
  JointArray angles{};  // rad
  int line = 0;
};

// What a motion does to a ball during its contact phase: a surface centred on `point` (mm,
// robot frame at the motion's start) moving along `directionRad` at `speedMmPerS`; a ball whose
// centre is within `reachMm` of the point is driven that way (speed 0: the ball is held).
struct BallEffect {
  float directionRad = 0.0F;
  float speedMmPerS = 0.0F;
  float reachMm = 0.0F;
  float pointX = 0.0F;
  float pointY = 0.0F;
};

struct BallEffectQuery {
  bool known = false;      // the motion exists
  bool inContact = false;  // the step lies in its contact phase
  BallEffect effect;
};

enum class ShotArea : std::uint8_t { NL, NC, NR, FL, FC, FR };
enum class ShotDirection : std::uint8_t { Left, LeftOblique, Forward, RightOblique, Right };
constexpr std::size_t kShotAreaCount = 6;
constexpr std::size_t kShotDirectionCount = 5;
std::string_view areaName(ShotArea area);          // "NL" ...
std::string_view directionName(ShotDirection d);   // "left", "left_oblique", ...
float nominalDirectionRad(ShotDirection d);        // +90, +45, 0, -45, -90 degrees

struct KeyframeMotion {
  std::string name;
  std::string source;  // file it came from
  MotionCategory category = MotionCategory::Other;
  bool interruptible = false;
  std::vector<Keyframe> keys;
  int totalSteps = 0;
  bool hasContact = false;
  int contactFirst = 0;  // steps, 0-based, inclusive
  int contactLast = -1;
  BallEffect effect;
  bool isAreaShot = false;  // one of the 30 area shots
  ShotArea area = ShotArea::NC;
  ShotDirection direction = ShotDirection::Forward;

  // The pose at `step` (0-based, clamped to the last step) when the motion began at `start`;
  // the first keyframe is reached from `start`, so every motion blends in.
  JointArray poseAt(int step, const JointArray& start) const;
  const JointArray& finalPose() const { return keys.back().angles; }
  bool inContact(int step) const { return hasContact && step >= contactFirst && step <= contactLast; }
};

KeyframeMotion parseMotion(std::string_view text, const std::string& source, const RobotModel& model);
KeyframeMotion loadMotion(const std::string& path, const RobotModel& model);

class MotionLibrary {
 public:
  MotionLibrary() = default;
  explicit MotionLibrary(std::vector<KeyframeMotion> motions);
  const KeyframeMotion* find(std::string_view name) const;
  int indexOf(std::string_view name) const;  // -1 when unknown
  const std::vector<KeyframeMotion>& motions() const { return motions_; }
  const KeyframeMotion& at(std::size_t index) const { return motions_[index]; }
  BallEffectQuery ballEffect(std::string_view name, int step) const;
  // The area shot for an area and direction, or nullptr when the library lacks it.
  const KeyframeMotion* shot(ShotArea area, ShotDirection direction) const;

 private:
  std::vector<KeyframeMotion> motions_;  // sorted by name
  std::array<int, kShotAreaCount * kShotDirectionCount> shots_{};
};

std::string defaultMotionDir();
// Loads every *.motion in `dir`. The first broken file stops it with its file:line; a duplicate
// name names both files.
MotionLibrary loadMotionLibrary(const std::string& dir, const RobotModel& model);

}  // namespace trot::motion
