#include "match_failures.hpp"

#include <stdexcept>

#include "trot/hal/types.hpp"

namespace trot::tools {
namespace {
[[noreturn]] void refuse(const std::string& text, const std::string& why) {
  throw std::invalid_argument("--failure '" + text + "': " + why);
}

double number(const std::string& text, const std::string& part, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(part, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != part.size()) refuse(text, std::string(what) + " '" + part + "' is not a number");
  return v;
}
}  // namespace

FailureSpec parseFailure(const std::string& text, int playersPerTeam) {
  FailureSpec f;
  f.text = text;
  std::string rest = text;
  if (const auto at = rest.find('@'); at != std::string::npos) {
    const std::string when = rest.substr(at + 1);
    rest = rest.substr(0, at);
    const auto dash = when.find('-', 1);
    f.start = number(text, when.substr(0, dash), "start time");
    if (dash != std::string::npos) f.end = number(text, when.substr(dash + 1), "end time");
    if (f.start < 0.0 || f.end <= f.start) refuse(text, "the time must be START or START-END with 0 <= START < END (simulated seconds)");
  }
  if (const auto colon = rest.find(':'); colon != std::string::npos) {
    const std::string robot = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
    if (robot != "all") {
      const bool red = robot.rfind("red", 0) == 0;
      const bool blue = robot.rfind("blue", 0) == 0;
      const std::string number = robot.substr(red ? 3 : blue ? 4 : 0);
      const int player = (red || blue) && number.size() == 1 && number[0] >= '1' && number[0] <= '9' ? number[0] - '0' : 0;
      if (player < 1 || player > playersPerTeam)
        refuse(text, "robot '" + robot + "' is not in this match (red1..red" + std::to_string(playersPerTeam) + ", blue1..blue" +
                         std::to_string(playersPerTeam) + " or all)");
      f.robot = (blue ? playersPerTeam : 0) + player - 1;
    }
  }
  std::string value;
  if (const auto eq = rest.find('='); eq != std::string::npos) {
    value = rest.substr(eq + 1);
    rest = rest.substr(0, eq);
  }
  using K = FailureSpec::Kind;
  if (rest == "camera-off") {
    f.kind = K::CameraOff;
  } else if (rest == "camera-stuck") {
    f.kind = K::CameraStuck;
  } else if (rest == "camera-noisy") {
    f.kind = K::CameraNoisy;
  } else if (rest == "fall") {
    f.kind = K::Fall;
  } else if (rest == "gc-silence") {
    f.kind = K::GameControllerSilence;
  } else if (rest == "joint-stuck") {
    f.kind = K::JointStuck;
    for (std::size_t j = 0; j < hal::kJointCount; ++j)
      if (hal::jointName(static_cast<hal::Joint>(j)) == value) f.joint = static_cast<int>(j);
    if (f.joint < 0) {
      std::string names;
      for (std::size_t j = 0; j < hal::kJointCount; ++j) names += (j ? ", " : "") + std::string(hal::jointName(static_cast<hal::Joint>(j)));
      refuse(text, "joint-stuck needs =JOINT, one of " + names);
    }
  } else if (rest == "team-loss") {
    f.kind = K::TeamLoss;
    f.value = value.empty() ? 1.0 : number(text, value, "loss rate");
    if (f.value < 0.0 || f.value > 1.0) refuse(text, "team-loss rate must be in 0..1");
  } else {
    refuse(text, "unknown failure '" + rest +
                     "' (camera-off, camera-stuck, camera-noisy, joint-stuck=JOINT, fall, team-loss=P, gc-silence)");
  }
  if ((f.kind == K::TeamLoss || f.kind == K::GameControllerSilence) && f.robot >= 0)
    refuse(text, "team-loss and gc-silence affect the whole match: give no robot");
  return f;
}

ActiveNetworkFailures applyFailures(const std::vector<FailureSpec>& failures, double time,
                                    const std::vector<sim::SimBackend*>& backends) {
  ActiveNetworkFailures network;
  std::vector<sim::Failures> wanted(backends.size());
  using K = FailureSpec::Kind;
  for (const auto& f : failures) {
    if (time < f.start || time >= f.end) continue;
    if (f.kind == K::TeamLoss) network.teamLoss = std::max(network.teamLoss, f.value);
    if (f.kind == K::GameControllerSilence) network.gameControllerSilent = true;
    for (std::size_t i = 0; i < backends.size(); ++i) {
      if (f.robot >= 0 && static_cast<std::size_t>(f.robot) != i) continue;
      sim::Failures& w = wanted[i];
      if (f.kind == K::CameraOff) w.camera = sim::Failures::Camera::Off;
      if (f.kind == K::CameraStuck) w.camera = sim::Failures::Camera::Stuck;
      if (f.kind == K::CameraNoisy) w.camera = sim::Failures::Camera::Noisy;
      if (f.kind == K::JointStuck) w.stuckJoint = f.joint;
      if (f.kind == K::Fall) w.fallen = true;
    }
  }
  for (std::size_t i = 0; i < backends.size(); ++i) {
    const sim::Failures& now = backends[i]->failures();
    const sim::Failures& w = wanted[i];
    if (now.camera != w.camera || now.stuckJoint != w.stuckJoint || now.fallen != w.fallen) backends[i]->setFailures(w);
  }
  return network;
}

}  // namespace trot::tools
