#include "trot/worldmodel/self_localisation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "trot/worldmodel/observation_model.hpp"
#include "trot/util/rng.hpp"

namespace trot::worldmodel {
namespace {
constexpr float kPi = std::numbers::pi_v<float>;

const FieldModel& field() {
  static const FieldModel f = loadField(defaultFieldPath());
  return f;
}

TEST(MotionModel, HandComputedCases) {
  // Facing +y at (100, 200), 300 mm forward and 50 mm left, turning a quarter left.
  const Pose2 p = applyMotion({100.0F, 200.0F, kPi / 2}, {300.0F, 50.0F, kPi / 2});
  EXPECT_NEAR(p.x, 100.0F - 50.0F, 1e-3F);
  EXPECT_NEAR(p.y, 200.0F + 300.0F, 1e-3F);
  EXPECT_NEAR(std::fabs(p.theta), kPi, 1e-5F);  // wraps to +-pi
  const Pose2 back = relativeMotion({100.0F, 200.0F, kPi / 2}, p);
  EXPECT_NEAR(back.x, 300.0F, 1e-3F);
  EXPECT_NEAR(back.y, 50.0F, 1e-3F);
  EXPECT_NEAR(std::fabs(back.theta), kPi / 2, 1e-5F);
  EXPECT_NEAR(wrapAngle(3.0F * kPi), -kPi, 1e-5F);
  EXPECT_EQ(wrapAngle(std::numeric_limits<float>::quiet_NaN()), 0.0F);
}

TEST(MotionModel, NoiseGrowsWithTheMotion) {
  auto spreadAfter = [](Pose2 delta) {
    LocalisationParams params;
    params.particles = 500;
    SelfLocalisation loc(field(), params, 3);
    loc.resetTo({0, 0, 0}, 0.0F, 0.0F);
    for (int i = 0; i < 10; ++i) loc.predict(delta);
    double m = 0, v = 0;
    for (const auto& p : loc.particles()) m += p.pose.y;
    m /= static_cast<double>(loc.particles().size());
    for (const auto& p : loc.particles()) v += (p.pose.y - m) * (p.pose.y - m);
    return std::sqrt(v / static_cast<double>(loc.particles().size()));
  };
  const double still = spreadAfter({0, 0, 0});
  const double walking = spreadAfter({50, 0, 0});
  EXPECT_GT(walking, 3.0 * still);
  // Pure standing still: sigma = base (2 mm) * sqrt(10) in each axis.
  EXPECT_NEAR(still, 2.0 * std::sqrt(10.0), 1.5);
}

TEST(ObservationModel, HandComputedBearingsAndDistances) {
  const Pose2 pose{0.0F, 0.0F, kPi / 2};            // centre spot, facing the left side line
  const Vec2 beacon = field().beacons[0].position;  // yellow_left (1350, 1950)
  EXPECT_NEAR(expectedBearing(pose, beacon), std::atan2(1950.0F, 1350.0F) - kPi / 2, 1e-5F);
  EXPECT_NEAR(expectedDistance(pose, beacon), std::hypot(1350.0F, 1950.0F), 1e-2F);
  EXPECT_NEAR(expectedBearing(pose, field().goals[1].center()), -kPi / 2, 1e-5F);  // +x goal on the right
  EXPECT_NEAR(gaussianLikelihood(0.0F, 1.0F, 0.05F), 1.0F, 1e-6F);
  EXPECT_NEAR(gaussianLikelihood(1.0F, 1.0F, 0.0F), std::exp(-0.5F), 1e-6F);
  EXPECT_NEAR(gaussianLikelihood(100.0F, 1.0F, 0.05F), 0.05F, 1e-6F);
}

TEST(ObservationModel, LineDistanceMap) {
  SelfLocalisation loc(field(), {}, 1);
  EXPECT_NEAR(loc.lineDistance({0.0F, 1000.0F}), 0.0F, 1.0F);        // halfway line
  EXPECT_NEAR(loc.lineDistance({1000.0F, 1800.0F}), 0.0F, 1.0F);     // side line
  EXPECT_NEAR(loc.lineDistance({1000.0F, 1000.0F}), 800.0F, 30.0F);  // open field
  EXPECT_NEAR(loc.lineDistance({0.0F, 180.0F}), 0.0F, 30.0F);        // centre circle
  EXPECT_GT(loc.lineDistance({5000.0F, 0.0F}), 2000.0F);             // off the map
}

// How noisy synthetic percepts are: bearing and distance noise, and the sigmas they report.
struct PerceptNoise {
  float beaconBearing = 0.0F;
  float beaconDistanceShare = 0.0F;
  float beaconBearingSigma = 0.0F;
  float beaconDistanceSigmaShare = 0.0F;
  std::array<float, 3> goalBearing{};  // centre, left post, right post
  float goalBearingSigma = 0.0F;
};

// Synthetic percepts from a known pose: every landmark whose bearing `inView` accepts, with noise.
template <typename InView>
LandmarkPercepts perceiveWith(const Pose2& truth, Rng& rng, const PerceptNoise& noise, InView inView) {
  LandmarkPercepts out;
  for (std::uint8_t i = 0; i < field().beacons.size(); ++i) {
    const Vec2 t = field().beacons[i].position;
    const float b = expectedBearing(truth, t);
    if (!inView(b)) continue;
    const float d = expectedDistance(truth, t);
    out.landmarks.push_back({LandmarkType::Beacon, i, b + rng.normalf(0.0F, noise.beaconBearing),
                             d * (1.0F + rng.normalf(0.0F, noise.beaconDistanceShare)), noise.beaconBearingSigma,
                             noise.beaconDistanceSigmaShare * d, 0.9F});
  }
  for (std::uint8_t g = 0; g < 2; ++g) {
    const GoalModel& goal = field().goals[g];
    const Vec2 targets[] = {goal.center(), goal.leftPost(), goal.rightPost()};
    const LandmarkType types[] = {LandmarkType::GoalCenter, LandmarkType::GoalPostLeft, LandmarkType::GoalPostRight};
    for (std::size_t k = 0; k < 3; ++k) {
      const float b = expectedBearing(truth, targets[k]);
      if (!inView(b)) continue;
      out.landmarks.push_back(
          {types[k], g, b + rng.normalf(0.0F, noise.goalBearing[k]), 0.0F, noise.goalBearingSigma, 0.0F, 0.9F});
    }
  }
  return out;
}

// Every landmark in front (within +-100 deg), with noise.
LandmarkPercepts perceive(const Pose2& truth, Rng& rng) {
  const PerceptNoise noise{0.03F, 0.08F, 0.05F, 0.1F, {0.03F, 0.03F, 0.03F}, 0.05F};
  return perceiveWith(truth, rng, noise, [](float bearing) { return !(std::fabs(bearing) > 1.75F); });
}

double positionError(const RobotPose& e, const Pose2& truth) {
  return std::hypot(e.pose.x - truth.x, e.pose.y - truth.y);
}

// Stated bound: from a uniform prior, within 20 updates the error is under 150 mm. The odometry
// here is exact, so the motion noise is the one for a well-calibrated walk (0.1 per mm and per
// rad), not the default that covers the simulated walk's 1.6x odometry error.
// Hand-computed: a beacon at (1000, 0) seen straight ahead at 1000 mm and a landmark at
// (0, 1000) seen at +90 deg. The robot is at a - 1000 (cos t, sin t) and (0, 1000) must lie at
// t + 90 deg: 1 - cos t + sin t = 0, so t = 0 or t = -90 deg, and t = -90 deg puts the second
// landmark behind (bearing 180 deg, not 90). The only pose is (0, 0, 0).
TEST(ObservationModel, PoseFromTwoLandmarksHandComputed) {
  std::array<Pose2, 2> out{};
  const int n = posesFromTwoLandmarks({1000.0F, 0.0F}, 0.0F, 1000.0F, {0.0F, 1000.0F}, kPi / 2, out.data(), 2);
  ASSERT_GE(n, 1);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(out[static_cast<std::size_t>(i)].x, 0.0F, 1.0F);
    EXPECT_NEAR(out[static_cast<std::size_t>(i)].y, 0.0F, 1.0F);
    EXPECT_NEAR(out[static_cast<std::size_t>(i)].theta, 0.0F, 1e-3F);
  }
  // A beacon and a goal post from an arbitrary pose: the pose is among the solutions, and every
  // solution reproduces both measurements.
  const Pose2 truth{-500.0F, 300.0F, 0.3F};
  const Vec2 a = field().beacons[0].position;
  const Vec2 b = field().goals[1].leftPost();
  const int m = posesFromTwoLandmarks(a, expectedBearing(truth, a), expectedDistance(truth, a), b,
                                      expectedBearing(truth, b), out.data(), 2);
  ASSERT_GE(m, 1);
  bool found = false;
  for (int i = 0; i < m; ++i) {
    const Pose2& q = out[static_cast<std::size_t>(i)];
    found = found || (std::hypot(q.x - truth.x, q.y - truth.y) < 1.0F && std::fabs(q.theta - truth.theta) < 1e-3F);
    EXPECT_NEAR(wrapAngle(expectedBearing(q, a) - expectedBearing(truth, a)), 0.0F, 1e-3F);
    EXPECT_NEAR(expectedDistance(q, a), expectedDistance(truth, a), 1.0F);
    EXPECT_NEAR(wrapAngle(expectedBearing(q, b) - expectedBearing(truth, b)), 0.0F, 1e-3F);
  }
  EXPECT_TRUE(found);
  // No distance, or non-finite input: no pose.
  EXPECT_EQ(posesFromTwoLandmarks(a, 0.1F, 0.0F, b, 0.2F, out.data(), 2), 0);
  EXPECT_EQ(posesFromTwoLandmarks(a, std::numeric_limits<float>::quiet_NaN(), 900.0F, b, 0.2F, out.data(), 2), 0);
}

// A kidnapped robot that sees a beacon and then, half a second later (after turning its head,
// i.e. a body turn here), a goal post: the pair gives the pose, remembered across the frames and
// moved by the odometry, and the reset draws particles there.
TEST(SelfLocalisation, LandmarkPairSeenApartGivesThePose) {
  SelfLocalisation loc(field(), {}, 5);
  loc.resetTo({1500.0F, -900.0F, 0.0F}, 50.0F, 0.05F);  // confidently somewhere else
  Pose2 truth{-700.0F, 500.0F, 1.0F};
  const Vec2 beacon = field().beacons[0].position;
  const Vec2 post = field().goals[0].rightPost();
  LandmarkPercepts first;
  first.landmarks.push_back({LandmarkType::Beacon, 0, expectedBearing(truth, beacon), expectedDistance(truth, beacon),
                             0.02F, 50.0F, 1.0F});
  loc.update(first, {});
  for (int i = 0; i < 10; ++i) {
    const Pose2 turn{20.0F, 0.0F, 0.25F};
    truth = applyMotion(truth, turn);
    loc.predict(turn);
    loc.update({}, {});
  }
  LandmarkPercepts second;
  second.landmarks.push_back({LandmarkType::GoalPostRight, 0, expectedBearing(truth, post), 0.0F, 0.02F, 0.0F, 1.0F});
  loc.update(second, {});
  ASSERT_GE(loc.pairPoseCount(), 1);
  double best = 1e9;
  for (int i = 0; i < loc.pairPoseCount(); ++i)
    best = std::min(best, static_cast<double>(std::hypot(loc.pairPose(i).x - truth.x, loc.pairPose(i).y - truth.y)));
  EXPECT_LT(best, 50.0);
  int near = 0;
  for (const auto& p : loc.particles()) near += std::hypot(p.pose.x - truth.x, p.pose.y - truth.y) < 200.0F ? 1 : 0;
  EXPECT_GT(near, 10);
}

TEST(SelfLocalisation, ConvergesFromUniformPriorWithin20Updates) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    LocalisationParams params;
    params.transNoisePerMm = 0.1F;
    params.rotNoisePerRad = 0.1F;
    SelfLocalisation loc(field(), params, seed);
    Rng rng(100 + seed);
    Pose2 truth{-900.0F, 400.0F, 0.3F};
    for (int i = 0; i < 20; ++i) {
      // The head scans: the robot turns its view by 0.5 rad per update (as a slow body turn).
      const Pose2 delta{0.0F, 0.0F, 0.5F};
      truth = applyMotion(truth, delta);
      loc.predict(delta);
      loc.update(perceive(truth, rng), {});
    }
    EXPECT_LT(positionError(loc.estimate(), truth), 150.0) << "seed " << seed;
    EXPECT_LT(std::fabs(wrapAngle(loc.estimate().pose.theta - truth.theta)), 0.1) << "seed " << seed;
    EXPECT_GT(loc.estimate().confidence, 0.3F);
    EXPECT_LT(loc.estimate().covariance[0], 150.0F * 150.0F);
  }
}

