#pragma once
// The bridge wire format between the firmware (`trot-firmware --backend bridge`) and a hardware
// daemon: the robot's own servo/camera daemon, or the simulator serving the same protocol for
// hardware-in-the-loop tests. Documented with field tables in platform/BRIDGE.md.
//
// Every message is one frame: a 16-byte header, a payload whose size depends on the kind, and a
// CRC-32 over header and payload. Little-endian, written and read one field at a time, so the
// layout never depends on the compiler or the host. Fixed sizes everywhere: encoding and
// decoding never allocate, so both run inside the loops.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "trot/hal/types.hpp"

namespace trot::protocol::bridge {

constexpr std::array<char, 4> kMagic{'T', 'B', 'R', 'G'};
constexpr std::uint8_t kVersion = 2;  // 2: the audio frame
constexpr std::size_t kHeaderSize = 16;
constexpr std::size_t kCrcSize = 4;
constexpr std::size_t kNameSize = 32;
constexpr std::size_t kTextSize = 64;

enum class Kind : std::uint8_t {
  Hello = 1,      // firmware -> daemon: who I am
  Welcome = 2,    // daemon -> firmware: accepted or refused, timing, network plan
  Sensors = 3,    // daemon -> firmware: one motion step's sensors
  Camera = 4,     // daemon -> firmware: one camera frame (sent before the Sensors of its step)
  Actuators = 5,  // firmware -> daemon: joint targets and LEDs, answering one Sensors frame
  Bye = 6,        // either side: the session ends, with a reason
  Audio = 7,      // daemon -> firmware: one block of microphone sound (sent before the Sensors of its step)
};
constexpr std::uint8_t kMaxKind = 7;

// Payload sizes (bytes). Camera is kCameraHeaderSize plus width * height * 2 pixel bytes.
constexpr std::size_t kHelloSize = 48;
constexpr std::size_t kWelcomeSize = 96;
constexpr std::size_t kSensorsSize = 104;
constexpr std::size_t kCameraHeaderSize = 16;
constexpr std::size_t kActuatorsSize = 188;
constexpr std::size_t kByeSize = 68;
constexpr std::size_t kAudioSize = 16 + hal::kAudioBlockSamples * 2;
constexpr std::size_t kMaxPayloadSize = kCameraHeaderSize + hal::kMaxCameraBytes;
constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayloadSize + kCrcSize;

struct Header {
  Kind kind = Kind::Hello;
  std::uint32_t sequence = 0;  // motion step (Sensors, Actuators) or camera frame number
  std::uint32_t payloadSize = 0;
};

struct Hello {
  std::uint8_t team = 0;
  std::uint8_t player = 0;
  std::uint32_t motionPeriodUs = 0;
  std::uint32_t cameraPeriodUs = 0;
  std::array<char, kNameSize> firmware{};  // version string, zero-padded
};

// Where the firmware's UDP ports go. Zero fields mean "keep the firmware's own configuration".
struct NetworkPlan {
  std::uint32_t bindAddress = 0;  // IPv4, host order: the address this robot's ports bind to
  std::uint32_t sendAddress = 0;  // where datagrams are sent (a hub, or a broadcast address)
  std::uint16_t gameControllerPort = 0;
  std::uint16_t returnPort = 0;
  std::uint16_t teamPortBase = 0;
};

struct Welcome {
  bool accepted = false;
  bool lockstep = true;  // the daemon owns time: it waits for each Actuators reply
  std::uint16_t cameraWidth = 0;
  std::uint16_t cameraHeight = 0;
  std::uint32_t motionPeriodUs = 0;
  std::uint32_t cameraPeriodUs = 0;
  NetworkPlan network;
  std::array<char, kTextSize> text{};  // the robot's name when accepted, the reason when refused
};

struct Sensors {
  hal::TimeNs time = 0;  // the daemon's clock at this step
  std::array<float, hal::kJointCount> angles{};
  std::array<float, 3> acceleration{};
  std::array<float, 3> gyro{};
  float chestMm = 0.0F;
  float headMm = 0.0F;
  bool chestValid = false;
  bool headValid = false;
  std::uint8_t buttons = 0;  // bit i: hal::Button i pressed
  bool cameraFrame = false;  // a Camera frame for this step came just before
};

struct CameraHeader {
  hal::TimeNs timestamp = 0;
  std::uint16_t width = 0;
  std::uint16_t height = 0;
  std::size_t pixelBytes() const { return std::size_t{width} * height * 2; }
};

struct Actuators {
  std::array<float, hal::kJointCount> angles{};
  std::array<float, hal::kJointCount> stiffness{};
  std::array<char, kNameSize> motion{};
  std::uint16_t motionStep = 0;
  std::array<float, hal::kLedCount> leds{};
};

// One hal::AudioBlock: its timestamp and sequence, then the samples as 16-bit little-endian.
using Audio = hal::AudioBlock;

enum class ByeReason : std::uint8_t { Finished = 0, Removed = 1, Shutdown = 2, ProtocolError = 3 };
struct Bye {
  ByeReason reason = ByeReason::Finished;
  std::array<char, kTextSize> text{};
};

enum class Error : std::uint8_t { None, Truncated, WrongMagic, WrongVersion, WrongKind, WrongSize, BadCrc, BadValue };

// Why a frame was refused: the check, the byte offset and the field, as the GameController
// parser reports it.
struct ParseResult {
  Error error = Error::None;
  std::size_t offset = 0;
  std::string_view field;
  std::int64_t value = 0;
  bool ok() const { return error == Error::None; }
  std::string message() const;  // allocates: for error paths only
};
std::string_view errorName(Error error);
std::string_view kindName(Kind kind);

// Frame layer. decodeHeader checks magic, version, kind and the payload size for the kind.
// checkCrc needs the whole frame (header + payload + CRC).
ParseResult decodeHeader(const std::uint8_t* bytes, std::size_t size, Header& out);
ParseResult checkCrc(const std::uint8_t* frame, std::size_t size);
// Writes header, payload (already at frame + kHeaderSize) and CRC; returns the frame size.
std::size_t seal(std::uint8_t* frame, Kind kind, std::uint32_t sequence, std::size_t payloadSize);

// Payload layer: `payload` points just past the header, `size` is the payload size.
ParseResult decode(const std::uint8_t* payload, std::size_t size, Hello& out);
ParseResult decode(const std::uint8_t* payload, std::size_t size, Welcome& out);
ParseResult decode(const std::uint8_t* payload, std::size_t size, Sensors& out);
ParseResult decode(const std::uint8_t* payload, std::size_t size, CameraHeader& out);
ParseResult decode(const std::uint8_t* payload, std::size_t size, Actuators& out);
ParseResult decode(const std::uint8_t* payload, std::size_t size, Bye& out);
ParseResult decode(const std::uint8_t* payload, std::size_t size, Audio& out);
// Each writes exactly its k...Size bytes at payload and returns that size.
std::size_t encode(const Hello& in, std::uint8_t* payload);
std::size_t encode(const Welcome& in, std::uint8_t* payload);
std::size_t encode(const Sensors& in, std::uint8_t* payload);
std::size_t encode(const CameraHeader& in, std::uint8_t* payload);
std::size_t encode(const Actuators& in, std::uint8_t* payload);
std::size_t encode(const Bye& in, std::uint8_t* payload);
std::size_t encode(const Audio& in, std::uint8_t* payload);

// Zero-padded fixed text fields.
template <std::size_t N>
void setText(std::array<char, N>& field, std::string_view text) {
  field.fill('\0');
  for (std::size_t i = 0; i < text.size() && i + 1 < N; ++i) field[i] = text[i];
}
template <std::size_t N>
std::string_view text(const std::array<char, N>& field) {
  std::size_t n = 0;
  while (n < N && field[n] != '\0') ++n;
  return {field.data(), n};
}

}  // namespace trot::protocol::bridge
