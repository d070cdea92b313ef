#pragma once
// Head control: fixed angles, look at a point on the field (robot frame), or one of UChile's
// scans: the ellipse, and the modified ellipse (an ellipse in the upper zone merged with a
// vertical one that sweeps the ground in the lower zone). Every output is clamped into the
// head joints' limits and moves at most `maxSpeedRadPerS` per joint. No allocation.
#include "trot/motion/kinematics.hpp"
#include "trot/representations/motion.hpp"

namespace trot::motion {

enum class ScanPattern : std::uint8_t { Ellipse = 0, ModifiedEllipse = 1 };

struct HeadParameters {
  float maxSpeedRadPerS = 3.0F;
  float scanPeriodS = 4.0F;
  float scanPanAmplitude = 1.4F;   // rad
  float scanTiltCentre = -0.25F;   // rad
  float scanTiltAmplitude = 0.2F;  // rad, the horizontal ellipse's half height
  float groundTilt = -1.1F;        // rad, where the modified ellipse's lower half reaches
  float lookAtHeightMm = 40.0F;    // a looked-at point sits this high (the ball's centre)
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