// The kidnap both kidnap tests play: the robot turns in place at (1200, -600) for `settle`
// updates, then is teleported to (-1500, 900) without the odometry knowing, and turns on.
struct Kidnap {
  double errorBefore = 0.0;      // just before the teleport
  float confidenceBefore = 0.0F;
  int recovered = -1;            // the update after the teleport that is back within 200 mm; -1: none
};
Kidnap kidnapWhileTurning(SelfLocalisation& loc, int settle, int limit) {
  Rng rng(19);
  Pose2 truth{1200.0F, -600.0F, 2.0F};
  const Pose2 turn{0.0F, 0.0F, 0.5F};
  for (int i = 0; i < settle; ++i) {
    truth = applyMotion(truth, turn);
    loc.predict(turn);
    loc.update(perceive(truth, rng), {});
  }
  Kidnap k{positionError(loc.estimate(), truth), loc.estimate().confidence, -1};
  truth = {-1500.0F, 900.0F, -1.0F};
  for (int i = 0; i < limit && k.recovered < 0; ++i) {
    truth = applyMotion(truth, turn);
    loc.predict(turn);
    loc.update(perceive(truth, rng), {});
    if (positionError(loc.estimate(), truth) < 200.0) k.recovered = i;
  }
  return k;
}

TEST(SelfLocalisation, RecoversFromKidnapWithin40Updates) {
  SelfLocalisation loc(field(), {}, 9);
  const Kidnap k = kidnapWhileTurning(loc, 20, 40);
  ASSERT_LT(k.errorBefore, 150.0);
  EXPECT_GE(k.recovered, 0);
  EXPECT_GT(loc.resetParticles(), 0U);
}

