#pragma once
// Ball tracking after Jolly Pochie's report, section 3.3: three Monte-Carlo variants (Fig. 3.2,
// Fig. 3.2 + 3.5, Fig. 3.6) and a constant-velocity Kalman filter to compare against. All
// trackers work in one plane frame (the robot frame on the robot), in mm and mm per frame.
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "trot/representations/geometry.hpp"

namespace trot::worldmodel {

struct Box {
  float minX = -3000.0F;
  float maxX = 3000.0F;
  float minY = -3000.0F;
  float maxY = 3000.0F;
  bool contains(Vec2 p) const { return p.x >= minX && p.x <= maxX && p.y >= minY && p.y <= maxY; }
};

enum class BallMethod : std::uint8_t {
  TwoSets,           // Fig. 3.6 with the improvements of docs/results/ball-tracking.md (firmware default)
  TwoSetsLiteral,    // Fig. 3.6 exactly as printed
  PositionOnly,      // Fig. 3.2
  PositionVelocity,  // Fig. 3.2 with Fig. 3.5 inserted after step 10
  Kalman,            // constant-velocity Kalman filter
};
std::optional<BallMethod> parseBallMethod(std::string_view name);
std::string_view ballMethodName(BallMethod method);

struct BallTrackerParams {
  int samples = 500;  // n, and m for the velocity set (report: n = 500)
  // Position scores (report: tau = 0.008, maxup = 0.1, maxdown = 0.05, t = 0.15).
  float tau = 0.008F;
  float maxUp = 0.1F;
  float maxDown = 0.05F;
  float threshold = 0.15F;
  // Velocity scores (report: tau_v = 0.08, maxup_v = 1.0, maxdown_v = 0.1; t_v is not given,
  // t is reused).
  float tauV = 0.08F;
  float maxUpV = 1.0F;
  float maxDownV = 0.1F;
  float thresholdV = 0.15F;
  // "Out of the field": samples leaving this box are randomised inside it.
  Box region{};
  float maxSpeed = 150.0F;  // mm/frame; randomised velocities are uniform in +-maxSpeed
  // Improvements over the printed procedure (docs/results/ball-tracking.md). The literal variants switch them off.
  bool injectNearObservation = true;  // randomise around the observation, not over the whole box
  float injectSigma = 60.0F;          // mm
  float injectSigmaV = 8.0F;          // mm/frame, around the observed velocity
  int velocityWindow = 6;             // observations in the velocity fit; 2 = (p_o - p_last)/dt
  int twoSetsVelocityWindow = 16;     // the same for two-sets, whose break detection (below)
                                      // restarts the fit at a rebound, so it can afford a long one
  int velocityMaxGap = 12;            // frames; older observations leave the fit
  int velocityMinObservations = 3;    // v_o needs this many; 2 = from the second sighting on
  float diffusion = 25.0F;            // mm per frame of position noise in the motion step
  float diffusionV = 1.5F;            // mm/frame per frame of velocity noise
  bool drawVelocity = true;           // move each position sample by a velocity drawn from the
                                      // velocity set by score, not all by the mean v_e
  bool ageCorrection = true;          // two-sets: a position sample moves as if the current v_e
                                      // had held since it was drawn (p = p_birth + v_e * age)
  float gateDistance = 250.0F;        // mm; a position sample farther from the observation is
                                      // randomised like one out of the field (0: off)
  float velocityBreak = 180.0F;       // mm (scaled by the extrapolation's uncertainty); two
                                      // observations in a row this far off the fitted line
                                      // restart the fit and the velocity set (0: off)
  // Kalman filter.
  float kalmanAccelSigma = 4.0F;           // mm/frame^2, white acceleration
  float kalmanRadialSigma = 64.0F;         // mm, along the line of sight (distance is the weak part)
  float kalmanTangentialSigma = 15.0F;     // mm, across it
  float kalmanInitialSpeedSigma = 100.0F;  // mm/frame
};

// The parameters with every improvement switched off: the procedure exactly as printed.
BallTrackerParams literalBallParams(BallTrackerParams base = {});

struct BallEstimate {
  Vec2 position;
  Vec2 velocity;  // mm per frame
  bool valid = false;
};

class BallTracker {
 public:
  virtual ~BallTracker() = default;
  virtual void reset() = 0;
  // One frame. `observation` is null when the ball is not seen. Frames must not go backwards;
  // a jump of k frames predicts k frames ahead (capped at velocityMaxGap).
  virtual const BallEstimate& update(const Vec2* observation, std::int64_t frame) = 0;
  // Applies a rigid motion of the frame (the robot's own motion, inverted) to everything held.
  virtual void transform(const Pose2& motion) = 0;
  virtual const BallEstimate& estimate() const = 0;
};

// Allocates the sample sets here, once; update() never allocates.
std::unique_ptr<BallTracker> makeBallTracker(BallMethod method, const BallTrackerParams& params, std::uint64_t seed);

}  // namespace trot::worldmodel
