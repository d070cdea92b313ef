#pragma once
// The simulated world: the field (a data file), the ball and the robots as Box2D bodies. Each
// robot's joints follow their targets through a servo lag; its body moves only as its stance
// feet push it (leg odometry from the joint angles, with configurable slip and gait noise), so a
// robot that does not move its legs does not move. Kicks and traps touch the ball only in the
// contact phase of a motion, from the motion library's ball-effect table
// (trot/motion/motion_file.hpp), and the feet and camera come from the motion library's
// kinematics (trot/motion/kinematics.hpp) on the one robot model (data/robots/ers7.yaml).
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "trot/framework/field_model.hpp"
#include "trot/hal/types.hpp"
#include "trot/motion/kinematics.hpp"
#include "trot/motion/motion_file.hpp"
#include "trot/motion/robot_model.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/sim/sound.hpp"
#include "trot/util/rng.hpp"

class b2World;
class b2Body;

namespace trot::sim {

struct WorldOptions {
  double slip = 0.1;                 // fraction of stance-foot motion lost to slip
  double gaitNoise = 0.1;            // relative s.d. of each step's body displacement
  double servoTimeConstantS = 0.03;  // first-order lag of the joint servos
  double ballDamping = 0.5;          // 1/s: rolling friction of the ball on carpet
  double ballRestitution = 0.6;      // rebound off robots and goal walls
  double kickDirectionSigmaRad = 0.05;  // s.d. of a shot's direction around its effect's
  double kickSpeedSigma = 0.1;          // relative s.d. of a shot's speed
  // A hold (trap, catch, save) takes a ball that enters its reach slower than this, relative to
  // the robot; a faster one bounces off and that motion cannot hold it any more. 0: any speed.
  double holdMaxSpeedMmS = 0.0;
  SoundOptions sound;                   // what the microphones hear
  std::string robotFile;  // robot model; empty: motion::defaultRobotModelPath()
  std::string motionDir;  // motion files; empty: motion::defaultMotionDir()
};

struct SimRobot {
  Uniform team = Uniform::Red;
  int player = 1;
  double x = 0.0, y = 0.0, theta = 0.0;  // mm, rad: body centre on the field
  double bodyHeight = 150.0;             // mm above the carpet, from the stance feet
  double bodyPitch = 0.0;                // rad, nose down positive
  std::array<float, hal::kJointCount> angles{};
  hal::JointTargets targets{};
  std::array<std::array<double, 3>, hal::kLegCount> feet{};
  bool feetValid = false;
  bool removed = false;   // off the field (penalised or gone silent)
  bool fallen = false;
  std::array<bool, hal::kJointCount> jointStuck{};
  bool kickDone = false;  // the current motion already touched the ball
  // The robot's pose when the playing motion started (ball effects are in that frame).
  double motionStartX = 0.0, motionStartY = 0.0, motionStartTheta = 0.0;
  std::array<char, 32> lastMotion{};
  std::uint16_t lastMotionStep = 0;
  bool holding = false;  // a hold effect (trap, catch, save) has the ball
  // Figures for the match summary.
  double distanceMm = 0.0;
  int kicks = 0;
  int touches = 0;
  std::uint64_t robotContactSteps = 0;  // physics steps touching another robot (pushes the legs cannot feel)
  b2Body* body = nullptr;
};

class World {
 public:
  World(const FieldModel& field, WorldOptions options, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int addRobot(Uniform team, int player, double x, double y, double theta);
  int robotCount() const { return robotCount_; }
  SimRobot& robot(int i) { return robots_[static_cast<std::size_t>(i)]; }
  const SimRobot& robot(int i) const { return robots_[static_cast<std::size_t>(i)]; }
  void setTargets(int i, const hal::JointTargets& targets) { robot(i).targets = targets; }

  // One physics step of dt seconds: servos, leg odometry, kicks, Box2D.
  void step(double dt);

  double ballX() const;
  double ballY() const;
  double ballSpeed() const;  // mm/s
  double ballVx() const;     // mm/s
  double ballVy() const;     // mm/s
  void placeBall(double x, double y);
  void setBallVelocity(double vx, double vy);  // mm/s
  void placeRobot(int i, double x, double y, double theta);
  void setRemoved(int i, bool removed);
  // The robot that touched the ball last (-1: none yet).
  int lastTouch() const { return lastTouch_; }

  // What robot i's chest PSD measures before its noise: the distance from the chest (150 mm ahead
  // of the body centre) to the ball or a robot any part of which is inside the beam's cone
  // (±0.15 rad), kChestPsdMaxMm when none is in range.
  static constexpr double kChestPsdMaxMm = 900.0;
  // Body frame: at ball height the robot's outline starts here (the front paws stop a ball).
  static constexpr double kBallLevelFrontMm = 90.0;
  double chestRangeMm(int i) const;

  CameraView camera(int i) const;
  // The scene as robot `viewer` sees it (its own body left out).
  const Scene& scene(int viewer);
  const FieldModel& field() const { return field_; }
  const motion::RobotModel& robotModel() const { return model_; }
  const motion::MotionLibrary& motions() const { return library_; }
  double time() const { return time_; }
  Soundscape& sound() { return sound_; }
  const Soundscape& sound() const { return sound_; }

 private:
  void legOdometry(SimRobot& r, double dt);
  void applyBallEffect(SimRobot& r, int index);
  bool tooFastToHold(const SimRobot& r) const;

  FieldModel field_;
  WorldOptions options_;
  motion::RobotModel model_;
  motion::MotionLibrary library_;
  Rng rng_;
  std::unique_ptr<b2World> physics_;
  b2Body* ball_ = nullptr;
  std::array<SimRobot, kMaxSceneRobots> robots_{};
  int robotCount_ = 0;
  int lastTouch_ = -1;
  double time_ = 0.0;
  Scene scene_{};
  Soundscape sound_;
};

}  // namespace trot::sim
