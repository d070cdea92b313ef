#include "match_external.hpp"

#include <iostream>

namespace trot::tools {
namespace {

// Each process says its team number (red 1, blue 2) and player; the world index is red 1..N,
// then blue 1..N.
bool admitExternal(hal::bridge::Server& server, const MatchOptions& o, const sim::Referee& referee,
                   std::string& error) {
  std::cerr << "waiting for " << o.external << " firmware process(es) on " << o.listen
            << " (start each as: trot-firmware --backend bridge --connect " << o.listen << " --team T --player P)"
            << std::endl;
  const int red = referee.teamNumber(sim::Uniform::Red);
  const int blue = referee.teamNumber(sim::Uniform::Blue);
  return server.admit(
      o.external,
      [&](const protocol::bridge::Hello& hello, std::string& name, std::string& reason) {
        if (hello.team != red && hello.team != blue) {
          reason = "team " + std::to_string(hello.team) + " is not in this match (red " + std::to_string(red) +
                   ", blue " + std::to_string(blue) + ")";
          return -1;
        }
        if (hello.player < 1 || hello.player > o.players) {
          reason =
              "player " + std::to_string(hello.player) + " is not in this match (1.." + std::to_string(o.players) + ")";
          return -1;
        }
        name = std::string(hello.team == red ? "red " : "blue ") + std::to_string(hello.player);
        return (hello.team == red ? 0 : o.players) + hello.player - 1;
      },
      [&](int slot) {
        protocol::bridge::NetworkPlan plan;
        const int team = slot < o.players ? red : blue;
        plan.bindAddress = MatchNetwork::robotAddress(team, slot % o.players + 1);
        plan.sendAddress = 0x7F000001;
        plan.gameControllerPort = static_cast<std::uint16_t>(o.gameControllerPort);
        plan.returnPort = static_cast<std::uint16_t>(o.returnPort);
        plan.teamPortBase = static_cast<std::uint16_t>(o.teamPortBase);
        return plan;
      },
      error);
}

}  // namespace

bool connectExternal(Match& match, const MatchOptions& o, std::string& error) {
  if (!match.network.openHub(error) || !match.bridge.listen(o.listen, error) ||
      !admitExternal(match.bridge, o, match.referee, error))
    return false;
  for (int slot : match.bridge.slots()) match.external[static_cast<std::size_t>(slot)] = true;
  return true;
}

void removeDeparted(Match& match, std::vector<hal::bridge::Departure>& departures, double simTime) {
  for (auto& d : departures) {
    Player& gone = match.players[static_cast<std::size_t>(d.slot)];
    if (!gone.removedReason.empty()) continue;
    gone.removedReason = d.reason;
    gone.removedAt = simTime;
    match.referee.withdraw(d.slot);
    match.network.remove(d.slot);
    std::cerr << "\n"
              << d.name << " " << d.reason << " at t=" << simTime << " s (step " << d.step
              << "); the match goes on without it" << std::endl;
  }
  departures.clear();
}

}  // namespace trot::tools
