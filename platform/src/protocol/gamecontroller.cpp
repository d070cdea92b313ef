#include "trot/protocol/gamecontroller.hpp"

#include <array>
#include <cstring>

#include "byte_cursor.hpp"

namespace trot::protocol::gc {
namespace {
constexpr std::array<char, 4> kDataHeader = {'R', 'G', 'm', 'e'};
constexpr std::array<char, 4> kReturnHeader = {'R', 'G', 'r', 't'};

using Reader = ByteReader;
using Writer = ByteWriter;

ParseResult fail(Error error, std::size_t offset, std::string_view field, int value) {
  return ParseResult{error, offset, field, value};
}
}  // namespace

int Data::teamIndex(std::uint8_t teamNumber) const {
  for (int i = 0; i < 2; ++i)
    if (teams[static_cast<std::size_t>(i)].teamNumber == teamNumber) return i;
  return -1;
}

ParseResult parse(const std::uint8_t* bytes, std::size_t size, Data& out) {
  if (size != kDataSize) return fail(Error::WrongSize, 0, "size", static_cast<int>(size));
  if (std::memcmp(bytes, kDataHeader.data(), 4) != 0) return fail(Error::WrongHeader, 0, "header", bytes[0]);
  Reader r{bytes, 4};
  out.version = r.u8();
  if (out.version != kDataVersion) return fail(Error::WrongVersion, 4, "version", out.version);
  out.packetNumber = r.u8();
  out.playersPerTeam = r.u8();
  if (out.playersPerTeam > kMaxPlayers) return fail(Error::BadValue, 6, "playersPerTeam", out.playersPerTeam);
  out.competitionPhase = r.u8();
  out.competitionType = r.u8();
  out.gamePhase = r.u8();
  const std::uint8_t state = r.u8();
  if (state > kMaxState) return fail(Error::BadValue, 10, "state", state);
  out.state = static_cast<State>(state);
  out.setPlay = r.u8();
  out.firstHalf = r.u8();
  out.kickingTeam = r.u8();
  out.secsRemaining = r.i16();
  out.secondaryTime = r.i16();
  for (auto& team : out.teams) {
    team.teamNumber = r.u8();
    team.fieldPlayerColour = r.u8();
    team.goalkeeperColour = r.u8();
    team.goalkeeper = r.u8();
    team.score = r.u8();
    team.penaltyShot = r.u8();
    team.singleShots = r.u16();
    team.messageBudget = r.u16();
    for (auto& player : team.players) {
      player.penalty = r.u8();
      player.secsTillUnpenalised = r.u8();
    }
  }
  return {};
}

void encode(const Data& data, std::array<std::uint8_t, kDataSize>& bytes) {
  Writer w{bytes.data()};
  for (char c : kDataHeader) w.u8(static_cast<std::uint8_t>(c));
  w.u8(data.version);
  w.u8(data.packetNumber);
  w.u8(data.playersPerTeam);
  w.u8(data.competitionPhase);
  w.u8(data.competitionType);
  w.u8(data.gamePhase);
  w.u8(static_cast<std::uint8_t>(data.state));
  w.u8(data.setPlay);
  w.u8(data.firstHalf);
  w.u8(data.kickingTeam);
  w.i16(data.secsRemaining);
  w.i16(data.secondaryTime);
  for (const auto& team : data.teams) {
    w.u8(team.teamNumber);
    w.u8(team.fieldPlayerColour);
    w.u8(team.goalkeeperColour);
    w.u8(team.goalkeeper);
    w.u8(team.score);
    w.u8(team.penaltyShot);
    w.u16(team.singleShots);
    w.u16(team.messageBudget);
    for (const auto& player : team.players) {
      w.u8(player.penalty);
      w.u8(player.secsTillUnpenalised);
    }
  }
}

ParseResult parseReturn(const std::uint8_t* bytes, std::size_t size, ReturnData& out) {
  if (size != kReturnSize) return fail(Error::WrongSize, 0, "size", static_cast<int>(size));
  if (std::memcmp(bytes, kReturnHeader.data(), 4) != 0) return fail(Error::WrongHeader, 0, "header", bytes[0]);
  Reader r{bytes, 4};
  const std::uint8_t version = r.u8();
  if (version != kReturnVersion) return fail(Error::WrongVersion, 4, "version", version);
  out.playerNum = r.u8();
  out.teamNum = r.u8();
  out.fallen = r.u8();
  for (auto& v : out.pose) v = r.f32();
  out.ballAge = r.f32();
  for (auto& v : out.ball) v = r.f32();
  return {};
}

void encodeReturn(const ReturnData& data, std::array<std::uint8_t, kReturnSize>& bytes) {
  Writer w{bytes.data()};
  for (char c : kReturnHeader) w.u8(static_cast<std::uint8_t>(c));
  w.u8(kReturnVersion);
  w.u8(data.playerNum);
  w.u8(data.teamNum);
  w.u8(data.fallen);
  for (float v : data.pose) w.f32(v);
  w.f32(data.ballAge);
  for (float v : data.ball) w.f32(v);
}

std::string ParseResult::message() const {
  std::string text = "offset " + std::to_string(offset) + ", field " + std::string(field) + ": ";
  switch (error) {
    case Error::None: return "ok";
    case Error::WrongSize: return text + std::to_string(value) + " bytes, expected 118 (data) or 32 (return)";
    case Error::WrongHeader: return text + "not \"RGme\"/\"RGrt\"";
    case Error::WrongVersion: return text + std::to_string(value) + ", expected 15 (data) or 4 (return)";
    case Error::BadValue:
      return text + std::to_string(value) + (field == "state" ? ", allowed 0..5" : ", allowed 0..20");
  }
  return text;
}

std::string_view stateName(State state) {
  switch (state) {
    case State::Initial: return "initial";
    case State::Ready: return "ready";
    case State::Set: return "set";
    case State::Playing: return "playing";
    case State::Finished: return "finished";
    case State::Standby: return "standby";
  }
  return "unknown";
}

std::string_view penaltyName(std::uint8_t penalty) {
  switch (static_cast<Penalty>(penalty)) {
    case Penalty::None: return "none";
    case Penalty::IllegalBallContact: return "illegal_ball_contact";
    case Penalty::PlayerPushing: return "player_pushing";
    case Penalty::IllegalMotionInSet: return "illegal_motion_in_set";
    case Penalty::InactivePlayer: return "inactive_player";
    case Penalty::IllegalPosition: return "illegal_position";
    case Penalty::LeavingTheField: return "leaving_the_field";
    case Penalty::RequestForPickup: return "request_for_pickup";
    case Penalty::LocalGameStuck: return "local_game_stuck";
    case Penalty::IllegalPositionInSet: return "illegal_position_in_set";
    case Penalty::PlayerStance: return "player_stance";
    case Penalty::Substitute: return "substitute";
    case Penalty::Manual: return "manual";
  }
  return "unknown";
}

std::string_view colourName(std::uint8_t colour) {
  static constexpr std::string_view kNames[] = {"blue",  "red",    "yellow", "black", "white",
                                                "green", "orange", "purple", "brown", "gray"};
  return colour < std::size(kNames) ? kNames[colour] : "unknown";
}

std::string_view errorName(Error error) {
  switch (error) {
    case Error::None: return "none";
    case Error::WrongSize: return "wrong_size";
    case Error::WrongHeader: return "wrong_header";
    case Error::WrongVersion: return "wrong_version";
    case Error::BadValue: return "bad_value";
  }
  return "unknown";
}

}  // namespace trot::protocol::gc
