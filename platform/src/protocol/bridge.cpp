#include "trot/protocol/bridge.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "byte_cursor.hpp"
#include "trot/util/crc32.hpp"

namespace trot::protocol::bridge {
namespace {
ParseResult fail(Error error, std::size_t offset, std::string_view field, std::int64_t value) {
  return ParseResult{error, offset, field, value};
}

ParseResult needSize(std::size_t size, std::size_t expected) {
  if (size != expected) return fail(Error::WrongSize, 0, "payloadSize", static_cast<std::int64_t>(size));
  return {};
}

// A float field that must be finite (NaN and infinities from a broken daemon never reach the
// loops). Returns false and fills `result` otherwise.
bool finite(float value, std::size_t offset, std::string_view field, ParseResult& result) {
  if (std::isfinite(value)) return true;
  result = fail(Error::BadValue, offset, field, 0);
  return false;
}

template <std::size_t N>
bool readFinite(ByteReader& r, std::array<float, N>& out, std::string_view field, ParseResult& result) {
  for (auto& v : out) {
    const std::size_t at = r.at;
    v = r.f32();
    if (!finite(v, at, field, result)) return false;
  }
  return true;
}

std::size_t expectedPayload(Kind kind) {
  switch (kind) {
    case Kind::Hello:
      return kHelloSize;
    case Kind::Welcome:
      return kWelcomeSize;
    case Kind::Sensors:
      return kSensorsSize;
    case Kind::Actuators:
      return kActuatorsSize;
    case Kind::Bye:
      return kByeSize;
    case Kind::Camera:
      return 0;  // variable
    case Kind::Audio:
      return kAudioSize;
  }
  return 0;
}
}  // namespace

std::string_view errorName(Error error) {
  switch (error) {
    case Error::None:
      return "none";
    case Error::Truncated:
      return "truncated";
    case Error::WrongMagic:
      return "wrong_magic";
    case Error::WrongVersion:
      return "wrong_version";
    case Error::WrongKind:
      return "wrong_kind";
    case Error::WrongSize:
      return "wrong_size";
    case Error::BadCrc:
      return "bad_crc";
    case Error::BadValue:
      return "bad_value";
  }
  return "unknown";
}

std::string_view kindName(Kind kind) {
  switch (kind) {
    case Kind::Hello:
      return "hello";
    case Kind::Welcome:
      return "welcome";
    case Kind::Sensors:
      return "sensors";
    case Kind::Camera:
      return "camera";
    case Kind::Actuators:
      return "actuators";
    case Kind::Bye:
      return "bye";
    case Kind::Audio:
      return "audio";
  }
  return "unknown";
}

std::string ParseResult::message() const {
  std::string m = std::string(errorName(error)) + " at offset " + std::to_string(offset) + ", field " +
                  std::string(field) + ": " + std::to_string(value);
  switch (error) {
    // Appended piece by piece: `literal + std::to_string(...)` trips GCC 12's -Wrestrict false
    // positive in the cross builds.
    case Error::WrongVersion:
      m.append(", expected ").append(std::to_string(kVersion));
      break;
    case Error::WrongKind:
      m.append(", expected 1..").append(std::to_string(kMaxKind));
      break;
    case Error::BadValue:
      m += " (not a finite number or out of range)";
      break;
    default:
      break;
  }
  return m;
}

ParseResult decodeHeader(const std::uint8_t* bytes, std::size_t size, Header& out) {
  if (size < kHeaderSize) return fail(Error::Truncated, size, "header", static_cast<std::int64_t>(size));
  if (std::memcmp(bytes, kMagic.data(), kMagic.size()) != 0) return fail(Error::WrongMagic, 0, "magic", bytes[0]);
  ByteReader r{bytes, 4};
  const std::uint8_t version = r.u8();
  if (version != kVersion) return fail(Error::WrongVersion, 4, "version", version);
  const std::uint8_t kind = r.u8();
  if (kind == 0 || kind > kMaxKind) return fail(Error::WrongKind, 5, "kind", kind);
  out.kind = static_cast<Kind>(kind);
  (void)r.u16();
  out.sequence = r.u32();
  out.payloadSize = r.u32();
  if (out.kind == Kind::Camera) {
    if (out.payloadSize < kCameraHeaderSize || out.payloadSize > kMaxPayloadSize)
      return fail(Error::WrongSize, 12, "payloadSize", out.payloadSize);
  } else if (out.payloadSize != expectedPayload(out.kind)) {
    return fail(Error::WrongSize, 12, "payloadSize", out.payloadSize);
  }
  return {};
}

ParseResult checkCrc(const std::uint8_t* frame, std::size_t size) {
  if (size < kHeaderSize + kCrcSize) return fail(Error::Truncated, size, "frame", static_cast<std::int64_t>(size));
  ByteReader r{frame, size - kCrcSize};
  const std::uint32_t stored = r.u32();
  const std::uint32_t computed = crc32(frame, size - kCrcSize);
  if (stored != computed) return fail(Error::BadCrc, size - kCrcSize, "crc", stored);
  return {};
}

std::size_t seal(std::uint8_t* frame, Kind kind, std::uint32_t sequence, std::size_t payloadSize) {
  ByteWriter w{frame};
  w.chars(kMagic);
  w.u8(kVersion);
  w.u8(static_cast<std::uint8_t>(kind));
  w.u16(0);
  w.u32(sequence);
  w.u32(static_cast<std::uint32_t>(payloadSize));
  const std::size_t body = kHeaderSize + payloadSize;
  ByteWriter crc{frame, body};
  crc.u32(crc32(frame, body));
  return body + kCrcSize;
}

ParseResult decode(const std::uint8_t* payload, std::size_t size, Hello& out) {
  if (auto r = needSize(size, kHelloSize); !r.ok()) return r;
  ByteReader r{payload};
  out.team = r.u8();
  out.player = r.u8();
  (void)r.u16();
  out.motionPeriodUs = r.u32();
  out.cameraPeriodUs = r.u32();
  r.chars(out.firmware);
  if (out.team == 0 || out.team == 255) return fail(Error::BadValue, 0, "team", out.team);
  if (out.player == 0 || out.player > 20) return fail(Error::BadValue, 1, "player", out.player);
  return {};
}

std::size_t encode(const Hello& in, std::uint8_t* payload) {
  ByteWriter w{payload};
  w.u8(in.team);
  w.u8(in.player);
  w.u16(0);
  w.u32(in.motionPeriodUs);
  w.u32(in.cameraPeriodUs);
  w.chars(in.firmware);
  w.zeros(kHelloSize - w.at);
  return kHelloSize;
}

ParseResult decode(const std::uint8_t* payload, std::size_t size, Welcome& out) {
  if (auto r = needSize(size, kWelcomeSize); !r.ok()) return r;
  ByteReader r{payload};
  out.accepted = r.u8() != 0;
  out.lockstep = r.u8() != 0;
  out.cameraWidth = r.u16();
  out.cameraHeight = r.u16();
  (void)r.u16();
  out.motionPeriodUs = r.u32();
  out.cameraPeriodUs = r.u32();
  out.network.bindAddress = r.u32();
  out.network.sendAddress = r.u32();
  out.network.gameControllerPort = r.u16();
  out.network.returnPort = r.u16();
  out.network.teamPortBase = r.u16();
  (void)r.u16();
  r.chars(out.text);
  if (out.accepted) {
    if (out.cameraWidth == 0 || out.cameraWidth > hal::kMaxCameraWidth || out.cameraWidth % 2 != 0)
      return fail(Error::BadValue, 2, "cameraWidth", out.cameraWidth);
    if (out.cameraHeight == 0 || out.cameraHeight > hal::kMaxCameraHeight)
      return fail(Error::BadValue, 4, "cameraHeight", out.cameraHeight);
    if (out.motionPeriodUs < 100 || out.motionPeriodUs > 1'000'000)
      return fail(Error::BadValue, 8, "motionPeriodUs", out.motionPeriodUs);
    if (out.cameraPeriodUs < out.motionPeriodUs || out.cameraPeriodUs > 10'000'000)
      return fail(Error::BadValue, 12, "cameraPeriodUs", out.cameraPeriodUs);
  }
  return {};
}

std::size_t encode(const Welcome& in, std::uint8_t* payload) {
  ByteWriter w{payload};
  w.u8(in.accepted ? 1 : 0);
  w.u8(in.lockstep ? 1 : 0);
  w.u16(in.cameraWidth);
  w.u16(in.cameraHeight);
  w.u16(0);
  w.u32(in.motionPeriodUs);
  w.u32(in.cameraPeriodUs);
  w.u32(in.network.bindAddress);
  w.u32(in.network.sendAddress);
  w.u16(in.network.gameControllerPort);
  w.u16(in.network.returnPort);
  w.u16(in.network.teamPortBase);
  w.u16(0);
  w.chars(in.text);
  return kWelcomeSize;
}

ParseResult decode(const std::uint8_t* payload, std::size_t size, Sensors& out) {
  if (auto r = needSize(size, kSensorsSize); !r.ok()) return r;
  ByteReader r{payload};
  ParseResult result;
  out.time = r.i64();
  if (out.time < 0) return fail(Error::BadValue, 0, "time", out.time);
  if (!readFinite(r, out.angles, "angles", result)) return result;
  if (!readFinite(r, out.acceleration, "acceleration", result)) return result;
  if (!readFinite(r, out.gyro, "gyro", result)) return result;
  std::size_t at = r.at;
  out.chestMm = r.f32();
  if (!finite(out.chestMm, at, "chestMm", result)) return result;
  at = r.at;
  out.headMm = r.f32();
  if (!finite(out.headMm, at, "headMm", result)) return result;
  out.chestValid = r.u8() != 0;
  out.headValid = r.u8() != 0;
  out.buttons = r.u8();
  out.cameraFrame = r.u8() != 0;
  return {};
}

std::size_t encode(const Sensors& in, std::uint8_t* payload) {
  ByteWriter w{payload};
  w.i64(in.time);
  for (float v : in.angles) w.f32(v);
  for (float v : in.acceleration) w.f32(v);
  for (float v : in.gyro) w.f32(v);
  w.f32(in.chestMm);
  w.f32(in.headMm);
  w.u8(in.chestValid ? 1 : 0);
  w.u8(in.headValid ? 1 : 0);
  w.u8(in.buttons);
  w.u8(in.cameraFrame ? 1 : 0);
  return kSensorsSize;
}

ParseResult decode(const std::uint8_t* payload, std::size_t size, CameraHeader& out) {
  if (size < kCameraHeaderSize) return fail(Error::WrongSize, 0, "payloadSize", static_cast<std::int64_t>(size));
  ByteReader r{payload};
  out.timestamp = r.i64();
  out.width = r.u16();
  out.height = r.u16();
  if (out.width == 0 || out.width > hal::kMaxCameraWidth || out.width % 2 != 0)
    return fail(Error::BadValue, 8, "width", out.width);
  if (out.height == 0 || out.height > hal::kMaxCameraHeight) return fail(Error::BadValue, 10, "height", out.height);
  if (size != kCameraHeaderSize + out.pixelBytes())
    return fail(Error::WrongSize, 0, "payloadSize", static_cast<std::int64_t>(size));
  return {};
}

std::size_t encode(const CameraHeader& in, std::uint8_t* payload) {
  ByteWriter w{payload};
  w.i64(in.timestamp);
  w.u16(in.width);
  w.u16(in.height);
  w.zeros(kCameraHeaderSize - w.at);
  return kCameraHeaderSize;
}

// A bad value in thousandths for the error report, saturated: a huge float must not overflow it.
static std::int64_t permille(float v) {
  return static_cast<std::int64_t>(std::clamp(static_cast<double>(v) * 1000.0, -9e18, 9e18));
}

ParseResult decode(const std::uint8_t* payload, std::size_t size, Actuators& out) {
  if (auto r = needSize(size, kActuatorsSize); !r.ok()) return r;
  ByteReader r{payload};
  ParseResult result;
  if (!readFinite(r, out.angles, "angles", result)) return result;
  for (auto& s : out.stiffness) {
    const std::size_t at = r.at;
    s = r.f32();
    if (!finite(s, at, "stiffness", result)) return result;
    if (s < 0.0F || s > 1.0F) return fail(Error::BadValue, at, "stiffness", permille(s));
  }
  r.chars(out.motion);
  out.motion.back() = '\0';
  out.motionStep = r.u16();
  (void)r.u16();
  if (!readFinite(r, out.leds, "leds", result)) return result;
  return {};
}

std::size_t encode(const Actuators& in, std::uint8_t* payload) {
  ByteWriter w{payload};
  for (float v : in.angles) w.f32(v);
  for (float v : in.stiffness) w.f32(v);
  w.chars(in.motion);
  w.u16(in.motionStep);
  w.u16(0);
  for (float v : in.leds) w.f32(v);
  return kActuatorsSize;
}

ParseResult decode(const std::uint8_t* payload, std::size_t size, Bye& out) {
  if (auto r = needSize(size, kByeSize); !r.ok()) return r;
  ByteReader r{payload};
  const std::uint8_t reason = r.u8();
  if (reason > static_cast<std::uint8_t>(ByeReason::ProtocolError)) return fail(Error::BadValue, 0, "reason", reason);
  out.reason = static_cast<ByeReason>(reason);
  r.at = 4;
  r.chars(out.text);
  out.text.back() = '\0';
  return {};
}

std::size_t encode(const Bye& in, std::uint8_t* payload) {
  ByteWriter w{payload};
  w.u8(static_cast<std::uint8_t>(in.reason));
  w.zeros(3);
  w.chars(in.text);
  return kByeSize;
}

ParseResult decode(const std::uint8_t* payload, std::size_t size, Audio& out) {
  if (auto r = needSize(size, kAudioSize); !r.ok()) return r;
  ByteReader r{payload};
  out.timestamp = r.i64();
  if (out.timestamp < 0) return fail(Error::BadValue, 0, "timestamp", out.timestamp);
  out.sequence = r.u32();
  if (out.sequence == 0) return fail(Error::BadValue, 8, "sequence", 0);
  (void)r.u32();
  for (auto& sample : out.samples) sample = r.i16();
  return {};
}

std::size_t encode(const Audio& in, std::uint8_t* payload) {
  ByteWriter w{payload};
  w.i64(in.timestamp);
  w.u32(static_cast<std::uint32_t>(in.sequence));
  w.u32(0);
  for (const std::int16_t sample : in.samples) w.i16(sample);
  return kAudioSize;
}

}  // namespace trot::protocol::bridge