TEST(SelfLocalisation, LinePointsHoldThePoseWithoutLandmarks) {
  SelfLocalisation loc(field(), {}, 4);
  const Pose2 truth{600.0F, 900.0F, 0.0F};
  loc.resetTo(truth, 150.0F, 0.15F);
  Rng rng(8);
  for (int i = 0; i < 30; ++i) {
    LinePointPercepts lines;
    // Points on the halfway line (x = 0) and the left side line (y = 1800), robot frame.
    for (int k = -3; k <= 3; ++k) {
      lines.points.push_back(
          {-600.0F + rng.normalf(0, 15), -900.0F + 200.0F * static_cast<float>(k) + rng.normalf(0, 15)});
      lines.points.push_back({200.0F * static_cast<float>(k) + rng.normalf(0, 15), 900.0F + rng.normalf(0, 15)});
    }
    loc.predict({0, 0, 0});
    loc.update({}, lines);
  }
  EXPECT_LT(positionError(loc.estimate(), truth), 120.0);
}

TEST(SelfLocalisation, NaNInfiniteHugeAndContradictoryInputsNeverBreakIt) {
  SelfLocalisation loc(field(), {}, 2);
  Rng rng(3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Pose2 truth{0.0F, -500.0F, 1.0F};
  for (int i = 0; i < 30; ++i) {
    LandmarkPercepts bad = perceive(truth, rng);
    bad.landmarks.push_back({LandmarkType::Beacon, 0, nan, 1000.0F, 0.05F, 100.0F, 1.0F});
    bad.landmarks.push_back({LandmarkType::Beacon, 1, 0.2F, inf, 0.05F, 100.0F, 1.0F});
    bad.landmarks.push_back({LandmarkType::Beacon, 2, 0.2F, 1e30F, nan, nan, 1.0F});
    bad.landmarks.push_back({LandmarkType::Beacon, 200, 0.2F, 1000.0F, 0.05F, 100.0F, 1.0F});  // no such beacon
    bad.landmarks.push_back({LandmarkType::GoalCenter, 7, 0.2F, 0.0F, 0.05F, 0.0F, 1.0F});
    LinePointPercepts lines;
    lines.points.push_back({nan, 1.0F});
    lines.points.push_back({inf, -inf});
    lines.points.push_back({1e30F, 1e30F});
    loc.predict({nan, 0.0F, 0.0F});
    loc.predict({1e9F, 0.0F, 0.0F});
    loc.predict({0.0F, 0.0F, 0.5F});
    truth = applyMotion(truth, {0.0F, 0.0F, 0.5F});
    loc.update(bad, lines);
    const RobotPose& e = loc.estimate();
    ASSERT_TRUE(std::isfinite(e.pose.x) && std::isfinite(e.pose.y) && std::isfinite(e.pose.theta));
    for (const float c : e.covariance) ASSERT_TRUE(std::isfinite(c));
    ASSERT_TRUE(e.confidence >= 0.0F && e.confidence <= 1.0F);
  }
  EXPECT_GT(loc.rejectedObservations(), 0U);
  EXPECT_LT(positionError(loc.estimate(), truth), 200.0);

  // Contradictory observations (a beacon reported where the opposite one is) lower the
  // confidence compared with consistent ones.
  SelfLocalisation good(field(), {}, 5);
  SelfLocalisation confused(field(), {}, 5);
  Rng r1(1), r2(1);
  Pose2 t{500.0F, 300.0F, 0.8F};
  for (int i = 0; i < 20; ++i) {
    t = applyMotion(t, {0.0F, 0.0F, 0.5F});
    good.predict({0.0F, 0.0F, 0.5F});
    confused.predict({0.0F, 0.0F, 0.5F});
    LandmarkPercepts a = perceive(t, r1);
    LandmarkPercepts b = perceive(t, r2);
    for (auto& l : b.landmarks)
      if (l.type == LandmarkType::Beacon) l.id = static_cast<std::uint8_t>(3 - l.id);  // wrong colour pairing
    good.update(a, {});
    confused.update(b, {});
  }
  EXPECT_LT(confused.estimate().confidence, good.estimate().confidence);
}

// Points on the field lines within 1.5 m and +-70 deg of the robot, in its frame (exact).
LinePointPercepts linePointsSeen(const Pose2& truth) {
  LinePointPercepts out;
  const float c = std::cos(truth.theta);
  const float s = std::sin(truth.theta);
  for (const auto& line : field().lines()) {
    const float length = std::hypot(line.to.x - line.from.x, line.to.y - line.from.y);
    for (float t = 0.0F; t <= length && out.points.size() < out.points.capacity(); t += 150.0F) {
      const float fx = line.from.x + (line.to.x - line.from.x) * t / length - truth.x;
      const float fy = line.from.y + (line.to.y - line.from.y) * t / length - truth.y;
      const Vec2 p{c * fx + s * fy, -s * fx + c * fy};
      if (std::hypot(p.x, p.y) < 1500.0F && std::fabs(std::atan2(p.y, p.x)) < 1.2F) out.points.push_back(p);
    }
  }
  return out;
}

// `updates` cycles standing at `truth`, seeing the landmarks in front (perceive) and the lines.
void standSeeing(SelfLocalisation& loc, const Pose2& truth, Rng& rng, int updates) {
  for (int i = 0; i < updates; ++i) {
    loc.predict({0, 0, 0});
    loc.update(perceive(truth, rng), linePointsSeen(truth));
  }
}

// The goal percepts of `seen`, without its beacons: a view with only a goal in it.
LandmarkPercepts goalsOf(const LandmarkPercepts& seen) {
  LandmarkPercepts out;
  for (const auto& l : seen.landmarks)
    if (l.type != LandmarkType::Beacon) out.landmarks.push_back(l);
  return out;
}

// A penalty's return (or any placement the game announces) puts the particles at the given
// poses, evenly; the landmarks then pick the one the robot is at.
TEST(SelfLocalisation, PlacementResetSplitsTheSetAndTheLandmarksPickThePose) {
  SelfLocalisation loc(field(), {}, 21);
  const std::array<Pose2, 2> placements{{{500.0F, 1700.0F, -kPi / 2.0F}, {500.0F, -1700.0F, kPi / 2.0F}}};
  loc.resetToPlacements(placements.data(), 2, 100.0F, 0.15F);
  int near[2] = {0, 0};
  for (const auto& p : loc.particles())
    for (int k = 0; k < 2; ++k)
      if (std::hypot(p.pose.x - placements[static_cast<std::size_t>(k)].x,
                     p.pose.y - placements[static_cast<std::size_t>(k)].y) < 400.0F)
        ++near[k];
  EXPECT_EQ(near[0] + near[1], loc.particleCount());
  EXPECT_NEAR(near[0], loc.particleCount() / 2, 1);
  const Pose2 truth = placements[1];
  Rng rng(5);
  for (int i = 0; i < 5; ++i) {
    loc.predict({0, 0, 0});
    loc.update(perceive(truth, rng), {});
  }
  EXPECT_LT(positionError(loc.estimate(), truth), 150.0);
  EXPECT_LT(std::fabs(wrapAngle(loc.estimate().pose.theta - truth.theta)), 0.15F);
}

// A kick-off placement: most of the set goes to the slot at once, a share of the old set stays,
// and the landmarks then decide between them: at the slot when the robot is there, back at the old
// place when it was not moved after all.
TEST(SelfLocalisation, SeedAroundMovesMostOfTheSetAndTheLandmarksDecide) {
  const Pose2 before{1200.0F, -800.0F, 2.0F};
  const Pose2 slot{-1620.0F, 450.0F, 0.0F};
  for (bool moved : {true, false}) {
    SelfLocalisation loc(field(), {}, 31);
    Rng rng(7);
    loc.resetTo(before, 50.0F, 0.05F);
    for (int i = 0; i < 5; ++i) {
      loc.predict({0, 0, 0});
      loc.update(perceive(before, rng), {});
    }
    ASSERT_LT(positionError(loc.estimate(), before), 150.0);
    loc.seedAround(slot, 0.8F, 100.0F, 0.1F);
    int atSlot = 0, atBefore = 0;
    for (const auto& p : loc.particles()) {
      if (std::hypot(p.pose.x - slot.x, p.pose.y - slot.y) < 400.0F) ++atSlot;
      if (std::hypot(p.pose.x - before.x, p.pose.y - before.y) < 400.0F) ++atBefore;
    }
    EXPECT_NEAR(atSlot, 0.8 * loc.particleCount(), 3);
    EXPECT_NEAR(atBefore, 0.2 * loc.particleCount(), 3);
    EXPECT_LT(positionError(loc.estimate(), slot), 50.0);  // at once, before any landmark
    const Pose2 truth = moved ? slot : before;
    for (int i = 0; i < 8; ++i) {
      loc.predict({0, 0, 0});
      loc.update(perceive(truth, rng), {});
    }
    EXPECT_LT(positionError(loc.estimate(), truth), 150.0) << (moved ? "moved" : "not moved");
    EXPECT_LT(std::fabs(wrapAngle(loc.estimate().pose.theta - truth.theta)), 0.15F);
  }
}

// Poses drawn from a beacon seen far away lie on a circle that leaves the carpet; they are drawn
// again instead of being clamped to the edge, where they piled up as a dense, wrong cluster.
TEST(SelfLocalisation, ResetPosesFromAFarBeaconStayOnTheCarpetNotAtItsEdge) {
  SelfLocalisation loc(field(), {}, 41);
  const float limitX = field().halfLength() + field().fringeEnd;
  const float limitY = field().halfWidth() + field().fringeSide;
  LandmarkPercepts seen;
  // Beacon 0 at (1350, 1950), 3.5 m away: most of that circle is off the carpet.
  seen.landmarks.push_back({LandmarkType::Beacon, 0, 0.3F, 3500.0F, 0.05F, 300.0F, 0.9F});
  int atEdge = 0, resetSeen = 0;
  for (int i = 0; i < 10; ++i) {
    loc.predict({0, 0, 0});
    loc.update(seen, {});
    for (const auto& p : loc.particles())
      if (std::fabs(std::fabs(p.pose.x) - limitX) < 1.0F || std::fabs(std::fabs(p.pose.y) - limitY) < 1.0F) ++atEdge;
  }
  resetSeen = static_cast<int>(loc.resetParticles());
  EXPECT_GT(resetSeen, 100);  // the uniform start fits badly: it did reset from the beacon
  EXPECT_LT(atEdge, 100);     // clamped to the edge instead: 303 here
}

// A blocked turn: the legs turn the robot by 1.2 rad in the odometry while it stands still, and
// it sees only one goal (bearings, no distance) and line points. Reset poses for a bearing alone
// are drawn anywhere on the field, and line points then often fit one of them far away; drawn
// near the estimate (localResetShare), with the heading the bearing gives, they bring the pose
// back where it was.
TEST(SelfLocalisation, LocalResetsRepairABlockedTurnInPlace) {
  const Pose2 truth{-600.0F, 400.0F, 0.4F};
  int stayedNear[2] = {0, 0};
  double worstSum[2] = {0.0, 0.0};
  for (int local = 0; local < 2; ++local) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      LocalisationParams params;
      params.localResetShare = local == 1 ? 0.5F : 0.0F;
      SelfLocalisation loc(field(), params, seed);
      Rng rng(seed + 10);
      loc.resetTo(truth, 50.0F, 0.05F);
      standSeeing(loc, truth, rng, 10);
      double worst = 0.0;
      for (int i = 0; i < 12; ++i) {
        loc.predict({0.0F, 0.0F, 0.1F});  // the robot does not turn
        loc.update(goalsOf(perceive(truth, rng)), linePointsSeen(truth));
        worst = std::max(worst, positionError(loc.estimate(), truth));
      }
      for (int i = 0; i < 25; ++i) {
        loc.predict({0, 0, 0});
        loc.update(goalsOf(perceive(truth, rng)), linePointsSeen(truth));
        worst = std::max(worst, positionError(loc.estimate(), truth));
      }
      stayedNear[local] += worst < 1000.0 ? 1 : 0;
      worstSum[local] += worst;
    }
  }
  // Measured: near the estimate 7 of 8 runs stay within 1 m throughout (worst errors 5.7 m in
  // all), anywhere 3 of 8 (14 m in all).
  EXPECT_GE(stayedNear[1], 6);
  EXPECT_GE(stayedNear[1], stayedNear[0] + 2);
  EXPECT_LT(worstSum[1], 0.6 * worstSum[0]);
}

