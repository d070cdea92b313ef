#pragma once
// Monte-Carlo self-localisation: odometry motion model with noise growing with the motion;
// beacon (bearing + distance), goal post and goal centre (bearing, plus distance where vision
// gives one) and field-line point observations; and sensor resetting (augmented MCL: short- and
// long-term likelihood averages) so that a kidnapped robot recovers.
#include <array>
#include <cstdint>
#include <vector>

#include "trot/framework/field_model.hpp"
#include "trot/framework/parameters.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"
#include "trot/util/rng.hpp"

namespace trot::worldmodel {

// The filter's configurable parameters (docs/parameters.md#worldmodel). Why some are as they are:
// - odometry_trans_noise: the leg odometry is off by about 14 % per second in the simulator,
//   mostly the carpet's slip; odometry_rot_noise covers about 4 % per second.
// - beacon_bearing_sigma, post_bearing_sigma: vision measures these bearings to 0.3 and 0.7 deg
//   (p90, `trot experiment localization`), far better than a goal centre's, so poses drawn from
//   them face their landmark closely and pair poses with bearings that far off do not pass.
// - beacon_distance_sigma: vision measures a beacon's distance to 1-2 % (median) from the
//   centroids of its bands.
// - goal_distance_sigma: vision measures a goal's distance from its foot in the image, about 15 %
//   off at 3 m (more when the foot is hidden); with bearings alone, two sightings of one goal fit
//   poses metres apart along a circle.
// - post_reset_range_mm: near posts are measured well (0.89-1.18 of the truth within 2.5 m, 5th to
//   95th percentile); far ones and goal centres (seen in part, their foot anywhere on the goal)
//   are not. Beside a goal the beacons are often out of view, and bearings alone leave a kidnapped
//   robot there lost for seconds.
// - local_reset_share: a push or a blocked walk puts the odometry off by a turn and some
//   centimetres, not across the field, and an observation-fitted heading near the old place
//   repairs it; the rest of the reset stays global, for kidnaps.
// - global_reset_delay: in matches most resets of a right estimate follow a push, a false goal
//   post or a white robot body seen as a line, and global poses that fit one frame's symmetric
//   line points take the estimate metres away. trust_updates: a wrong cluster after a kidnap
//   reaches trusted_confidence now and then, but not for long.
#define TROT_LOCALISATION_PARAMETERS(P)                                                                                \
  P(param::Int, particles, "worldmodel.particles", 200, (10, 5000), "",                                                \
    "particles of the self-localisation filter (allocated once at start-up)")                                          \
  P(param::Float, transNoisePerMm, "worldmodel.odometry_trans_noise", 0.3, (0.0, 2.0), "mm/mm",                        \
    "motion noise: translation sigma per mm walked")                                                                   \
  P(param::Float, rotNoisePerRad, "worldmodel.odometry_rot_noise", 0.1, (0.0, 2.0), "rad/rad",                         \
    "motion noise: rotation sigma per rad turned")                                                                     \
  P(param::Float, bearingSigma, "worldmodel.bearing_sigma", 0.08, (0.001, 1.0), "rad",                                 \
    "least sigma of a goal centre's bearing, and of the ball's when it is weighed against the team's ball "            \
    "(vision's own sigma counts when larger)")                                                                         \
  P(param::Float, beaconBearingSigma, "worldmodel.beacon_bearing_sigma", 0.03, (0.001, 1.0), "rad",                    \
    "least sigma of a beacon's bearing (vision's own sigma counts when larger)")                                       \
  P(param::Float, postBearingSigma, "worldmodel.post_bearing_sigma", 0.03, (0.001, 1.0), "rad",                        \
    "least sigma of a goal post's bearing (vision's own sigma counts when larger)")                                    \
  P(param::Float, beaconDistanceSigmaFraction, "worldmodel.beacon_distance_sigma", 0.05, (0.0, 2.0), "",               \
    "least sigma of a beacon's distance, as a share of the distance (vision's own sigma counts when larger)")          \
  P(param::Float, linePointSigma, "worldmodel.line_point_sigma_mm", 30.0, (1.0, 1000.0), "mm",                         \
    "noise of a line point (its distance to the nearest line) at range 0")                                             \
  P(param::Float, linePointSigmaPerMm, "worldmodel.line_point_sigma_per_mm", 0.06, (0.0, 1.0), "mm/mm",                \
    "growth of a line point's noise per mm of range (projection errors grow with it)")                                 \
  P(param::Float, linePointMaxRange, "worldmodel.line_point_max_range_mm", 2000.0, (0.0, 9000.0), "mm",                \
    "line points farther than this are not used")                                                                      \
  P(param::Float, linePointsWorth, "worldmodel.line_points_worth", 3.0, (0.1, 10.0), "",                               \
    "one frame's line points together count as this many independent observations (they share the frame's "            \
    "projection error)")                                                                                               \
  P(param::Float, goalWidthSigma, "worldmodel.goal_width_sigma", 0.5, (0.0, 2.0), "",                                  \
    "a goal centre's bearing sigma grows by this share of the goal's angular half-width at the particle (a "           \
    "goal seen in part puts its centre off by up to that; 0: off)")                                                    \
  P(param::Float, goalDistanceSigmaFraction, "worldmodel.goal_distance_sigma", 0.25, (0.0, 2.0), "",                   \
    "a goal's and a goal post's distance is weighed too, with at least this share of it as its sigma (0: goals "       \
    "are bearing only)")                                                                                               \
  P(param::Float, postResetRangeMm, "worldmodel.post_reset_range_mm", 2000.0, (0.0, 9000.0), "mm",                     \
    "a goal post's distance places reset poses, as a beacon's does, when it is at most this far and the goal's "       \
    "other post is in the frame, the goal's width apart (0: only beacons' distances do; needs "                        \
    "worldmodel.goal_distance_sigma > 0)")                                                                             \
  P(param::Float, resetFitThreshold, "worldmodel.reset_fit_threshold", 0.35, (0.0, 1.0), "",                           \
    "sensor resetting also when the averaged per-observation fit is below this (0: only augmented MCL's "              \
    "likelihood averages)")                                                                                            \
  P(param::Float, resetFitSmoothing, "worldmodel.reset_fit_smoothing", 0.3, (0.0, 1.0), "",                            \
    "weight of each update in the averaged fit that worldmodel.reset_fit_threshold looks at (1: the frame's own fit, " \
    "which one false line point halves)")                                                                              \
  P(param::Float, localResetShare, "worldmodel.local_reset_share", 0.5, (0.0, 1.0), "",                                \
    "share of the particles reset from single observations that are drawn near the estimate (0: all anywhere "         \
    "the observation allows)")                                                                                         \
  P(param::Float, localResetMm, "worldmodel.local_reset_mm", 500.0, (10.0, 5000.0), "mm",                              \
    "how near the estimate the local resets (worldmodel.local_reset_share) are drawn")                                 \
  P(param::Int, globalResetDelay, "worldmodel.global_reset_delay", 25, (0, 1000), "updates",                           \
    "updates without a trusted estimate (worldmodel.trusted_confidence) before resets may draw poses far from "        \
    "it; until then all resets are local (0: global resets at once)")                                                  \
  P(param::Float, trustedConfidence, "worldmodel.trusted_confidence", 0.6, (0.0, 1.0), "",                             \
    "confidence at which the estimate counts as trusted, for worldmodel.global_reset_delay")                           \
  P(param::Int, trustUpdates, "worldmodel.trust_updates", 25, (0, 1000), "updates",                                    \
    "the estimate counts as trusted only after this many updates in a row at worldmodel.trusted_confidence")           \
  P(param::Bool, delayPairResets, "worldmodel.global_reset_delay_pairs", true, (), "",                                 \
    "worldmodel.global_reset_delay holds back landmark-pair poses far from the estimate too (false: only "             \
    "single-observation poses wait)")                                                                                  \
  P(param::Int, pairMemory, "worldmodel.pair_memory", 25, (0, 250), "updates",                                         \
    "how long a seen landmark is remembered for poses from landmark pairs (0: no pair resets)")                        \
  P(param::Float, pairInject, "worldmodel.pair_inject", 0.0, (0.0, 1.0), "",                                           \
    "share of the particles reset around landmark-pair poses when none of them is near the estimate (0: off)")         \
  P(param::Float, ballResetShare, "worldmodel.team_ball_reset_share", 0.0, (0.0, 1.0), "",                             \
    "share of the reset particles not drawn from landmark pairs that are drawn around the team's ball when it "        \
    "is weighed, on the circle of the seen distance (all of them when no landmark is seen; 0: the ball is only "       \
    "weighed, never drawn from)")

struct LocalisationParams {
  TROT_PARAMETERS(LocalisationParams, TROT_LOCALISATION_PARAMETERS)
  // Motion noise (sigma) = base + gain * motion, per update; the configurable gains are above.
  float transNoiseBase = 2.0F;     // mm
  float transNoisePerRad = 20.0F;  // mm per rad turned
  float rotNoiseBase = 0.004F;     // rad
  float rotNoisePerMm = 0.0004F;   // rad per mm travelled
  // Observation noise used when a percept gives none (or less); the configurable ones are above.
  float distanceSigmaFraction = 0.15F;  // of the distance (the ball's, for setBallReference)
  int maxLinePoints = 10;               // line points used per frame (spread over the set)
  float outlierFloor = 0.05F;           // uniform part of each likelihood
  float maxDistanceMm = 9000.0F;        // larger measured distances are impossible on this field
  // Sensor resetting (augmented MCL).
  float alphaSlow = 0.02F;
  float alphaFast = 0.3F;
  float resetRatio = 0.5F;        // reset only when the short-term fit falls below this
                                  // share of the long-term one (frame-to-frame changes of
                                  // what is seen make the plain ratio flicker)
  float maxResetFraction = 0.5F;  // of the particles, per update
  float resetSpread = 80.0F;      // mm, noise on poses drawn from observations
  // In contact with another robot (setContact), the leg odometry is no measure of the motion: a
  // blocked robot's legs walk on, a pushed one moves without walking. The motion noise then grows
  // to these (per mm / per rad of odometry, and a floor per update).
  float contactTransNoisePerMm = 1.0F;
  float contactRotNoisePerRad = 0.6F;
  float contactTransNoiseBase = 6.0F;  // mm per update
  float contactRotNoiseBase = 0.02F;   // rad per update
  // Poses from pairs of landmarks seen within the last pairMemory updates (a beacon's bearing
  // and distance with any other landmark's bearing fix the pose, up to one or two solutions):
  // reset particles are drawn around them (pairShare of the reset), and when none of them is
  // near the estimate (pairAgreeMm / pairAgreeRad), at least pairInject of the set is reset.
  float pairShare = 0.75F;
  float pairAgreeMm = 400.0F;
  float pairAgreeRad = 0.4F;
  float pairSpreadMm = 50.0F;
  float pairSpreadRad = 0.05F;
  int pairEvery = 8;              // updates between checks while not resetting
  float keepClusterRatio = 0.5F;  // the estimate stays with the cluster at the previous
                                  // estimate while it holds this share of the best one's weight
};

class SelfLocalisation {
 public:
  SelfLocalisation(const FieldModel& field, const LocalisationParams& params, std::uint64_t seed);
  // Particles uniform over the field, any heading.
  void resetUniform();
  void resetTo(const Pose2& pose, float spreadMm, float spreadRad);
  // The robot was put down by hand at one of these poses (a penalty's return, a placement):
  // the particles are split evenly between them, and the resetting averages start afresh.
  void resetToPlacements(const Pose2* poses, int count, float spreadMm, float spreadRad);
  // The robot was probably put down at `pose` (a kick-off placement): `share` of the particles are
  // drawn around it, the rest are an even pick of the current set, so landmarks can still prefer
  // the old belief. The remembered landmarks and the resetting averages start afresh, and the
  // estimate moves to `pose` until the next weighted update.
  void seedAround(const Pose2& pose, float share, float spreadMm, float spreadRad);
  // Moves the particles by an odometry delta (robot frame). Non-finite or impossible deltas
  // (more than 1 m or 2 rad in one update) are ignored and counted.
  void predict(const Pose2& odometryDelta);
  // The game says the robot stands in one half (x * sign >= -marginMm): in INITIAL and SET every
  // robot is at a kick-off position of its own half. Particles elsewhere weigh as an outlier
  // observation in the updates until the constraint is cleared (sign 0).
  void setHalfConstraint(float sign, float marginMm) {
    halfSign_ = sign;
    halfMargin_ = marginMm;
  }
  // The robot is probably touching another one (a robot seen very near): predict() uses the
  // contact noise until cleared.
  void setContact(bool contact) { contact_ = contact; }
  // The ball, seen this frame at `bearing` and `distanceMm` (robot frame; distanceSigmaMm its noise,
  // 0: the default share of the distance), is where the teammates put it on the field, `fieldBall`,
  // give or take fieldSigmaMm. The next update weighs it as one more observation, like a beacon
  // (bearing and distance) whose place is that uncertain, and draws LocalisationParams::
  // ballResetShare of its single-observation resets around it. Invalid input is ignored. Cleared
  // by update().
  void setBallReference(Vec2 fieldBall, float fieldSigmaMm, float bearing, float distanceMm, float distanceSigmaMm);
  // Weighs by this frame's observations, resets from them when the likelihood collapses,
  // resamples and updates the estimate.
  void update(const LandmarkPercepts& landmarks, const LinePointPercepts& linePoints);
  const RobotPose& estimate() const { return estimate_; }
  int particleCount() const { return static_cast<int>(particles_.size()); }
  std::uint64_t rejectedObservations() const { return rejected_; }
  std::uint64_t resetParticles() const { return resetCount_; }
  // Poses from landmark pairs found at the last check (diagnostics and tests).
  int pairPoseCount() const { return pairCount_; }
  const Pose2& pairPose(int i) const { return pairPoses_[static_cast<std::size_t>(i)]; }

