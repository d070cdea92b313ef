// The bridge: wire format, and a daemon (Server over a null backend) talking to the firmware's
// bridge backend over a real Unix socket.
#include "trot/protocol/bridge.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <thread>
#include <vector>

#include "trot/hal/backends.hpp"
#include "trot/hal/bridge_link.hpp"
#include "trot/hal/bridge_server.hpp"

namespace {
using namespace trot;
namespace pb = protocol::bridge;

std::vector<std::uint8_t> frameOf(pb::Kind kind, std::uint32_t sequence, const std::uint8_t* payload,
                                  std::size_t size) {
  std::vector<std::uint8_t> frame(pb::kHeaderSize + size + pb::kCrcSize);
  std::memcpy(frame.data() + pb::kHeaderSize, payload, size);
  frame.resize(pb::seal(frame.data(), kind, sequence, size));
  return frame;
}

TEST(BridgeProtocol, EveryKindRoundTrips) {
  std::array<std::uint8_t, pb::kMaxPayloadSize> buffer{};
  pb::Sensors s;
  s.time = 123'456'789;
  for (std::size_t i = 0; i < s.angles.size(); ++i) s.angles[i] = 0.1F * static_cast<float>(i);
  s.acceleration = {0.1F, -0.2F, 9.8F};
  s.chestMm = 321.5F;
  s.chestValid = true;
  s.buttons = 0b101;
  s.cameraFrame = true;
  ASSERT_EQ(pb::encode(s, buffer.data()), pb::kSensorsSize);
  pb::Sensors s2;
  ASSERT_TRUE(pb::decode(buffer.data(), pb::kSensorsSize, s2).ok());
  EXPECT_EQ(s2.time, s.time);
  EXPECT_EQ(s2.angles, s.angles);
  EXPECT_EQ(s2.acceleration, s.acceleration);
  EXPECT_FLOAT_EQ(s2.chestMm, 321.5F);
  EXPECT_TRUE(s2.chestValid);
  EXPECT_FALSE(s2.headValid);
  EXPECT_EQ(s2.buttons, 0b101);
  EXPECT_TRUE(s2.cameraFrame);

  pb::Actuators a;
  a.angles[3] = -0.5F;
  a.stiffness.fill(1.0F);
  pb::setText(a.motion, "kick_front");
  a.motionStep = 17;
  a.leds[2] = 0.5F;
  ASSERT_EQ(pb::encode(a, buffer.data()), pb::kActuatorsSize);
  pb::Actuators a2;
  ASSERT_TRUE(pb::decode(buffer.data(), pb::kActuatorsSize, a2).ok());
  EXPECT_EQ(a2.angles, a.angles);
  EXPECT_EQ(pb::text(a2.motion), "kick_front");
  EXPECT_EQ(a2.motionStep, 17);
  EXPECT_FLOAT_EQ(a2.leds[2], 0.5F);

  pb::Audio audio;
  audio.timestamp = 123'456'789;
  audio.sequence = 42;
  for (std::size_t i = 0; i < audio.samples.size(); ++i) audio.samples[i] = static_cast<std::int16_t>(i * 97 - 30000);
  ASSERT_EQ(pb::encode(audio, buffer.data()), pb::kAudioSize);
  pb::Audio audio2;
  ASSERT_TRUE(pb::decode(buffer.data(), pb::kAudioSize, audio2).ok());
  EXPECT_EQ(audio2.timestamp, audio.timestamp);
  EXPECT_EQ(audio2.sequence, 42U);
  EXPECT_EQ(audio2.samples, audio.samples);
  buffer[8] = buffer[9] = buffer[10] = buffer[11] = 0;  // block number 0 does not exist
  EXPECT_NE(pb::decode(buffer.data(), pb::kAudioSize, audio2).message().find("sequence"), std::string::npos);
  EXPECT_FALSE(pb::decode(buffer.data(), pb::kAudioSize - 2, audio2).ok());

  pb::Welcome w;
  w.accepted = true;
  w.cameraWidth = 208;
  w.cameraHeight = 160;
  w.motionPeriodUs = 5000;
  w.cameraPeriodUs = 40000;
  w.network.bindAddress = 0x7F000102;
  w.network.teamPortBase = 10400;
  pb::setText(w.text, "red 2");
  ASSERT_EQ(pb::encode(w, buffer.data()), pb::kWelcomeSize);
  pb::Welcome w2;
  ASSERT_TRUE(pb::decode(buffer.data(), pb::kWelcomeSize, w2).ok());
  EXPECT_EQ(w2.network.bindAddress, 0x7F000102U);
  EXPECT_EQ(w2.network.teamPortBase, 10400);
  EXPECT_EQ(pb::text(w2.text), "red 2");

  pb::Hello h;
  h.team = 2;
  h.player = 3;
  ASSERT_EQ(pb::encode(h, buffer.data()), pb::kHelloSize);
  pb::Hello h2;
  ASSERT_TRUE(pb::decode(buffer.data(), pb::kHelloSize, h2).ok());
  EXPECT_EQ(h2.team, 2);
  EXPECT_EQ(h2.player, 3);

  pb::Bye b;
  b.reason = pb::ByeReason::Removed;
  pb::setText(b.text, "went silent");
  ASSERT_EQ(pb::encode(b, buffer.data()), pb::kByeSize);
  pb::Bye b2;
  ASSERT_TRUE(pb::decode(buffer.data(), pb::kByeSize, b2).ok());
  EXPECT_EQ(b2.reason, pb::ByeReason::Removed);
  EXPECT_EQ(pb::text(b2.text), "went silent");
}

TEST(BridgeProtocol, HeaderAndCrcRefusalsNameTheField) {
  std::array<std::uint8_t, pb::kSensorsSize> payload{};
  pb::encode(pb::Sensors{}, payload.data());
  auto frame = frameOf(pb::Kind::Sensors, 7, payload.data(), payload.size());
  pb::Header header;
  ASSERT_TRUE(pb::decodeHeader(frame.data(), frame.size(), header).ok());
  EXPECT_EQ(header.kind, pb::Kind::Sensors);
  EXPECT_EQ(header.sequence, 7U);
  EXPECT_TRUE(pb::checkCrc(frame.data(), frame.size()).ok());

  auto bad = frame;
  bad[0] = 'X';
  EXPECT_EQ(pb::decodeHeader(bad.data(), bad.size(), header).error, pb::Error::WrongMagic);
  bad = frame;
  bad[4] = 9;
  const auto version = pb::decodeHeader(bad.data(), bad.size(), header);
  EXPECT_EQ(version.error, pb::Error::WrongVersion);
  EXPECT_NE(version.message().find("field version: 9, expected 2"), std::string::npos) << version.message();
  bad = frame;
  bad[5] = 42;
  EXPECT_EQ(pb::decodeHeader(bad.data(), bad.size(), header).error, pb::Error::WrongKind);
  bad = frame;
  bad[12] = 3;  // payload size that does not fit the kind
  EXPECT_EQ(pb::decodeHeader(bad.data(), bad.size(), header).error, pb::Error::WrongSize);
  EXPECT_EQ(pb::decodeHeader(frame.data(), 10, header).error, pb::Error::Truncated);
  bad = frame;
  bad[pb::kHeaderSize + 20] ^= 0x40;
  const auto crc = pb::checkCrc(bad.data(), bad.size());
  EXPECT_EQ(crc.error, pb::Error::BadCrc);
  EXPECT_EQ(crc.field, "crc");
}

TEST(BridgeProtocol, NonFiniteAndOutOfRangeValuesAreRefused) {
  std::array<std::uint8_t, pb::kActuatorsSize> buffer{};
  pb::Actuators a;
  a.angles[4] = std::numeric_limits<float>::quiet_NaN();
  pb::encode(a, buffer.data());
  pb::Actuators out;
  const auto nan = pb::decode(buffer.data(), buffer.size(), out);
  EXPECT_EQ(nan.error, pb::Error::BadValue);
  EXPECT_EQ(nan.field, "angles");
  EXPECT_EQ(nan.offset, 16U);
  a.angles[4] = 0.0F;
  a.stiffness[0] = 2.0F;
  pb::encode(a, buffer.data());
  EXPECT_EQ(pb::decode(buffer.data(), buffer.size(), out).field, "stiffness");

  std::array<std::uint8_t, pb::kCameraHeaderSize> camera{};
  pb::CameraHeader c;
  c.width = 207;  // YUYV needs an even width
  c.height = 160;
  pb::encode(c, camera.data());
  pb::CameraHeader cOut;
  EXPECT_EQ(pb::decode(camera.data(), camera.size(), cOut).field, "width");
  c.width = 208;
  pb::encode(c, camera.data());
  EXPECT_EQ(pb::decode(camera.data(), camera.size(), cOut).error, pb::Error::WrongSize);  // pixels missing
}

TEST(BridgeAddress, ParsesUnixAndTcpAndRefusesNonsense) {
  hal::bridge::Address a;
  std::string error;
  ASSERT_TRUE(hal::bridge::parseAddress("unix:/tmp/x.sock", a, error));
  EXPECT_TRUE(a.unixSocket);
  EXPECT_EQ(a.path, "/tmp/x.sock");
  ASSERT_TRUE(hal::bridge::parseAddress("tcp:127.0.0.1:7000", a, error));
  EXPECT_FALSE(a.unixSocket);
  EXPECT_EQ(a.port, 7000);
  ASSERT_TRUE(hal::bridge::parseAddress("127.0.0.1:7001", a, error));
  EXPECT_EQ(a.port, 7001);
  EXPECT_FALSE(hal::bridge::parseAddress("127.0.0.1:99999", a, error));
  EXPECT_NE(error.find("1..65535"), std::string::npos) << error;
  EXPECT_FALSE(hal::bridge::parseAddress("localhost", a, error));
  EXPECT_FALSE(hal::bridge::parseAddress("nohost:80", a, error));
  EXPECT_NE(error.find("invalid IPv4 address"), std::string::npos) << error;
}

// A daemon over a null backend (its joints follow the targets at once) and a client.
struct Session {
  std::string address = "unix:/tmp/trot-bridge-test-" + std::to_string(::getpid()) + "-" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".sock";
  hal::bridge::ServerOptions serverOptions;
  std::unique_ptr<hal::bridge::Server> server;
  std::unique_ptr<hal::Backend> robot;  // the daemon's hardware
  hal::BackendOptions clientOptions;

