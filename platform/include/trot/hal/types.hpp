#pragma once
// Hardware-level data that crosses the HAL boundary. Fixed sizes, no heap: these travel through
// the loops every cycle.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace trot::hal {

// Nanoseconds since the backend's epoch. In lockstep the backend owns it; in real time it is
// CLOCK_MONOTONIC.
using TimeNs = std::int64_t;
constexpr TimeNs kNsPerMs = 1'000'000;
constexpr TimeNs kNsPerUs = 1'000;

// ERS-7 class joints: head tilt, pan and nod, then four legs of rotator, abductor and knee.
enum class Joint : std::uint8_t {
  HeadTilt, HeadPan, HeadNod,
  LFRotator, LFAbductor, LFKnee,
  RFRotator, RFAbductor, RFKnee,
  LHRotator, LHAbductor, LHKnee,
  RHRotator, RHAbductor, RHKnee,
};
constexpr std::size_t kJointCount = 15;
constexpr std::size_t kLegCount = 4;
constexpr std::size_t kJointsPerLeg = 3;
std::string_view jointName(Joint joint);

// The largest camera frame any backend delivers; the ERS-7 nose camera is 208x160.
constexpr std::size_t kMaxCameraWidth = 640;
constexpr std::size_t kMaxCameraHeight = 480;
constexpr std::size_t kMaxCameraBytes = kMaxCameraWidth * kMaxCameraHeight * 2;

// A YUV422 (YUYV) frame. The pixels live in the backend's buffer and stay valid until the next
// read from the same camera.
struct CameraFrame {
  const std::uint8_t* yuyv = nullptr;
  std::uint16_t width = 0;
  std::uint16_t height = 0;
  TimeNs timestamp = 0;
  std::uint64_t sequence = 0;
  std::size_t bytes() const { return std::size_t{width} * height * 2; }
};

struct JointSensorFrame {
  std::array<float, kJointCount> angles{};  // rad
  TimeNs timestamp = 0;
  std::uint64_t sequence = 0;
};

struct JointTargets {
  std::array<float, kJointCount> angles{};     // rad
  std::array<float, kJointCount> stiffness{};  // 0 (limp) .. 1 (full)
  // What the motion engine is playing (zero-terminated name, step within it). Servos ignore it;
  // the simulator uses it to apply the motion's ball-effect table during its contact phase.
  std::array<char, 32> motion{};
  std::uint16_t motionStep = 0;
};

struct ImuSample {
  std::array<float, 3> acceleration{};  // m/s^2, body frame, x forward, z up
  std::array<float, 3> gyro{};          // rad/s
  TimeNs timestamp = 0;
};

struct PsdSample {
  float chestMm = 0.0F;  // chest distance sensor
  float headMm = 0.0F;   // head (near) distance sensor
  bool chestValid = false;
  bool headValid = false;
  TimeNs timestamp = 0;
};

enum class Button : std::uint8_t { Chest, HeadFront, HeadRear, BackFront, BackMiddle, BackRear };
constexpr std::size_t kButtonCount = 6;
struct ButtonState {
  std::array<bool, kButtonCount> pressed{};
};

constexpr std::size_t kLedCount = 8;
struct LedState {
  std::array<float, kLedCount> intensity{};  // 0..1
};

// Sound from the robot's microphones (the ERS-7 has two, left and right of the head): blocks of
// 20 ms at 16 kHz, 16-bit signed, interleaved left, right. The sample rate and block length are
// fixed, so the whistle detector's windows and the bridge's audio frames need no negotiation.
constexpr int kAudioSampleRate = 16000;
constexpr std::size_t kAudioChannels = 2;
constexpr std::size_t kAudioBlockFrames = 320;  // samples per channel in one block
constexpr std::size_t kAudioBlockSamples = kAudioChannels * kAudioBlockFrames;
struct AudioBlock {
  std::array<std::int16_t, kAudioBlockSamples> samples{};  // L0 R0 L1 R1 ...
  TimeNs timestamp = 0;      // of the block's first sample
  std::uint64_t sequence = 0;  // counts blocks from 1; a gap means blocks were lost
};

// One UDP datagram. 1 KiB covers GameController (118 bytes) and team messages (128 bytes).
constexpr std::size_t kMaxDatagramBytes = 1024;
struct Datagram {
  std::array<std::uint8_t, kMaxDatagramBytes> data{};
  std::uint16_t size = 0;          // bytes held in data
  bool truncated = false;          // the datagram was longer than data and was cut
  std::uint16_t port = 0;          // local port it arrived on
  std::uint32_t sourceAddress = 0; // IPv4, host order
};

}  // namespace trot::hal
