#pragma once
// Monte-Carlo self-localisation: odometry motion model with noise growing with the motion;
// beacon (bearing + distance), goal post and goal centre (bearing, plus distance where vision
// gives one) and field-line point observations; and sensor resetting (augmented MCL: short- and
// long-term likelihood averages) so that a kidnapped robot recovers.
#include <array>
#include <cstdint>
#include <vector>

#include "trot/framework/field_model.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"
#include "trot/util/rng.hpp"

namespace trot::worldmodel {

struct LocalisationParams {
  int particles = 200;
  // Motion noise (sigma) = base + gain * motion, per update.
  float transNoiseBase = 2.0F;     // mm
  float transNoisePerMm = 0.30F;   // mm per mm travelled (leg odometry is off by about 14 %
                                   // per second in the simulator, mostly the carpet's slip: README)
  float transNoisePerRad = 20.0F;  // mm per rad turned
  float rotNoiseBase = 0.004F;     // rad
  float rotNoisePerRad = 0.10F;    // rad per rad turned (about 4 % per second measured)
  float rotNoisePerMm = 0.0004F;   // rad per mm travelled
  // Observation noise used when a percept gives none (or less).
  float bearingSigma = 0.08F;           // rad
  // Beacons and posts: vision's bearings are off by 0.3 and 0.7 deg (p90, `trot experiment
  // localization`). At 0.08 rad, as for goal centres, poses drawn from them faced their landmark
  // only to within 4.6 deg, and pair poses passed with bearings that far off (README, "Bearings
  // as vision measures them").
  float beaconBearingSigma = 0.03F;     // rad, the least for a beacon's bearing
  float postBearingSigma = 0.03F;       // rad, the least for a goal post's bearing
  float distanceSigmaFraction = 0.15F;  // of the distance (the ball's, for setBallReference)
  // A beacon's distance: at least this share of it as its sigma (vision's own, when larger). Vision
  // measures it to 1-2 % (median) from the bands' centroids; the floor was 0.15 while it read 3-7 %
  // short (its bounding box and the beacon's near side, vision README finding 4).
  float beaconDistanceSigmaFraction = 0.05F;
  float linePointSigma = 30.0F;         // mm, distance to the nearest line, at range 0 ...
  float linePointSigmaPerMm = 0.06F;    // ... growing with the range (projection errors grow)
  float linePointMaxRange = 2000.0F;    // mm; farther line points are not used
  int maxLinePoints = 10;               // line points used per frame (spread over the set)
  float linePointsWorth = 3.0F;         // one frame's line points count as this many independent
                                        // observations (they share the frame's projection error)
  float goalWidthSigma = 0.5F;          // a goal centre's bearing sigma grows by this share of the goal's
                                        // angular half-width at the particle (a goal seen in part, or partly
                                        // hidden by a robot, puts its centre off by up to that; 0: off)
  // A goal's (or goal post's) distance from vision, weighed with at least this share of it as its
  // sigma (0: goals are bearing only). Vision measures it from the goal's foot in the image, about
  // 15 % off at 3 m (more when the foot is hidden); with bearings alone, two sightings of one goal
  // fit poses metres apart along a circle, which kept estimates 1.7 m off for seconds (README).
  float goalDistanceSigmaFraction = 0.25F;
  // A goal post's distance places reset poses (on its circle, as a beacon's does) when vision
  // measures it at most this far and sees the goal's other post in the same frame, as far from it
  // as the goal is wide (0: only beacons' distances place them). Near posts are measured well
  // (0.89-1.18 of the truth within 2.5 m, 5th-95th percentile); far ones and goal centres (seen in
  // part, their foot anywhere on the goal) are not. Beside a goal the beacons are often out of
  // view, and bearings alone left kidnapped robots there lost for seconds (README).
  float postResetRangeMm = 2000.0F;
  float outlierFloor = 0.05F;           // uniform part of each likelihood
  float maxDistanceMm = 9000.0F;        // larger measured distances are impossible on this field
  // Sensor resetting (augmented MCL).
  float alphaSlow = 0.02F;
  float alphaFast = 0.3F;
  float resetRatio = 0.5F;          // reset only when the short-term fit falls below this
                                    // share of the long-term one (frame-to-frame changes of
                                    // what is seen make the plain ratio flicker)
  float maxResetFraction = 0.5F;    // of the particles, per update
  float resetFitThreshold = 0.35F;  // below this mean per-observation fit, reset as well ...
  float resetFitSmoothing = 0.3F;   // ... the fit averaged with this weight per update (1: the frame's
                                    // own fit, which one false line point halves)
  float resetSpread = 80.0F;        // mm, noise on poses drawn from observations
  // Of the reset particles drawn from single observations, this share is drawn near the
  // estimate (within localResetMm) instead of anywhere the observation allows: a push or a
  // blocked walk puts the odometry off by a turn and some centimetres, not across the field, and
  // an observation-fitted heading near the old place repairs it; the rest stay global (kidnaps).
  // In contact with another robot (setContact), the leg odometry is no measure of the motion: a
  // blocked robot's legs walk on, a pushed one moves without walking. The motion noise then grows
  // to these (per mm / per rad of odometry, and a floor per update).
  float contactTransNoisePerMm = 1.0F;
  float contactRotNoisePerRad = 0.6F;
  float contactTransNoiseBase = 6.0F;   // mm per update
  float contactRotNoiseBase = 0.02F;    // rad per update
  float localResetShare = 0.5F;     // 0: off
  float localResetMm = 500.0F;
  // Global resets (anywhere an observation allows, and landmark-pair poses far from the estimate)
  // only once the estimate has not been trusted for globalResetDelay updates; until then every
  // reset is local. In matches most resets of a right estimate follow a push, a false goal post or
  // a white robot body seen as a line, and global poses that fit one frame's symmetric line points
  // took the estimate metres away for seconds (README). 0: off (global resets at once, as before).
  // Trusted: confidence at least trustedConfidence for more than trustUpdates updates in a row (a
  // wrong cluster after a kidnap reaches the confidence now and then, but not for long).
  int globalResetDelay = 25;  // 50 before vision's bearing floors (README, "Bearings as vision measures them")
  float trustedConfidence = 0.6F;
  int trustUpdates = 25;
  bool delayPairResets = true;  // false: landmark-pair poses far from the estimate are drawn at once
                                // (a kidnap's evidence; only single-observation draws wait)
  // Poses from pairs of landmarks seen within the last pairMemory updates (a beacon's bearing
  // and distance with any other landmark's bearing fix the pose, up to one or two solutions):
  // reset particles are drawn around them (pairShare of the reset), and when none of them is
  // near the estimate (pairAgreeMm / pairAgreeRad), at least pairInject of the set is reset.
  int pairMemory = 25;            // updates (about 1 s)
  float pairShare = 0.75F;
  float pairInject = 0.0F;        // off: 0.1 recovered as well but made rare jumps (README)
  float pairAgreeMm = 400.0F;
  float pairAgreeRad = 0.4F;
  float pairSpreadMm = 50.0F;
  float pairSpreadRad = 0.05F;
  int pairEvery = 8;              // updates between checks while not resetting
  // Of the reset particles not drawn from landmark pairs, this share is drawn around the team's
  // ball when one is set (setBallReference): on the circle of the seen distance around it (and all
  // of them when no landmark is seen). 0: the ball is weighed but never drawn from.
  float ballResetShare = 0.0F;
  float keepClusterRatio = 0.5F;    // the estimate stays with the cluster at the previous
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
