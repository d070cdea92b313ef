// trot gamecontroller decode FILE...: one JSON object per GameController packet file.
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "trot/protocol/gamecontroller.hpp"

namespace {
namespace gc = trot::protocol::gc;

nlohmann::json teamJson(const gc::TeamInfo& team, std::uint8_t playersPerTeam) {
  nlohmann::json players = nlohmann::json::array();
  const std::size_t count = playersPerTeam == 0 ? gc::kMaxPlayers : playersPerTeam;
  for (std::size_t i = 0; i < count && i < gc::kMaxPlayers; ++i) {
    players.push_back({{"number", i + 1},
                       {"penalty", team.players[i].penalty},
                       {"penalty_name", gc::penaltyName(team.players[i].penalty)},
                       {"secsTillUnpenalised", team.players[i].secsTillUnpenalised}});
  }
  return {{"teamNumber", team.teamNumber},       {"score", team.score},
          {"fieldPlayerColour", team.fieldPlayerColour}, {"goalkeeper", team.goalkeeper},
          {"messageBudget", team.messageBudget}, {"players", players}};
}

void setup(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "gamecontroller", "GameController packets");
  auto* cmd = group.add_subcommand("decode", "print each GameController packet file as one JSON object");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("FILE", *files, "files holding one UDP payload each")->required();
  cmd->callback([files] {
    int failures = 0;
    for (const auto& path : *files) {
      std::ifstream in(path, std::ios::binary);
      if (!in) {
        std::cerr << "trot gamecontroller decode: " << path << ": cannot open\n";
        ++failures;
        continue;
      }
      const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      gc::Data data;
      const gc::ParseResult result = gc::parse(bytes.data(), bytes.size(), data);
      if (!result.ok()) {
        std::cerr << "trot gamecontroller decode: " << path << ": not a GameController v15 packet: " << result.message()
                  << "\n";
        ++failures;
        continue;
      }
      nlohmann::json j = {{"file", path},
                          {"version", data.version},
                          {"packetNumber", data.packetNumber},
                          {"playersPerTeam", data.playersPerTeam},
                          {"state", gc::stateName(data.state)},
                          {"firstHalf", data.firstHalf != 0},
                          {"setPlay", data.setPlay},
                          {"secsRemaining", data.secsRemaining},
                          {"secondaryTime", data.secondaryTime},
                          {"kickingTeam", data.kickingTeam},
                          {"teams", {teamJson(data.teams[0], data.playersPerTeam), teamJson(data.teams[1], data.playersPerTeam)}}};
      std::cout << j.dump() << std::endl;
    }
    trot::tools::exitCode() = failures == 0 ? 0 : 1;
  });
}
}  // namespace

TROT_COMMAND("gamecontroller", setup);