  Session() {
    serverOptions.replyTimeoutMs = 500;
    serverOptions.admitTimeoutMs = 5000;
    server = std::make_unique<hal::bridge::Server>(serverOptions);
    std::string error;
    EXPECT_TRUE(server->listen(address, error)) << error;
    hal::BackendOptions b;
    b.kind = "null";
    b.lockstep = true;
    robot = hal::makeBackend(b, error);
    clientOptions.kind = "bridge";
    clientOptions.connect = address;
    clientOptions.team = 1;
    clientOptions.player = 2;
    clientOptions.silenceTimeoutMs = 500;
  }

  // Connects a client in the background while the server admits it.
  std::unique_ptr<hal::Backend> connect(std::string& clientError, bool expectAdmitted = true) {
    auto client = std::async(std::launch::async, [&] { return hal::makeBackend(clientOptions, clientError); });
    std::string error;
    const bool admitted = server->admit(
        1,
        [](const pb::Hello& hello, std::string& name, std::string& reason) {
          if (hello.player > 4) {
            reason = "player " + std::to_string(hello.player) + " is not in this match (1..4)";
            return -1;
          }
          name = "red " + std::to_string(hello.player);
          return 0;
        },
        [](int) {
          pb::NetworkPlan plan;
          plan.bindAddress = 0x7F000102;
          plan.teamPortBase = 10400;
          return plan;
        },
        error);
    EXPECT_EQ(admitted, expectAdmitted) << error;
    if (admitted) server->attach(0, *robot);
    return client.get();
  }
};

TEST(BridgeSession, LockstepCarriesSensorsCameraAndTargets) {
  Session s;
  std::string error;
  auto client = s.connect(error);
  ASSERT_NE(client, nullptr) << error;
  EXPECT_TRUE(client->ownsTime());
  EXPECT_EQ(client->networkSettings().bindAddress, "127.0.1.2");
  EXPECT_EQ(client->networkSettings().teamPortBase, 10400);

  constexpr int kSteps = 40;
  std::atomic<int> frames{0};
  std::atomic<bool> targetsEchoed{true};
  std::thread firmware([&] {
    // As Runtime::runLockstep: advance() answers the previous step, then waits for the next.
    for (int step = 1; client->advance(); ++step) {
      hal::JointSensorFrame joints;
      ASSERT_TRUE(client->jointSensors().waitFrame(joints, client->clock().now()));
      EXPECT_EQ(joints.sequence, static_cast<std::uint64_t>(step));
      EXPECT_EQ(client->clock().now(), step * 5 * hal::kNsPerMs);
      // The null backend's joints are where the previous step's targets put them.
      if (step > 1 && std::abs(joints.angles[3] - 0.01F * static_cast<float>(step - 1)) > 1e-6F) targetsEchoed = false;
      hal::CameraFrame frame;
      if (client->camera().waitFrame(frame, client->clock().now())) {
        ++frames;
        EXPECT_EQ(frame.width, 208);
        EXPECT_EQ(frame.yuyv[100], 128);
      }
      hal::JointTargets targets;
      targets.angles[3] = 0.01F * static_cast<float>(step);
      client->jointActuators().write(targets);
    }
  });
  std::vector<hal::bridge::Departure> departures;
  for (int step = 1; step <= kSteps; ++step) {
    ASSERT_TRUE(s.robot->advance());
    s.server->sendStep();
    s.server->collectReplies(departures);
  }
  s.server->finish(pb::ByeReason::Finished, "full time");
  firmware.join();
  EXPECT_TRUE(departures.empty());
  EXPECT_EQ(frames.load(), kSteps / 8);
  EXPECT_TRUE(targetsEchoed.load());
  EXPECT_FALSE(client->alive());
  EXPECT_EQ(client->failure(), "") << "a finished session is not a failure";
}

TEST(BridgeSession, SilentFirmwareIsDroppedWithItsNameAndStep) {
  Session s;
  std::string error;
  auto client = s.connect(error);
  ASSERT_NE(client, nullptr) << error;
  std::vector<hal::bridge::Departure> departures;
  ASSERT_TRUE(s.robot->advance());
  s.server->sendStep();  // the client never answers
  s.server->collectReplies(departures);
  ASSERT_EQ(departures.size(), 1U);
  EXPECT_EQ(departures[0].name, "red 2");
  EXPECT_EQ(departures[0].step, 1U);
  EXPECT_NE(departures[0].reason.find("went silent"), std::string::npos) << departures[0].reason;
  EXPECT_EQ(s.server->connected(), 0);
}

TEST(BridgeSession, ClosedFirmwareIsDropped) {
  Session s;
  std::string error;
  auto client = s.connect(error);
  ASSERT_NE(client, nullptr) << error;
  client.reset();  // says goodbye as it goes
  std::vector<hal::bridge::Departure> departures;
  ASSERT_TRUE(s.robot->advance());
  s.server->sendStep();
  s.server->collectReplies(departures);
  ASSERT_EQ(departures.size(), 1U);
  EXPECT_NE(departures[0].reason.find("firmware shutting down"), std::string::npos) << departures[0].reason;
}

TEST(BridgeSession, RefusedHelloGivesTheFirmwareTheReason) {
  Session s;
  s.clientOptions.player = 9;
  s.serverOptions.admitTimeoutMs = 300;
  s.server = std::make_unique<hal::bridge::Server>(s.serverOptions);
  std::string error;
  ASSERT_TRUE(s.server->listen(s.address, error)) << error;
  std::string clientError;
  auto client = s.connect(clientError, false);
  EXPECT_EQ(client, nullptr);
  EXPECT_NE(clientError.find("player 9 is not in this match"), std::string::npos) << clientError;
}

// Twelve connections that never say hello (and one that sends a frame too large to be one) used
// to be admitted one at a time, 2 s each, and a real firmware behind them gave up: the daemon
// now waits for all hellos side by side.
TEST(BridgeSession, SilentConnectionsDoNotHoldUpARealFirmware) {
  Session s;
  std::string error;
  hal::bridge::Address address;
  ASSERT_TRUE(hal::bridge::parseAddress(s.address, address, error)) << error;
  std::vector<int> silent;
  for (int i = 0; i < 12; ++i) {
    const int fd = hal::bridge::connectTo(address, 1000, error);
    ASSERT_GE(fd, 0) << error;
    silent.push_back(fd);
  }
  const int huge = hal::bridge::connectTo(address, 1000, error);
  ASSERT_GE(huge, 0) << error;
  std::array<std::uint8_t, pb::kHeaderSize> header{};
  std::memcpy(header.data(), pb::kMagic.data(), 4);
  header[4] = 2;
  header[5] = static_cast<std::uint8_t>(pb::Kind::Hello);
  std::memset(header.data() + 12, 0xFF, 4);
  ASSERT_EQ(::write(huge, header.data(), header.size()), static_cast<ssize_t>(header.size()));
  const auto t0 = std::chrono::steady_clock::now();
  std::string clientError;
  auto client = s.connect(clientError);
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_NE(client, nullptr) << clientError;
  EXPECT_LT(took, std::chrono::milliseconds(1500));
  for (const int fd : silent) ::close(fd);
  ::close(huge);
}

TEST(BridgeSession, FirmwareReportsASilentDaemon) {
  Session s;
  std::string error;
  auto client = s.connect(error);
  ASSERT_NE(client, nullptr) << error;
  // The daemon never sends a step.
  EXPECT_FALSE(client->advance());
  EXPECT_FALSE(client->alive());
  EXPECT_NE(client->failure().find("went silent"), std::string::npos) << client->failure();
  EXPECT_NE(client->failure().find(s.address), std::string::npos) << client->failure();
}

TEST(BridgeSession, NoDaemonIsAClearError) {
  hal::BackendOptions b;
  b.kind = "bridge";
  b.connect = "unix:/tmp/trot-no-such-daemon.sock";
  b.connectTimeoutMs = 200;
  std::string error;
  EXPECT_EQ(hal::makeBackend(b, error), nullptr);
  EXPECT_NE(error.find("cannot connect to bridge daemon at unix:/tmp/trot-no-such-daemon.sock"), std::string::npos)
      << error;
}

}  // namespace
