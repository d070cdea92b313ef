#pragma once
// Head control: fixed angles, look at a point on the field (robot frame), or one of UChile's
// scans: the ellipse, and the modified ellipse (an ellipse in the upper zone merged with a
// vertical one that sweeps the ground in the lower zone). Every output is clamped into the
// head joints' limits and moves at most `maxSpeedRadPerS` per joint. No allocation.
#include "trot/framework/parameters.hpp"
#include "trot/motion/kinematics.hpp"
#include "trot/representations/motion.hpp"

namespace trot::motion {

enum class ScanPattern : std::uint8_t { Ellipse = 0, ModifiedEllipse = 1 };

// Head control's configurable parameters (docs/parameters.md#motion).
#define TROT_HEAD_PARAMETERS(P)                                                                                   \
  P(param::Float, maxSpeedRadPerS, "motion.head.max_speed", 3.0, (0.1, 10.0), "rad/s",                            \
    "speed limit of each head joint")                                                                             \
  P(param::Float, scanPeriodS, "motion.head.scan_period_s", 4.0, (0.5, 20.0), "s", "period of the ellipse scans") \
  P(param::Float, scanPanAmplitude, "motion.head.scan_pan_amplitude", 1.4, (0.0, 1.62), "rad",                    \
    "half the pan width of the scans")                                                                            \
  P(param::Float, scanTiltCentre, "motion.head.scan_tilt_centre", -0.25, (-1.3, 0.05), "rad",                     \
    "tilt at the middle of the scans")                                                                            \
  P(param::Float, scanTiltAmplitude, "motion.head.scan_tilt_amplitude", 0.2, (0.0, 0.7), "rad",                   \
    "half the tilt height of the ellipse scan")                                                                   \
  P(param::Float, groundTilt, "motion.head.ground_tilt", -1.1, (-1.31, 0.0), "rad",                               \
    "lowest tilt of the modified ellipse, whose lower half sweeps the ground down to it")

struct HeadParameters {
  TROT_PARAMETERS(HeadParameters, TROT_HEAD_PARAMETERS)
  float lookAtHeightMm = 40.0F;  // a looked-at point sits this high (the ball's centre)
};

// The scan's head angles at time t (s): pure function of time, for tests and pictures.
HeadAngles scanAngles(ScanPattern pattern, const HeadParameters& p, double t);

class HeadControl {
 public:
  HeadControl(const RobotModel& model, const HeadParameters& parameters);
  // One motion step: the head joints of `angles` move from `current` towards the request.
  void step(const HeadRequest& request, const BodyPose& body, float dt, const HeadAngles& current,
            HeadAngles& out);
  void resetScan() { scanTime_ = 0.0; }

 private:
  const RobotModel& model_;
  HeadParameters parameters_;
  double scanTime_ = 0.0;
};

}  // namespace trot::motion
