#include "match_feedback.hpp"

#include <unistd.h>

#include <string>

#include "trot/firmware/log_json.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/view/view_json.hpp"

namespace trot::tools {
namespace {

const BehaviorReport* reportOf(const Player& player) {
  if (!player.runtime) return nullptr;
  const Blackboard& board = player.runtime->cognition().blackboard();
  return board.has<BehaviorReport>() ? &board.get<BehaviorReport>() : nullptr;
}

std::string text(const auto& chars) { return firmware::toJson(chars).template get<std::string>(); }

// The error's first line, led by its file:line unless Lua's message already is.
std::string placedMessage(const BehaviorReport& report) {
  const std::string all = text(report.errorText);
  const std::string first = all.substr(0, all.find('\n'));
  const std::string file = text(report.errorFile);
  const std::string place = file + ":" + std::to_string(report.errorLine);
  if (file.empty() || first.find(place) != std::string::npos) return first;
  return place + ": " + first;
}

// The progress bar owns the terminal's last line: clear it before a line of our own.
void startLine(std::ostream& out) {
  if (isatty(STDERR_FILENO) != 0) out << "\r\033[K";
}

}  // namespace

ReloadFeedback::ReloadFeedback(const Match& match) : seen_(match.players.size()) {}

void ReloadFeedback::check(const Match& match, double simTime, std::ostream& out) {
  for (std::size_t i = 0; i < match.players.size(); ++i) {
    const BehaviorReport* report = reportOf(match.players[i]);
    if (report == nullptr) continue;
    Seen& seen = seen_[i];
    if (report->reloads == seen.reloads && report->reloadFailures == seen.failures) continue;
    const sim::SimRobot& robot = match.world.robot(static_cast<int>(i));
    const std::string name = view::robotName(robot.team == sim::Uniform::Red, robot.player);
    startLine(out);
    if (report->reloads != seen.reloads)
      out << "lua " << name << ": reloaded at t=" << simTime << " s (" << report->reloads << " so far), running "
          << text(report->path) << std::endl;
    if (report->reloadFailures != seen.failures) {
      // The first load fails before any edit: the robot then plays the safe behaviour.
      const bool firstLoad = report->reloads == 0 && seen.failures == 0 && !seen.checked;
      out << "lua " << name << ": "
          << (firstLoad ? "loading the behaviours failed" : "reload rejected, old code keeps running")
          << " at t=" << simTime << " s: " << placedMessage(*report) << std::endl;
    }
    seen = {report->reloads, report->reloadFailures, true};
  }
  for (auto& seen : seen_) seen.checked = true;
}

}  // namespace trot::tools