  struct Particle {
    Pose2 pose;
    float weight = 1.0F;
  };
  const std::vector<Particle>& particles() const { return particles_; }

  // Distance (mm) from a field point to the nearest field line, from the precomputed map.
  float lineDistance(Vec2 fieldPoint) const;

 private:
  struct Observation {
    Vec2 target;
    float bearing = 0.0F;
    float bearingSigma = 0.0F;
    float distance = 0.0F;  // 0: bearing only
    float distanceSigma = 0.0F;
    bool resetDistance = false;  // a distance that places reset poses (beacons; near post pairs)
    float halfWidth = 0.0F;  // a goal centre: half the goal's width (its bearing noise grows with it)
    float distanceSlack = 0.0F;  // a goal centre: its depth (the foot vision sees lies up to that far behind)
  };
  struct Recent {
    Observation observation;
    Vec2 point{};  // the landmark in the robot frame, when some distance is known
    bool hasPoint = false;
    int key = -1;  // type * 64 + id; -1: empty slot
    int age = 0;   // updates since seen
  };
  // postPairs: goalsWithPostPair of the frame (a post places resets only as one of such a pair).
  bool toObservation(const Landmark& landmark, std::uint32_t postPairs, Observation& out) const;
  std::uint32_t goalsWithPostPair(const LandmarkPercepts& landmarks) const;
  void remember(const Landmark& landmark, const Observation& observation);
  void computePairPoses();
  // Drops the pair poses farther than radiusMm from `pose` (order kept).
  void keepPairPosesNear(const Pose2& pose, float radiusMm);
  // Counts the updates since the estimate was last trusted (lostUpdates_).
  void noteTrust();
  Pose2 poseFromObservation(const Observation& observation);
  Pose2 poseFromObservationNear(const Observation& observation, const Pose2& near);
  Pose2 poseFromBall();
  Pose2 uniformPose();  // anywhere on the field, any heading
  Pose2 poseNear(const Pose2& centre, float spreadMm, float spreadRad);
  void clampToCarpet(Pose2& pose) const;
  // update()'s steps (self_localisation_update.cpp).
  struct Tally;
  struct LinePoints;
  std::size_t collectObservations(const LandmarkPercepts& landmarks, Tally& tally);
  void selectLinePoints(const LinePointPercepts& linePoints, Tally& tally, LinePoints& out) const;
  float weigh(const LinePoints& lines);
  void loadLanes();
  void weighLandmarks();
  void weighLinePoints(const LinePoints& lines, float exponent);
  void weighHalfConstraint();
  float normaliseWeights(float exponent);
  float resetShare(float fit);
  float checkPairPoses(std::size_t landmarkCount, bool localOnly, float resetFraction);
  void resample(std::size_t landmarkCount, float resetFraction, bool localOnly);
  void keepByWeight(std::size_t kept);
  Pose2 resetPose(std::size_t landmarkCount, bool ballSource, bool localOnly);
  void computeEstimate(float fit, float badFraction, bool aroundBest = true);
  void buildLineMap();

