#include "match_view.hpp"

#include <chrono>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "trot/protocol/gamecontroller.hpp"
#include "trot/view/camera_frame.hpp"
#include "trot/view/world_truth.hpp"

namespace trot::tools {
namespace {

std::uint64_t stepsPerFrameOf(const Config& config) {
  return static_cast<std::uint64_t>(
      std::max<std::int64_t>(1, config.getInt("cognition.period_ms") / config.getInt("motion.period_ms")));
}

// The robots' colour table, for the camera's classes; none when it cannot be read.
std::shared_ptr<const vision::ColorTable> colorTableOf(const Config& config) {
  std::string error;
  auto table = view::robotColorTable(config, error);
  if (!error.empty()) std::cerr << "trot match: view: no colour classes (" << error << ")\n";
  return table;
}

nlohmann::json matchInfo(const MatchOptions& o) {
  auto folder = [](const std::string& behaviors) {
    return behaviors.empty() ? std::string("behaviors/lua") : behaviors;
  };
  auto team = [&folder](const std::string& strategy, const std::string& behaviors) {
    return nlohmann::json{{"strategy", strategy}, {"behaviors", strategy == "lua" ? folder(behaviors) : ""}};
  };
  std::ostringstream title;
  title << "red " << o.redStrategy << " vs blue " << o.blueStrategy << "  |  seed " << o.seed << "  |  " << o.minutes
        << " min, " << o.players << " a side";
  return {{"title", title.str()},
          {"seed", o.seed},
          {"minutes", o.minutes},
          {"players", o.players},
          {"teams", {{"red", team(o.redStrategy, o.redBehaviors)}, {"blue", team(o.blueStrategy, o.blueBehaviors)}}}};
}

}  // namespace

MatchView::MatchView(Match& match, const Config& config, const MatchOptions& o)
    : match_(match), stepsPerFrame_(stepsPerFrameOf(config)), feedback_(match) {
  if (o.view.empty()) return;
  std::vector<view::LiveRobot> robots;
  for (std::size_t i = 0; i < match.players.size(); ++i) {
    const sim::SimRobot& r = match.world.robot(static_cast<int>(i));
    const int team = r.team == sim::Uniform::Red ? match.refereeOptions.redTeam : match.refereeOptions.blueTeam;
    Player& p = match.players[i];
    firmware::ViewProbe* probe = nullptr;
    if (p.runtime) {
      const auto teamPort = static_cast<std::uint16_t>(config.getInt("network.team_port_base") + team);
      probe = probes_.emplace_back(std::make_unique<firmware::ViewProbe>(teamPort)).get();
      p.runtime->attachView(probe);
    }
    robots.push_back({r.team == sim::Uniform::Red, r.player, probe});
  }
  source_ = std::make_unique<view::LiveSource>(match.field, std::move(robots), o.realtime ? 1.0 : 0.0, matchInfo(o),
                                               colorTableOf(config));
  server_ = std::make_unique<view::ViewServer>(*source_);
  std::string error;
  if (!server_->start(o.view, error)) throw std::runtime_error(error);
  std::cerr << "trot match: view on " << server_->url() << std::endl;
}

MatchView::~MatchView() {
  if (source_) source_->controls().release();
  for (auto& p : match_.players)
    if (p.runtime) p.runtime->attachView(nullptr);
}

bool MatchView::stepped(double simTime, std::uint64_t step) {
  if (step % stepsPerFrame_ != 0) return source_ != nullptr;
  feedback_.check(match_, simTime, std::cerr);
  if (!source_) return false;
  publishTruth(simTime);
  source_->controls().frameDone(simTime);
  return true;
}

void MatchView::publishTruth(double simTime) {
  const sim::World& world = match_.world;
  const sim::Referee& referee = match_.referee;
  protocol::gc::Data packet;
  const bool decoded = protocol::gc::parse(referee.packet().data(), referee.packet().size(), packet).ok();
  truth_.valid = true;
  truth_.time = simTime;
  truth_.matchTime = referee.matchTime();
  truth_.secsRemaining = referee.secsRemaining();
  truth_.state = static_cast<std::uint8_t>(referee.state());
  truth_.firstHalf = referee.firstHalf();
  truth_.inPlay = referee.inPlay();
  truth_.redScore = referee.score(sim::Uniform::Red);
  truth_.blueScore = referee.score(sim::Uniform::Blue);
  view::copyWorldTruth(world, match_.external, truth_);
  for (int i = 0; i < truth_.robotCount; ++i) {
    const sim::SimRobot& r = world.robot(i);
    view::RobotTruth& t = truth_.robots[static_cast<std::size_t>(i)];
    const std::size_t slot = static_cast<std::size_t>(r.player - 1);
    if (decoded && slot < protocol::gc::kMaxPlayers) {
      const auto& info = packet.teams[referee.indexOf(r.team)].players[slot];
      t.penalty = info.penalty;
      t.secsTillUnpenalised = info.secsTillUnpenalised;
    }
  }
  source_->publishTruth(truth_);
}

void MatchView::finish(double holdS) {
  if (!source_) return;
  publishTruth(truth_.time);
  source_->controls().release();
  if (holdS > 0.0) {
    std::cerr << "trot match: full time; the view stays on " << server_->url() << " for " << holdS << " s" << std::endl;
    std::this_thread::sleep_for(std::chrono::duration<double>(holdS));
  }
}

}  // namespace trot::tools