// In contact the motion noise grows: the same odometry spreads the set more, even standing still.
TEST(SelfLocalisation, ContactWidensTheMotionNoise) {
  auto spreadAfter = [](bool contact, const Pose2& step) {
    SelfLocalisation loc(field(), {}, 3);
    loc.resetTo({0.0F, 0.0F, 0.0F}, 1.0F, 0.001F);
    loc.setContact(contact);
    for (int i = 0; i < 10; ++i) loc.predict(step);
    double mx = 0, my = 0, mt = 0;
    for (const auto& p : loc.particles()) mx += p.pose.x, my += p.pose.y, mt += p.pose.theta;
    const double n = loc.particleCount();
    mx /= n, my /= n, mt /= n;
    double pos = 0, rot = 0;
    for (const auto& p : loc.particles())
      pos += (p.pose.x - mx) * (p.pose.x - mx) + (p.pose.y - my) * (p.pose.y - my), rot += (p.pose.theta - mt) * (p.pose.theta - mt);
    return std::pair<double, double>{std::sqrt(pos / n), std::sqrt(rot / n)};
  };
  for (const Pose2 step : {Pose2{0.0F, 0.0F, 0.0F}, Pose2{10.0F, 0.0F, 0.05F}}) {
    const auto free = spreadAfter(false, step);
    const auto touching = spreadAfter(true, step);
    EXPECT_GT(touching.first, 2.0 * free.first);
    EXPECT_GT(touching.second, 2.0 * free.second);
  }
}

