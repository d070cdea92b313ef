#pragma once
// Kick-off placements as data (data/kickoff/*.yaml): where each player stands for a kick-off, in
// the team frame (own goal at -x). The simulator's referee places the robots there and the
// self-locator seeds its particles there, from the same file.
#include <array>
#include <stdexcept>
#include <string>

#include "trot/framework/field_model.hpp"
#include "trot/representations/geometry.hpp"

namespace trot {

class KickoffError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct KickoffPlan {
  static constexpr int kPlayers = 4;
  std::string sourcePath;
  std::string name;
  std::array<Pose2, kPlayers> slots{};    // team frame, player 1..4 at index 0..3
  std::array<Pose2, kPlayers> kicking{};  // the kicking team's slot (where kickingSet)
  std::array<bool, kPlayers> kickingSet{};
  // Player `player`'s slot (team frame); players outside 1..4 get the nearest number's slot.
  Pose2 slot(int player, bool kickingTeam) const;
};

// Parses and checks a plan against `field` (own half, on the field, outside the centre circle
// when receiving). Throws KickoffError naming file:line, key and allowed range.
KickoffPlan parseKickoffPlan(const std::string& yamlText, const std::string& sourceName, const FieldModel& field);
KickoffPlan loadKickoffPlan(const std::string& path, const FieldModel& field);
// data/kickoff/fll2006.yaml, found like the field file (dataPath()).
std::string defaultKickoffPath();

}  // namespace trot
