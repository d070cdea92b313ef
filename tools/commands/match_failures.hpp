#pragma once
// Failure injection for trot match, as PX4's `failure` command: what fails, on which robot, from
// when to when (simulated seconds).
//   --failure KIND[=VALUE][:ROBOT][@START[-END]]
//   KIND: camera-off | camera-stuck | camera-noisy | joint-stuck=JOINT | fall | team-loss=P | gc-silence
//   ROBOT: red1..red4, blue1..blue4 or all (default all)
// e.g. camera-off:red2@10-20, joint-stuck=lf_knee:blue1@5, team-loss=1@0, gc-silence@30
#include <string>
#include <vector>

#include "trot/sim/sim_backend.hpp"

namespace trot::tools {

struct FailureSpec {
  enum class Kind { CameraOff, CameraStuck, CameraNoisy, JointStuck, Fall, TeamLoss, GameControllerSilence } kind{};
  int robot = -1;        // world index; -1: every robot
  int joint = -1;        // JointStuck
  double value = 0.0;    // TeamLoss: the loss rate
  double start = 0.0;    // simulated seconds
  double end = 1e18;
  std::string text;      // as given
};

// Throws std::invalid_argument naming the spec, the part that is wrong and what is allowed.
// Robots are numbered as trot match adds them: red 1..N are 0..N-1, blue 1..N follow.
FailureSpec parseFailure(const std::string& text, int playersPerTeam);

// The failures in force at `time`, applied to the backends and returned for the network.
struct ActiveNetworkFailures {
  double teamLoss = -1.0;  // < 0: none
  bool gameControllerSilent = false;
};
ActiveNetworkFailures applyFailures(const std::vector<FailureSpec>& failures, double time,
                                    const std::vector<sim::SimBackend*>& backends);

}  // namespace trot::tools