// A blocked turn (the legs turn, the robot does not) seen with one goal only collapses the fit of
// an estimate that was right, and resets draw new particles. Drawn anywhere the goal's bearing
// allows, some land metres away; while the estimate was trusted within globalResetDelay updates,
// all of them stay near it. A kidnap is still found once the delay has passed.
TEST(SelfLocalisation, ResetsOfATrustedEstimateStayNearIt) {
  const Pose2 truth{-900.0F, -500.0F, 0.3F};
  auto run = [&](int delay, std::uint64_t seed) {
    LocalisationParams params;
    params.globalResetDelay = delay;
    SelfLocalisation loc(field(), params, seed);
    Rng rng(seed + 30);
    loc.resetTo(truth, 50.0F, 0.05F);
    standSeeing(loc, truth, rng, 40);
    EXPECT_GE(loc.estimate().confidence, params.trustedConfidence);
    const std::uint64_t resetsBefore = loc.resetParticles();
    int far = 0;
    for (int i = 0; i < 12; ++i) {
      const LandmarkPercepts goalOnly = goalsOf(perceive(truth, rng));
      loc.predict({0.0F, 0.0F, 0.1F});  // blocked: the legs turn, the robot does not
      loc.update(goalOnly, linePointsSeen(truth));
      for (const auto& p : loc.particles())
        far += std::hypot(p.pose.x - truth.x, p.pose.y - truth.y) > 2500.0F ? 1 : 0;
    }
    EXPECT_GT(loc.resetParticles(), resetsBefore);
    return far;
  };
  int farAnywhere = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    EXPECT_EQ(run(25, seed), 0) << "seed " << seed;
    farAnywhere += run(0, seed);
  }
  EXPECT_GT(farAnywhere, 60);  // measured: 155 particle samples over the 4 seeds

  LocalisationParams params;
  params.globalResetDelay = 25;
  // The synthetic beacons' bearings are off by 0.03 rad, ten times vision's: at the floors for
  // vision's (0.03 rad) the estimate before the kidnap is not trusted, and no delay applies.
  params.beaconBearingSigma = params.postBearingSigma = 0.08F;
  SelfLocalisation loc(field(), params, 9);
  // A kidnap still recovers, with the delay added to the kidnap test's 40 updates.
  const Kidnap k = kidnapWhileTurning(loc, 40, 40 + params.globalResetDelay);
  ASSERT_LT(k.errorBefore, 150.0);
  ASSERT_GE(k.confidenceBefore, params.trustedConfidence);  // trusted: the delay applies
  EXPECT_GE(k.recovered, 0);
}

// predict() takes each particle's cosine and sine of the heading from the last weighting
// instead of computing them again. Without motion noise it must move every particle exactly as
// applyMotion does: after an update (resampled, some particles reset), and after the resets that
// change the poses without weighting them (a stale cosine would move them wrongly).
TEST(SelfLocalisation, PredictMovesEveryParticleAsApplyMotionDoes) {
  LocalisationParams params;
  params.transNoiseBase = params.transNoisePerMm = params.transNoisePerRad = 0.0F;
  params.rotNoiseBase = params.rotNoisePerRad = params.rotNoisePerMm = 0.0F;
  SelfLocalisation loc(field(), params, 21);
  Rng rng(22);
  const Pose2 truth{-400.0F, 300.0F, 0.7F};
  const Pose2 step{12.0F, -3.0F, 0.04F};
  auto checkStep = [&](const char* after) {
    std::vector<Pose2> before;
    for (const auto& p : loc.particles()) before.push_back(p.pose);
    loc.predict(step);
    int moved = 0;
    for (std::size_t i = 0; i < before.size(); ++i) {
      Pose2 expected = applyMotion(before[i], step);
      const float limitX = field().halfLength() + field().fringeEnd;
      const float limitY = field().halfWidth() + field().fringeSide;
      expected.x = std::clamp(expected.x, -limitX, limitX);
      expected.y = std::clamp(expected.y, -limitY, limitY);
      const Pose2 got = loc.particles()[i].pose;
      moved += got.x == expected.x && got.y == expected.y && got.theta == expected.theta ? 1 : 0;
    }
    EXPECT_EQ(moved, loc.particleCount()) << "after " << after;
  };
  loc.resetUniform();
  checkStep("resetUniform");
  for (int i = 0; i < 5; ++i) {
    loc.update(perceive(truth, rng), linePointsSeen(truth));
    checkStep("update");
  }
  // A kidnap: the fit collapses, part of the set is drawn anew from the observations.
  const std::uint64_t resetsBefore = loc.resetParticles();
  const Pose2 elsewhere{1500.0F, -900.0F, -2.0F};
  for (int i = 0; i < 3; ++i) {
    loc.update(perceive(elsewhere, rng), linePointsSeen(elsewhere));
    checkStep("update with resets");
  }
  EXPECT_GT(loc.resetParticles(), resetsBefore);
  loc.update(perceive(truth, rng), {});
  loc.resetTo(truth, 100.0F, 0.3F);
  checkStep("resetTo");
  loc.update(perceive(truth, rng), {});
  loc.seedAround(elsewhere, 0.8F, 100.0F, 0.3F);
  checkStep("seedAround");
  loc.update(perceive(truth, rng), {});
  const Pose2 returns[] = {{500.0F, 1700.0F, -1.5F}, {500.0F, -1700.0F, 1.5F}};
  loc.resetToPlacements(returns, 2, 100.0F, 0.3F);
  checkStep("resetToPlacements");
}

// The field's lines are symmetric under a half turn: line points alone fit (x, y, t) and
// (-x, -y, t + pi) alike. Told that the robot stands in the +x half (INITIAL, SET), the filter
// keeps the pose there.
TEST(SelfLocalisation, OwnHalfConstraintChoosesBetweenMirrorPoses) {
  const Pose2 truth{900.0F, 600.0F, 2.6F};
  const std::array<Pose2, 2> both{{truth, {-truth.x, -truth.y, wrapAngle(truth.theta + kPi)}}};
  int inOwnHalf = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SelfLocalisation loc(field(), {}, seed);
    loc.resetToPlacements(both.data(), 2, 60.0F, 0.05F);
    loc.setHalfConstraint(1.0F, 200.0F);
    for (int i = 0; i < 10; ++i) {
      loc.predict({0, 0, 0});
      loc.update({}, linePointsSeen(truth));
    }
    if (positionError(loc.estimate(), truth) < 150.0) ++inOwnHalf;
  }
  EXPECT_EQ(inOwnHalf, 6);
  // Without the constraint the two are equally good, and the mirror pose wins sometimes (here
  // the first hypothesis is the mirror one, which the estimate starts at).
  int mirrored = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SelfLocalisation loc(field(), {}, seed);
    const std::array<Pose2, 2> swapped{{both[1], both[0]}};
    loc.resetToPlacements(swapped.data(), 2, 60.0F, 0.05F);
    for (int i = 0; i < 10; ++i) {
      loc.predict({0, 0, 0});
      loc.update({}, linePointsSeen(truth));
    }
    if (positionError(loc.estimate(), truth) > 1000.0) ++mirrored;
  }
  EXPECT_GT(mirrored, 0);
}

// The ball seen in front, where the teammates put it on the field, picks the true one of two
// mirror poses that the symmetric lines cannot tell apart (the set starts with the mirror pose
// first, which the estimate starts at; without the ball it wins sometimes, see above). The team's
// ball is 100 mm off here, within the 150 mm sigma given.
TEST(SelfLocalisation, TheTeamsBallChoosesBetweenMirrorPoses) {
  const Pose2 truth{900.0F, 600.0F, 2.6F};
  const std::array<Pose2, 2> swapped{{{-truth.x, -truth.y, wrapAngle(truth.theta + kPi)}, truth}};
  const Vec2 seen{700.0F, 200.0F};  // robot frame
  const Pose2 at = applyMotion(truth, {seen.x, seen.y, 0.0F});
  const Vec2 ball{at.x, at.y};
  int right = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SelfLocalisation loc(field(), {}, seed);
    loc.resetToPlacements(swapped.data(), 2, 60.0F, 0.05F);
    for (int i = 0; i < 10; ++i) {
      loc.predict({0, 0, 0});
      loc.setBallReference({ball.x + 100.0F, ball.y}, 150.0F, std::atan2(seen.y, seen.x), std::hypot(seen.x, seen.y), 0.0F);
      loc.update({}, linePointsSeen(truth));
    }
    if (positionError(loc.estimate(), truth) < 150.0) ++right;
    EXPECT_EQ(loc.resetParticles(), 0U) << "the ball is never a reset's source";
  }
  EXPECT_EQ(right, 6);
}

