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

// One field each way; the enum goes as its byte.
void field(Reader& r, std::uint8_t& v) { v = r.u8(); }
void field(Reader& r, std::uint16_t& v) { v = r.u16(); }
void field(Reader& r, std::int16_t& v) { v = r.i16(); }
void field(Reader& r, float& v) { v = r.f32(); }
void field(Reader& r, State& v) { v = static_cast<State>(r.u8()); }
void field(Writer& w, std::uint8_t v) { w.u8(v); }
void field(Writer& w, std::uint16_t v) { w.u16(v); }
void field(Writer& w, std::int16_t v) { w.i16(v); }
void field(Writer& w, float v) { w.f32(v); }
void field(Writer& w, State v) { w.u8(static_cast<std::uint8_t>(v)); }

// The fields after the header, in wire order: the one list that parse reads and encode writes
// (Cursor a Reader with a Data, or a Writer with a const Data).
template <class Cursor, class D>
void dataFields(Cursor& c, D& d) {
  field(c, d.version);
  field(c, d.packetNumber);
  field(c, d.playersPerTeam);
  field(c, d.competitionPhase);
  field(c, d.competitionType);
  field(c, d.gamePhase);
  field(c, d.state);
  field(c, d.setPlay);
  field(c, d.firstHalf);
  field(c, d.kickingTeam);
  field(c, d.secsRemaining);
  field(c, d.secondaryTime);
  for (auto& team : d.teams) {
    field(c, team.teamNumber);
    field(c, team.fieldPlayerColour);
    field(c, team.goalkeeperColour);
    field(c, team.goalkeeper);
    field(c, team.score);
    field(c, team.penaltyShot);
    field(c, team.singleShots);
    field(c, team.messageBudget);
    for (auto& player : team.players) {
      field(c, player.penalty);
      field(c, player.secsTillUnpenalised);
    }
  }
}

// The return packet's fields after its header and version.
template <class Cursor, class D>
void returnFields(Cursor& c, D& d) {
  field(c, d.playerNum);
  field(c, d.teamNum);
  field(c, d.fallen);
  for (auto& v : d.pose) field(c, v);
  field(c, d.ballAge);
  for (auto& v : d.ball) field(c, v);
}
}  // namespace

int Data::teamIndex(std::uint8_t teamNumber) const {
  for (int i = 0; i < 2; ++i)
    if (teams[static_cast<std::size_t>(i)].teamNumber == teamNumber) return i;
  return -1;
}

// The size is checked first, so reading every field stays inside the packet; the values are
// checked after, in wire order.
ParseResult parse(const std::uint8_t* bytes, std::size_t size, Data& out) {
  if (size != kDataSize) return fail(Error::WrongSize, 0, "size", static_cast<int>(size));
  if (std::memcmp(bytes, kDataHeader.data(), 4) != 0) return fail(Error::WrongHeader, 0, "header", bytes[0]);
  Reader r{bytes, 4};
  dataFields(r, out);
  if (out.version != kDataVersion) return fail(Error::WrongVersion, 4, "version", out.version);
  if (out.playersPerTeam > kMaxPlayers) return fail(Error::BadValue, 6, "playersPerTeam", out.playersPerTeam);
  const auto state = static_cast<std::uint8_t>(out.state);
  if (state > kMaxState) return fail(Error::BadValue, 10, "state", state);
  return {};
}

void encode(const Data& data, std::array<std::uint8_t, kDataSize>& bytes) {
  Writer w{bytes.data()};
  for (char c : kDataHeader) w.u8(static_cast<std::uint8_t>(c));
  dataFields(w, data);
}

ParseResult parseReturn(const std::uint8_t* bytes, std::size_t size, ReturnData& out) {
  if (size != kReturnSize) return fail(Error::WrongSize, 0, "size", static_cast<int>(size));
  if (std::memcmp(bytes, kReturnHeader.data(), 4) != 0) return fail(Error::WrongHeader, 0, "header", bytes[0]);
  Reader r{bytes, 4};
  const std::uint8_t version = r.u8();
  if (version != kReturnVersion) return fail(Error::WrongVersion, 4, "version", version);
  returnFields(r, out);
  return {};
}

void encodeReturn(const ReturnData& data, std::array<std::uint8_t, kReturnSize>& bytes) {
  Writer w{bytes.data()};
  for (char c : kReturnHeader) w.u8(static_cast<std::uint8_t>(c));
  w.u8(kReturnVersion);
  returnFields(w, data);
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
