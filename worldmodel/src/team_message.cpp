#include "trot/worldmodel/team_message.hpp"

#include <algorithm>
#include <cmath>

#include "trot/util/crc32.hpp"

namespace trot::worldmodel {
namespace {
constexpr std::uint8_t kMagic[3] = {'T', 'R', 'T'};

class Writer {
 public:
  explicit Writer(std::uint8_t* p) : p_(p) {}
  void u8(std::uint8_t v) { *p_++ = v; }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFF));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v & 0xFFFF));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void i16(float v, float scale) {
    const float scaled = std::isfinite(v) ? std::clamp(std::round(v * scale), -32767.0F, 32767.0F) : 0.0F;
    u16(static_cast<std::uint16_t>(static_cast<std::int16_t>(scaled)));
  }
  void unit(float v) { u8(static_cast<std::uint8_t>(std::isfinite(v) ? std::clamp(std::round(v * 255.0F), 0.0F, 255.0F) : 0.0F)); }
  std::uint8_t* position() const { return p_; }

 private:
  std::uint8_t* p_;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* p) : p_(p) {}
  std::uint8_t u8() { return *p_++; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  float i16(float scale) { return static_cast<float>(static_cast<std::int16_t>(u16())) / scale; }
  float unit() { return static_cast<float>(u8()) / 255.0F; }

 private:
  const std::uint8_t* p_;
};

constexpr float kAngleScale = 10000.0F;  // 1e-4 rad
}  // namespace

const char* teamMessageStatusName(TeamMessageStatus status) {
  switch (status) {
    case TeamMessageStatus::Ok: return "ok";
    case TeamMessageStatus::WrongSize: return "wrong size";
    case TeamMessageStatus::BadHeader: return "bad header";
    case TeamMessageStatus::BadVersion: return "bad version";
    case TeamMessageStatus::BadChecksum: return "bad checksum";
    case TeamMessageStatus::BadValue: return "bad value";
  }
  return "unknown";
}

std::size_t encodeTeamMessage(const TeamMessage& m, std::uint8_t* buffer, std::size_t capacity) {
  if (capacity < kTeamMessageSize) return 0;
  Writer w(buffer);
  for (const std::uint8_t c : kMagic) w.u8(c);
  w.u8(kTeamMessageVersion);
  w.u8(m.team);
  w.u8(m.player);
  w.u16(m.sequence);
  const bool poseFinite = std::isfinite(m.pose.x) && std::isfinite(m.pose.y) && std::isfinite(m.pose.theta);
  const bool ballFinite = m.ballValid && std::isfinite(m.ball.x) && std::isfinite(m.ball.y);
  w.u8(static_cast<std::uint8_t>((ballFinite ? 1U : 0U) | (m.chasing ? 2U : 0U)));
  w.u8(m.role);
  w.i16(m.pose.x, 1.0F);
  w.i16(m.pose.y, 1.0F);
  w.i16(std::remainder(m.pose.theta, 6.283185307F), kAngleScale);
  w.unit(poseFinite ? m.poseConfidence : 0.0F);
  w.i16(m.ball.x, 1.0F);
  w.i16(m.ball.y, 1.0F);
  w.i16(m.ballVelocity.x, 1.0F);
  w.i16(m.ballVelocity.y, 1.0F);
  w.u16(static_cast<std::uint16_t>(std::min<std::uint32_t>(m.ballAgeMs, 65535U)));
  w.unit(ballFinite ? m.ballConfidence : 0.0F);
  const float mbd = std::isfinite(m.modifiedBallDistanceMm) ? std::clamp(m.modifiedBallDistanceMm, 0.0F, 65535.0F) : 65535.0F;
  w.u16(static_cast<std::uint16_t>(mbd));
  w.u8(m.strategy);
  w.u8(m.formationPosition);
  w.u8(m.intention);
  w.i16(m.kickTarget.x, 1.0F);
  w.i16(m.kickTarget.y, 1.0F);
  // Reserved bytes keep the layout at a round size for later versions.
  while (w.position() < buffer + kTeamMessageSize - 4) w.u8(0);
  w.u32(crc32(buffer, kTeamMessageSize - 4));
  return kTeamMessageSize;
}

TeamMessageStatus decodeTeamMessage(const std::uint8_t* data, std::size_t size, TeamMessage& out) {
  if (data == nullptr || size != kTeamMessageSize) return TeamMessageStatus::WrongSize;
  if (data[0] != kMagic[0] || data[1] != kMagic[1] || data[2] != kMagic[2]) return TeamMessageStatus::BadHeader;
  if (data[3] != kTeamMessageVersion) return TeamMessageStatus::BadVersion;
  Reader crcReader(data + kTeamMessageSize - 4);
  if (crcReader.u32() != crc32(data, kTeamMessageSize - 4)) return TeamMessageStatus::BadChecksum;
  Reader r(data + 4);
  TeamMessage m;
  m.team = r.u8();
  m.player = r.u8();
  m.sequence = r.u16();
  const std::uint8_t flags = r.u8();
  m.ballValid = (flags & 1U) != 0;
  m.chasing = (flags & 2U) != 0;
  m.role = r.u8();
  m.pose.x = r.i16(1.0F);
  m.pose.y = r.i16(1.0F);
  m.pose.theta = r.i16(kAngleScale);
  m.poseConfidence = r.unit();
  m.ball.x = r.i16(1.0F);
  m.ball.y = r.i16(1.0F);
  m.ballVelocity.x = r.i16(1.0F);
  m.ballVelocity.y = r.i16(1.0F);
  m.ballAgeMs = r.u16();
  m.ballConfidence = r.unit();
  m.modifiedBallDistanceMm = static_cast<float>(r.u16());
  m.strategy = r.u8();
  m.formationPosition = r.u8();
  m.intention = r.u8();
  m.kickTarget.x = r.i16(1.0F);
  m.kickTarget.y = r.i16(1.0F);
  if ((flags & ~3U) != 0 || std::fabs(m.pose.theta) > 3.1416F || m.player == 0) return TeamMessageStatus::BadValue;
  out = m;
  return TeamMessageStatus::Ok;
}

}  // namespace trot::worldmodel