// With LocalisationParams::ballResetShare, a collapse with no landmark in view (line points and the
// ball only) draws reset poses around the team's ball: a set 2.5 m off comes back. Without it
// line points and the ball never reset, and the set stays where it was.
TEST(SelfLocalisation, BallResetsBringALostSetBackWithoutLandmarks) {
  const Pose2 truth{900.0F, 600.0F, 2.6F};
  const Vec2 seen{500.0F, -150.0F};
  const Pose2 at = applyMotion(truth, {seen.x, seen.y, 0.0F});
  auto run = [&](float share, std::uint64_t seed) {
    LocalisationParams params;
    params.ballResetShare = share;
    SelfLocalisation loc(field(), params, seed);
    loc.resetTo({-1300.0F, -600.0F, 0.5F}, 60.0F, 0.05F);
    for (int i = 0; i < 40; ++i) {
      loc.predict({0, 0, 0});
      loc.setBallReference({at.x, at.y}, 100.0F, std::atan2(seen.y, seen.x), std::hypot(seen.x, seen.y), 0.0F);
      loc.update({}, linePointsSeen(truth));
    }
    return std::make_pair(positionError(loc.estimate(), truth), loc.resetParticles());
  };
  int back = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto [error, resets] = run(0.5F, seed);
    EXPECT_GT(resets, 0U);
    if (error < 200.0) ++back;
    const auto [stayed, none] = run(0.0F, seed);
    EXPECT_EQ(none, 0U);
    EXPECT_GT(stayed, 1000.0);
  }
  EXPECT_GE(back, 5);
}

// Invalid balls are ignored, and a reference is used by one update only: the next update without
// one weighs exactly as if there had never been one.
TEST(SelfLocalisation, BallReferenceIsIgnoredWhenInvalidAndLastsOneUpdate) {
  const Pose2 truth{-1200.0F, 400.0F, 0.3F};
  auto run = [&](int variant) {
    SelfLocalisation loc(field(), {}, 9);
    loc.resetTo(truth, 100.0F, 0.1F);
    Rng rng(4);
    for (int i = 0; i < 6; ++i) {
      loc.predict({10.0F, 0.0F, 0.0F});
      const float nan = std::numeric_limits<float>::quiet_NaN();
      if (variant == 1) loc.setBallReference({nan, 0.0F}, 150.0F, 0.1F, 500.0F, 0.0F);
      if (variant == 2) loc.setBallReference({0.0F, 0.0F}, 150.0F, 0.1F, -5.0F, 0.0F);
      if (variant == 3) loc.setBallReference({0.0F, 0.0F}, 0.0F, 0.1F, 500.0F, 0.0F);
      if (variant == 4 && i == 2) loc.setBallReference({0.0F, 0.0F}, 150.0F, 0.1F, 500.0F, 0.0F);
      loc.update(perceive(truth, rng), linePointsSeen(truth));
    }
    return loc.estimate();
  };
  const RobotPose plain = run(0);
  for (int variant = 1; variant <= 3; ++variant) {
    const RobotPose e = run(variant);
    EXPECT_EQ(e.pose.x, plain.pose.x) << variant;
    EXPECT_EQ(e.pose.y, plain.pose.y) << variant;
    EXPECT_EQ(e.confidence, plain.confidence) << variant;
  }
  // A (false) ball 1.4 m from where it is seen changes that update's weights, not later ones.
  const RobotPose once = run(4);
  EXPECT_TRUE(std::isfinite(once.pose.x) && std::isfinite(once.confidence));
  EXPECT_LT(positionError(once, truth), 150.0);
}

// One frame with a single landmark and a false line point (a white robot body) halves the fit
// of a right estimate; averaged over updates it does not reset particles away from it.
TEST(SelfLocalisation, OneFrameWithAFalseLinePointDoesNotReset) {
  const Pose2 truth{-1300.0F, 300.0F, 0.4F};
  auto run = [&](float smoothing) {
    LocalisationParams params;
    params.resetFitSmoothing = smoothing;
    SelfLocalisation loc(field(), params, 13);
    loc.resetTo(truth, 50.0F, 0.05F);
    Rng rng(17);
    standSeeing(loc, truth, rng, 15);
    const std::uint64_t before = loc.resetParticles();
    const LandmarkPercepts all = perceive(truth, rng);
    LandmarkPercepts one;
    one.landmarks.push_back(all.landmarks[0]);
    LinePointPercepts wrong;
    wrong.points.push_back({400.0F, 0.0F});
    const Vec2 f{truth.x + 400.0F * std::cos(truth.theta), truth.y + 400.0F * std::sin(truth.theta)};
    EXPECT_GT(loc.lineDistance(f), 250.0F);  // nowhere near a line
    loc.predict({0, 0, 0});
    loc.update(one, wrong);
    return std::pair{loc.resetParticles() - before, positionError(loc.estimate(), truth)};
  };
  const auto [averaged, averagedError] = run(0.3F);
  const auto [frame, frameError] = run(1.0F);
  EXPECT_EQ(averaged, 0U);
  EXPECT_GT(frame, 0U);  // the frame's own fit (smoothing 1): a reset
  EXPECT_LT(averagedError, 100.0);
}

// Near a goal seen in part (or half hidden by a robot) its centre's bearing is off by up to the
// goal's angular half-width. With the width term that is a plausible error, not an outlier that
// collapses the fit and resets a right estimate.
TEST(SelfLocalisation, GoalCentreSeenInPartNearTheGoalDoesNotReset) {
  const GoalModel& goal = field().goals[1];
  const Pose2 truth{goal.x - 1000.0F, 200.0F, 0.0F};
  auto run = [&](float goalWidthSigma) {
    LocalisationParams params;
    params.goalWidthSigma = goalWidthSigma;
    SelfLocalisation loc(field(), params, 3);
    loc.resetTo(truth, 50.0F, 0.05F);
    const Vec2 post = goal.rightPost();
    for (int i = 0; i < 15; ++i) {
      LandmarkPercepts seen;
      seen.landmarks.push_back(
          {LandmarkType::GoalCenter, 1, expectedBearing(truth, goal.center()) + 0.3F, 0.0F, 0.05F, 0.0F, 0.9F});
      seen.landmarks.push_back({LandmarkType::GoalPostRight, 1, expectedBearing(truth, post), 0.0F, 0.05F, 0.0F, 0.9F});
      loc.predict({0, 0, 0});
      loc.update(seen, {});
    }
    return std::pair{loc.resetParticles(), positionError(loc.estimate(), truth)};
  };
  const auto [withWidth, withWidthError] = run(0.5F);
  const auto [without, withoutError] = run(0.0F);
  EXPECT_EQ(withWidth, 0U);
  EXPECT_GT(without, 0U);
  EXPECT_LT(withWidthError, 150.0);
}

