#include "trot/motion/motion_engine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "motion_fixture.hpp"

namespace trot::motion {
namespace {
using trot::testing::motionLibrary;
using trot::testing::robotModel;

MotionRequest keyframe(const char* name) {
  MotionRequest r;
  r.kind = MotionKind::Keyframe;
  std::strncpy(r.motion.data(), name, r.motion.size() - 1);
  return r;
}
MotionRequest walking(float vx, float vy, float w) {
  MotionRequest r;
  r.kind = MotionKind::Walk;
  r.walk = {vx, vy, w};
  return r;
}

float largestChange(const JointArray& a, const JointArray& b) {
  float m = 0.0F;
  for (std::size_t j = 0; j < hal::kJointCount; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

class Engine : public ::testing::Test {
 protected:
  Engine() : engine(robotModel(), motionLibrary(), MotionControlParameters{}) {}
  // Steps the engine; checks limits and the servo speed bound on every step.
  void run(const MotionRequest& r, int steps) {
    for (int i = 0; i < steps; ++i) {
      engine.step(r, previous, out);
      ASSERT_TRUE(robotModel().withinLimits(out.angles));
      // Head servos 5 rad/s, legs 7 rad/s: no step moves more than 0.035 rad.
      ASSERT_LE(largestChange(out.angles, previous), 7.0F * 0.005F + 1e-6F) << "step " << i;
      previous = out.angles;
      trace.push_back(out);
    }
  }
  MotionEngine engine;
  MotionOutput out;
  JointArray previous = engine.standPose();
  std::vector<MotionOutput> trace;
};

TEST_F(Engine, TrapPlaysSixtyStepsThenReturnsToStand) {
  run(MotionRequest{}, 20);
  trace.clear();
  run(keyframe("trap"), 200);
  const int trap = motionLibrary().indexOf("trap");
  int steps = 0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (trace[i].motion == trap) {
      EXPECT_EQ(trace[i].motionStep, steps);
      ++steps;
    }
  }
  EXPECT_EQ(steps, 60);  // once, although the request stays
  EXPECT_EQ(trace[0].motion, trap);
  EXPECT_EQ(trace[60].motion, -1);
  EXPECT_TRUE(trace[60].motionFinished);
  EXPECT_LT(largestChange(trace.back().angles, engine.standPose()), 0.02F);  // head free
}

TEST_F(Engine, NonInterruptibleShotRunsToItsEnd) {
  run(MotionRequest{}, 10);
  trace.clear();
  const KeyframeMotion* shot = motionLibrary().find("shot_fc_forward");
  ASSERT_NE(shot, nullptr);
  run(keyframe("shot_fc_forward"), 5);
  run(walking(300, 0, 0), shot->totalSteps);  // ignored until the shot is done
  int played = 0;
  for (const auto& o : trace) played += o.motion >= 0 ? 1 : 0;
  EXPECT_EQ(played, shot->totalSteps);
}

TEST_F(Engine, BlendsIntoAMotionFromMidStride) {
  run(walking(300, 100, 0.5F), 300);  // the run() checks bound every step's change
  run(keyframe("shot_nl_left"), 20);
  EXPECT_EQ(out.kind, MotionKind::Keyframe);
  run(keyframe("shot_nl_left"), 300);
  run(walking(200, 0, 0), 200);
  EXPECT_EQ(out.kind, MotionKind::Walk);
}

TEST_F(Engine, EveryMotionStartsAndEndsWithoutAJump) {
  for (const KeyframeMotion& m : motionLibrary().motions()) {
    run(MotionRequest{}, 150);
    run(keyframe(m.name.c_str()), m.totalSteps + 150);
  }
  EXPECT_EQ(engine.stats().motionsStarted, static_cast<int>(motionLibrary().motions().size()));
  EXPECT_EQ(engine.stats().unknownMotionRequests, 0);
}

TEST_F(Engine, UnknownMotionIsCountedAndIgnored) {
  run(keyframe("no_such_motion"), 10);
  EXPECT_EQ(engine.stats().unknownMotionRequests, 1);
  EXPECT_EQ(out.kind, MotionKind::Stand);
}

TEST_F(Engine, SafeStanceIsLowAndSoft) {
  run(walking(200, 0, 0), 100);
  MotionRequest safe;
  safe.kind = MotionKind::SafeStance;
  run(safe, 400);
  EXPECT_EQ(out.kind, MotionKind::SafeStance);
  EXPECT_LT(out.stiffness[5], 0.5F);
  EXPECT_NEAR(out.angles[5], 1.8F, 1e-4);
  run(MotionRequest{}, 400);
  EXPECT_EQ(out.kind, MotionKind::Stand);
  EXPECT_LT(largestChange(out.angles, engine.standPose()), 1e-4F);
}

TEST_F(Engine, HeadScanStaysInLimits) {
  MotionRequest r;
  r.head.mode = HeadMode::Scan;
  r.head.scanPattern = 1;
  run(r, 2000);
  float lowest = 0.0F;
  for (const auto& o : trace) lowest = std::min(lowest, o.angles[0]);
  EXPECT_LT(lowest, -0.9F);  // the modified ellipse looks down at the ground
}

}  // namespace
}  // namespace trot::motion

#include <filesystem>
#include <fstream>

namespace trot::motion {
namespace {

TEST(MotionControlModule, RefusesToStartWithABrokenMotionAndNamesIt) {
  const std::string dir = std::string(TROT_BINARY_DIR) + "/motion_control_broken";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(defaultMotionDir() + "/trap.motion", dir + "/trap.motion",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir + "/kick.motion") << "trot-motion 1\nname kick\nkind shot\ninterruptible maybe\n";
  MotionControlParameters p;
  p.motionDir = dir;
  try {
    makeMotionControl(p);
    FAIL() << "start-up must fail";
  } catch (const MotionFileError& e) {
    EXPECT_NE(std::string(e.what()).find("kick.motion:4: interruptible: 'maybe' must be yes or no"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
  EXPECT_NE(makeMotionControl(MotionControlParameters{}), nullptr);
}

}  // namespace
}  // namespace trot::motion
