#pragma once
// The RoboCup SPL GameController wire format: data struct version 15 (118 bytes, "RGme", sent to
// UDP 3838) and return data version 4 (32 bytes, "RGrt", sent to UDP 3939). Little-endian and
// packed on the wire; these functions read and write bytes one field at a time, so the layout
// never depends on the compiler's struct packing or the host's byte order. Shared by the
// firmware (receiver), the simulator's referee (sender) and the tools (decode).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace trot::protocol::gc {

constexpr std::size_t kDataSize = 118;
constexpr std::uint8_t kDataVersion = 15;
constexpr std::size_t kReturnSize = 32;
constexpr std::uint8_t kReturnVersion = 4;
constexpr std::size_t kMaxPlayers = 20;
constexpr std::size_t kTeamInfoSize = 50;
constexpr std::uint16_t kDataPort = 3838;
constexpr std::uint16_t kReturnPort = 3939;
constexpr std::uint8_t kNoKickingTeam = 255;

// Team colour codes of the GameController (fieldPlayerColour, goalkeeperColour).
constexpr std::uint8_t kColourBlue = 0;
constexpr std::uint8_t kColourRed = 1;
constexpr std::uint8_t kColourYellow = 2;
constexpr std::uint8_t kColourBlack = 3;
constexpr std::uint8_t kColourWhite = 4;
constexpr std::uint8_t kColourGreen = 5;
constexpr std::uint8_t kColourOrange = 6;
constexpr std::uint8_t kColourPurple = 7;
constexpr std::uint8_t kColourBrown = 8;
constexpr std::uint8_t kColourGray = 9;
std::string_view colourName(std::uint8_t colour);  // "blue", ..., "gray", or "unknown"

// Which end of the field a team defends, as -1 for the goal at -x (sky-blue) and +1 for the goal
// at +x (yellow).
// The real GameController keeps a team's colour for the whole game and, at half time, swaps the
// order of the two teams in teams[]: the team listed first stays on the same end. So the side
// follows our index in teams[], given which goal the team listed first defends at this venue.
constexpr double ownGoalSignByIndex(int teamIndex, double firstListedOwnGoalSign) {
  return teamIndex == 0 ? firstListedOwnGoalSign : -firstListedOwnGoalSign;
}
// The Four-Legged League's rule, for GameControllers that swap colours instead: the blue team
// defends the sky-blue goal, the red team the yellow one (NUbots 2006, Fig. 2); other colours
// count as blue.
constexpr double ownGoalSignByColour(std::uint8_t colour) { return colour == kColourRed ? 1.0 : -1.0; }

enum class State : std::uint8_t { Initial = 0, Ready = 1, Set = 2, Playing = 3, Finished = 4, Standby = 5 };
constexpr std::uint8_t kMaxState = 5;

// Penalty codes of the SPL GameController. The Four-Legged League's "illegal defender" (a field
// player in its own goal box) is sent as IllegalPosition.
enum class Penalty : std::uint8_t {
  None = 0,
  IllegalBallContact = 1,
  PlayerPushing = 2,
  IllegalMotionInSet = 3,
  InactivePlayer = 4,
  IllegalPosition = 5,
  LeavingTheField = 6,
  RequestForPickup = 7,
  LocalGameStuck = 8,
  IllegalPositionInSet = 9,
  PlayerStance = 10,
  Substitute = 14,
  Manual = 15,
};

struct RobotInfo {
  std::uint8_t penalty = 0;
  std::uint8_t secsTillUnpenalised = 0;
};

struct TeamInfo {
  std::uint8_t teamNumber = 0;
  std::uint8_t fieldPlayerColour = 0;
  std::uint8_t goalkeeperColour = 0;
  std::uint8_t goalkeeper = 1;
  std::uint8_t score = 0;
  std::uint8_t penaltyShot = 0;
  std::uint16_t singleShots = 0;
  std::uint16_t messageBudget = 0;
  std::array<RobotInfo, kMaxPlayers> players{};
};

struct Data {
  std::uint8_t version = kDataVersion;
  std::uint8_t packetNumber = 0;
  std::uint8_t playersPerTeam = 0;
  std::uint8_t competitionPhase = 0;
  std::uint8_t competitionType = 0;
  std::uint8_t gamePhase = 0;
  State state = State::Initial;
  std::uint8_t setPlay = 0;
  std::uint8_t firstHalf = 1;
  std::uint8_t kickingTeam = kNoKickingTeam;
  std::int16_t secsRemaining = 0;
  std::int16_t secondaryTime = 0;
  std::array<TeamInfo, 2> teams{};

  // Index (0 or 1) of the team with this number, or -1.
  int teamIndex(std::uint8_t teamNumber) const;
};

struct ReturnData {
  std::uint8_t playerNum = 0;
  std::uint8_t teamNum = 0;
  std::uint8_t fallen = 0;
  std::array<float, 3> pose{};  // mm, mm, rad on the field
  float ballAge = -1.0F;        // s since the ball was seen; -1: never
  std::array<float, 2> ball{};  // mm, robot frame
};

enum class Error : std::uint8_t { None, WrongSize, WrongHeader, WrongVersion, BadValue };

// Why a packet was refused: which check, at which byte offset, and a readable message naming
// the field and the allowed range.
struct ParseResult {
  Error error = Error::None;
  std::size_t offset = 0;
  std::string_view field;
  int value = 0;
  bool ok() const { return error == Error::None; }
  // e.g. "offset 4, field version: 12, expected 15". Allocates: not for the loops.
  std::string message() const;
};

// Never reads past `size`; on failure `out` is left in an unspecified but valid state.
ParseResult parse(const std::uint8_t* bytes, std::size_t size, Data& out);
void encode(const Data& data, std::array<std::uint8_t, kDataSize>& bytes);

ParseResult parseReturn(const std::uint8_t* bytes, std::size_t size, ReturnData& out);
void encodeReturn(const ReturnData& data, std::array<std::uint8_t, kReturnSize>& bytes);

std::string_view stateName(State state);  // initial, ready, set, playing, finished, standby
std::string_view penaltyName(std::uint8_t penalty);  // "none", "leaving_the_field", ... or "unknown"
std::string_view errorName(Error error);

}  // namespace trot::protocol::gc