// The match case that kept a robot 1.7 m off for 23 s (Lua vs Lua, seed 3): the blue goal's centre
// and left post seen from 2.8-3 m, the centre's bearing 0.12 rad off (the goal seen in part). By
// the bearings alone a pose 1.7 m away fits better than the truth; the distances (vision's, as
// measured there) tell them apart. The set starts on both, the far one first (which the estimate
// starts at).
TEST(SelfLocalisation, GoalDistanceTellsApartPosesOnTheGoalsBearings) {
  const GoalModel& goal = field().goals[0];
  const Pose2 truth{-105.0F, -1417.0F, 1.44F};
  const Pose2 far{1551.0F, -818.0F, 1.65F};
  const std::array<Pose2, 2> both{{far, truth}};
  auto run = [&](float sigmaFraction, std::uint64_t seed) {
    LocalisationParams params;
    params.goalDistanceSigmaFraction = sigmaFraction;
    SelfLocalisation loc(field(), params, seed);
    loc.resetToPlacements(both.data(), 2, 60.0F, 0.03F);
    for (int i = 0; i < 10; ++i) {
      LandmarkPercepts seen;
      seen.landmarks.push_back({LandmarkType::GoalCenter, 0, expectedBearing(truth, goal.center()) + 0.12F, 2800.0F,
                                0.05F, 420.0F, 0.8F});
      seen.landmarks.push_back({LandmarkType::GoalPostLeft, 0, expectedBearing(truth, goal.leftPost()) + 0.04F,
                                2900.0F, 0.01F, 150.0F, 0.5F});
      loc.predict({0, 0, 0});
      loc.update(seen, {});
    }
    return positionError(loc.estimate(), truth);
  };
  int right = 0;
  int farWithBearingsOnly = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    right += run(0.25F, seed) < 150.0 ? 1 : 0;
    farWithBearingsOnly += run(0.0F, seed) > 1000.0 ? 1 : 0;
  }
  EXPECT_EQ(right, 6);
  EXPECT_EQ(farWithBearingsOnly, 6);
}

// goalDistanceSigmaFraction 0 is the bearing-only model: a goal's distance, whatever it is, does
// not change a thing (the same seed gives the same particles); above 0 it is weighed.
TEST(SelfLocalisation, GoalDistanceIsIgnoredOnlyWhenSwitchedOff) {
  const GoalModel& goal = field().goals[1];
  const Pose2 truth{1200.0F, 300.0F, 0.1F};
  auto particlesAfter = [&](float sigmaFraction, float distance) {
    LocalisationParams params;
    params.goalDistanceSigmaFraction = sigmaFraction;
    SelfLocalisation loc(field(), params, 9);
    for (int i = 0; i < 5; ++i) {
      LandmarkPercepts seen;
      seen.landmarks.push_back(
          {LandmarkType::GoalCenter, 1, expectedBearing(truth, goal.center()), distance, 0.05F, 0.0F, 0.8F});
      loc.predict({10.0F, 0.0F, 0.0F});
      loc.update(seen, {});
    }
    std::vector<float> xs;
    for (const auto& p : loc.particles()) xs.push_back(p.pose.x);
    return xs;
  };
  EXPECT_EQ(particlesAfter(0.0F, 0.0F), particlesAfter(0.0F, 1500.0F));
  EXPECT_NE(particlesAfter(0.25F, 0.0F), particlesAfter(0.25F, 1500.0F));
}

// A goalie 25 cm before its own goal line, facing the goal (Lua vs chaser, seed 6, all messages
// lost): the goal's foot in the image was its back wall, 30 cm behind the line, and the centre's
// distance (55 cm, against 25 cm to the line) pulled the estimate out; a reset then turned it
// round, and it stood in its goal for 137 s believing it faced the field. A measured distance
// anywhere from the goal line to the goal's depth beyond fits: the truth and a pose 30 cm farther
// out keep their share of the set. With a goal of no depth the truth's share goes.
TEST(SelfLocalisation, GoalCentreDistanceAllowsForTheGoalsDepth) {
  const Pose2 truth{-2455.0F, 0.0F, kPi};
  const Pose2 out{-2155.0F, 0.0F, kPi};
  const std::array<Pose2, 2> both{{truth, out}};
  auto truthShare = [&](float depth) {
    FieldModel flat = field();
    flat.goals[0].depth = depth;
    SelfLocalisation loc(flat, LocalisationParams{}, 5);
    loc.resetToPlacements(both.data(), 2, 20.0F, 0.02F);
    for (int i = 0; i < 5; ++i) {
      LandmarkPercepts seen;
      seen.landmarks.push_back({LandmarkType::GoalCenter, 0, 0.0F, 545.0F, 0.3F, 82.0F, 0.6F});
      loc.predict({0, 0, 0});
      loc.update(seen, {});
    }
    int near = 0;
    for (const auto& p : loc.particles()) near += std::hypot(p.pose.x - truth.x, p.pose.y - truth.y) < 100.0F ? 1 : 0;
    return static_cast<double>(near) / static_cast<double>(loc.particles().size());
  };
  EXPECT_GT(truthShare(300.0F), 0.3);
  EXPECT_LT(truthShare(0.0F), 0.05);
}

// Percepts as vision measures them in `trot experiment localization`: beacons' bearings off by
// 0.1 deg (median; 0.3 deg p90) and their distances by 1-2 %, posts' bearings by 0.3 deg (0.7 p90),
// goal centres' by 1.4 deg; landmarks within +-30 deg of the camera's axis (the head scans it).
LandmarkPercepts perceiveLikeVision(const Pose2& truth, float cameraPan, Rng& rng) {
  const PerceptNoise noise{0.003F, 0.02F, 0.01F, 0.02F, {0.025F, 0.006F, 0.006F}, 0.01F};
  return perceiveWith(truth, rng, noise,
                      [&](float bearing) { return std::fabs(wrapAngle(bearing - cameraPan)) < 0.52F; });
}

// With such percepts, the floors of the bearings' sigmas decide how fast a kidnap is found: poses
// drawn from a landmark face it within the floor, and pair poses are kept only when every bearing
// fits within it. The robot stands and its camera scans.
TEST(SelfLocalisation, BearingsWeighedAtVisionsAccuracyFindAKidnapSooner) {
  auto updatesToRecover = [](float leastSigma, std::uint64_t seed) {
    LocalisationParams params;
    params.beaconBearingSigma = params.postBearingSigma = leastSigma;
    params.globalResetDelay = 0;  // what is measured is the resets alone, not the wait for the delay
    SelfLocalisation loc(field(), params, seed);
    Rng rng(seed + 100);
    Pose2 truth{-900.0F, -500.0F, 0.3F};
    loc.resetTo(truth, 50.0F, 0.05F);
    int update = 0;
    auto step = [&] {
      const float pan = 1.2F * std::sin(0.25F * static_cast<float>(update++));
      loc.predict({0, 0, 0});
      loc.update(perceiveLikeVision(truth, pan, rng), {});
    };
    for (int i = 0; i < 40; ++i) step();
    truth = {1300.0F - 200.0F * static_cast<float>(seed % 4), 700.0F, -2.0F + 0.7F * static_cast<float>(seed % 3)};
    for (int i = 0; i < 200; ++i) {
      step();
      if (positionError(loc.estimate(), truth) < 200.0) return i;
    }
    return 200;
  };
  // Measured over the 16 seeds: 183 updates in all at 0.03 rad (worst 29), 416 at 0.08 (one seed
  // not within the 200 updates). With the global-reset delay both also wait for it: 282 against
  // 453 at 25 updates (the default), 329 against 403 at 50.
  int tightSum = 0;
  int looseSum = 0;
  int tightWorst = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const int tight = updatesToRecover(0.03F, seed);
    tightSum += tight;
    tightWorst = std::max(tightWorst, tight);
    looseSum += updatesToRecover(0.08F, seed);
  }
  EXPECT_LE(tightWorst, 40);
  EXPECT_LT(tightSum, 0.6 * looseSum);
}