  const FieldModel& field_;
  LocalisationParams params_;
  bool contact_ = false;
  Rng rng_;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;
  // Cosine and sine of each particle's heading from the last weighting (resampled with it), so
  // predict() need not compute them again; valid only until the poses change. Separate arrays, as
  // the weighting loops read them.
  std::vector<float> cos_, sin_;
  std::vector<float> scratchCos_, scratchSin_;
  bool trigValid_ = false;
  // The particles' x and y as separate arrays, while weighing.
  std::vector<float> laneX_, laneY_;
  std::vector<double> weights_;     // per particle, while weighing
  std::vector<float> lineWeights_;  // per particle: the product of the line points' factors
  std::vector<Observation> observations_;
  Observation ballReference_;  // setBallReference's, for the next update
  bool ballReferenceSet_ = false;
  float ballSeenDistanceSigma_ = 0.0F;  // its parts: the seen distance's noise ...
  float ballFieldSigma_ = 0.0F;         // ... and the team ball's
  std::vector<float> lineMap_;
  int mapWidth_ = 0;
  int mapHeight_ = 0;
  float mapCell_ = 50.0F;
  float mapMinX_ = 0.0F;
  float mapMinY_ = 0.0F;
  float wSlow_ = 0.0F;
  float wFast_ = 0.0F;
  float smoothedFit_ = 0.0F;
  float resetFit_ = -1.0F;
  float halfSign_ = 0.0F;
  float halfMargin_ = 0.0F;  // the fit averaged for the absolute reset (< 0: no update yet)
  std::array<Recent, 12> recent_{};
  std::array<Pose2, 8> pairPoses_{};
  int pairCount_ = 0;
  RobotPose estimate_;
  bool estimateValid_ = false;  // computed from weighted particles at least once
  std::uint64_t rejected_ = 0;
  std::uint64_t resetCount_ = 0;
  std::uint64_t updates_ = 0;
  double fitSum_ = 0.0;
  int lostUpdates_ = 1 << 20;  // updates since the estimate was last trusted
  int goodUpdates_ = 0;        // updates in a row at or above trustedConfidence

 public:
  // Mean per-observation fit over the updates with observations (diagnostics).
  double meanFit() const { return updates_ > 0 ? fitSum_ / static_cast<double>(updates_) : 0.0; }
};

}  // namespace trot::worldmodel