// A kidnap beside the yellow goal, facing the corner (experiment localization, seed 170): vision
// saw the goal's centre (0.14 rad off, seen in part) and both posts, 1.1 and 1.8 m away, and no
// beacon. The estimate had been trusted, so for globalResetDelay updates resets stay near it;
// bearings alone place them within localResetMm of the old pose, 2.4 m away, and the estimate
// creeps over at most that far per update (in the experiment, with the goal in view only now and
// then, it never got there and later settled on a mirror pose). A near post's distance puts reset
// poses on its circle, where the other post's bearing picks the truth, while the bearing-only
// estimate is still more than a metre away (it then settles 100-250 mm off, where the centre's
// biased bearing pulls it). With bearing floors of 0.03 rad for beacons and posts the set before
// the kidnap is tight, and three of the six seeds need a few more updates: after 4 updates the
// estimates are 205-1380 mm off (3 of 6 within 700), bearings only 1153-2478 mm, at least 876 mm
// farther on every seed.
TEST(SelfLocalisation, NearGoalPostsPlaceResetPoses) {
  const GoalModel& goal = field().goals[1];
  const Pose2 truth{2009.0F, 1232.0F, 0.17F};
  const Pose2 before{-365.0F, 737.0F, 0.42F};  // the trusted estimate before the kidnap
  auto seenFrom = [](const Pose2& pose, LandmarkType type, std::size_t id, Vec2 at) {
    return Landmark{
        type, static_cast<std::uint8_t>(id), expectedBearing(pose, at), expectedDistance(pose, at), 0.01F, 50.0F, 0.8F};
  };
  auto errorAfterKidnap = [&](float rangeMm, std::uint64_t seed, int updates) {
    LocalisationParams params;
    params.postResetRangeMm = rangeMm;
    SelfLocalisation loc(field(), params, seed);
    loc.resetTo(before, 50.0F, 0.05F);
    for (int i = 0; i < 60; ++i) {
      LandmarkPercepts seen;
      for (std::size_t b : {0U, 2U})
        seen.landmarks.push_back(seenFrom(before, LandmarkType::Beacon, b, field().beacons[b].position));
      loc.predict({0, 0, 0});
      loc.update(seen, {});
    }
    EXPECT_GT(loc.estimate().confidence, params.trustedConfidence);
    for (int i = 0; i < updates; ++i) {
      LandmarkPercepts seen;
      seen.landmarks.push_back(
          {LandmarkType::GoalCenter, 1, expectedBearing(truth, goal.center()) + 0.14F, 1043.0F, 0.05F, 150.0F, 0.7F});
      seen.landmarks.push_back(seenFrom(truth, LandmarkType::GoalPostLeft, 1, goal.leftPost()));
      seen.landmarks.push_back(seenFrom(truth, LandmarkType::GoalPostRight, 1, goal.rightPost()));
      loc.predict({0, 0, 0});
      loc.update(seen, {});
    }
    return positionError(loc.estimate(), truth);
  };
  int within = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const double withPosts = errorAfterKidnap(2000.0F, seed, 4);
    const double bearingsOnly = errorAfterKidnap(0.0F, seed, 4);
    within += withPosts < 700.0 ? 1 : 0;
    EXPECT_GT(bearingsOnly, 1000.0) << "seed " << seed;
    EXPECT_GT(bearingsOnly - withPosts, 700.0) << "seed " << seed;
  }
  EXPECT_GE(within, 3);
}

// Posts place reset poses only when near and in pairs, the goal's width apart. Far posts
// (2.2-2.5 m), a lone near post, and a near "pair" 300 mm apart leave the particles bit for bit
// those of bearing-only resets (range 0); a true near pair changes them.
// - The lone post is a match's frame (Lua vs chaser, seed 4, all messages lost): a robot 1.2 m
//   beside the yellow goal's right post, looking along the goal line, saw that post and the
//   goal's centre at nearly one bearing; on the post's circle the same bearings fit a pose beside
//   the left post, facing the other way, and a reset put the estimate there for 40 s.
// - The short pair is a kidnap beside the blue goal (experiment seed 148): seen obliquely, vision
//   gave the goal's back corner as the left post and the left post as the right one, and resets
//   on those circles took the estimate beside the other post; the robot walked off the carpet.
TEST(SelfLocalisation, PostsPlaceResetPosesOnlyNearAndInPairs) {
  auto particlesAfter = [&](float rangeMm, const Pose2& truth, std::size_t goalIndex, const Vec2* leftAt,
                            const Vec2* rightAt) {
    const GoalModel& goal = field().goals[goalIndex];
    const auto id = static_cast<std::uint8_t>(goalIndex);
    LocalisationParams params;
    params.postResetRangeMm = rangeMm;
    SelfLocalisation loc(field(), params, 4);
    for (int i = 0; i < 5; ++i) {
      LandmarkPercepts seen;
      seen.landmarks.push_back({LandmarkType::GoalCenter, id, expectedBearing(truth, goal.center()),
                                expectedDistance(truth, goal.center()), 0.05F, 150.0F, 0.7F});
      for (const auto& [type, at] :
           {std::pair{LandmarkType::GoalPostLeft, leftAt}, std::pair{LandmarkType::GoalPostRight, rightAt}})
        if (at != nullptr)
          seen.landmarks.push_back(
              {type, id, expectedBearing(truth, *at), expectedDistance(truth, *at), 0.01F, 100.0F, 0.6F});
      loc.predict({0, 0, 0});
      loc.update(seen, {});
    }
    std::vector<float> xs;
    for (const auto& p : loc.particles()) xs.push_back(p.pose.x);
    return xs;
  };
  auto sameAsBearingOnly = [&](float rangeMm, const Pose2& truth, std::size_t goal, const Vec2* left,
                               const Vec2* right) {
    return particlesAfter(rangeMm, truth, goal, left, right) == particlesAfter(0.0F, truth, goal, left, right);
  };
  const Vec2 blueLeft = field().goals[0].leftPost();
  const Vec2 blueRight = field().goals[0].rightPost();
  const Pose2 far{-600.0F, -900.0F, kPi};
  EXPECT_TRUE(sameAsBearingOnly(2000.0F, far, 0, &blueLeft, &blueRight));
  EXPECT_FALSE(sameAsBearingOnly(3000.0F, far, 0, &blueLeft, &blueRight));
  const Vec2 yellowLeft = field().goals[1].leftPost();
  const Vec2 yellowRight = field().goals[1].rightPost();
  const Pose2 beside{2566.0F, -1592.0F, -0.19F};
  EXPECT_TRUE(sameAsBearingOnly(2000.0F, beside, 1, nullptr, &yellowRight));
  const Pose2 oblique{-1887.0F, -1167.0F, 2.53F};
  const Vec2 backCorner{blueLeft.x - field().goals[0].depth, blueLeft.y};
  EXPECT_TRUE(sameAsBearingOnly(2000.0F, oblique, 0, &backCorner, &blueLeft));
  EXPECT_FALSE(sameAsBearingOnly(2000.0F, oblique, 0, &blueLeft, &blueRight));
  const Pose2 near{1700.0F, -600.0F, 0.3F};
  EXPECT_FALSE(sameAsBearingOnly(2000.0F, near, 1, &yellowLeft, &yellowRight));
}

}  // namespace
}  // namespace trot::worldmodel
