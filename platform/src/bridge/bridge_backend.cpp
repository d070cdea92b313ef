#include "bridge_backend.hpp"

#include <arpa/inet.h>

#include <chrono>
#include <cstring>
#include <ctime>

#include <spdlog/spdlog.h>
#include "frame_wait.hpp"
#include "trot/hal/monotonic_clock.hpp"

namespace trot::hal {
namespace pb = protocol::bridge;
namespace {

std::string ipv4(std::uint32_t hostOrder) {
  in_addr a{};
  a.s_addr = htonl(hostOrder);
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &a, text, sizeof text);
  return text;
}

constexpr int kSendTimeoutMs = 1000;
}  // namespace

std::unique_ptr<Backend> BridgeBackend::create(const BackendOptions& options, std::string& error) {
  bridge::Address address;
  if (options.connect.empty()) {
    error = "the bridge backend needs --connect ADDRESS (unix:PATH, tcp:HOST:PORT or HOST:PORT)";
    return nullptr;
  }
  if (!bridge::parseAddress(options.connect, address, error)) return nullptr;
  const int fd = bridge::connectTo(address, options.connectTimeoutMs, error);
  if (fd < 0) return nullptr;
  std::unique_ptr<BridgeBackend> backend(new BridgeBackend(options, fd));
  if (!backend->handshake(error)) return nullptr;
  return backend;
}

BridgeBackend::BridgeBackend(const BackendOptions& options, int fd)
    : options_(options), link_(fd), epochCost_(monotonicNs()) {
  for (auto& buffer : frameBuffers_) buffer.assign(kMaxCameraBytes, 0);
}

BridgeBackend::~BridgeBackend() {
  stop();
  if (link_.open()) {
    pb::Bye bye;
    bye.reason = pb::ByeReason::Shutdown;
    pb::setText(bye.text, "firmware shutting down");
    std::lock_guard lock(sendMutex_);
    (void)link_.send(pb::Kind::Bye, lastStep_, pb::encode(bye, link_.sendPayload()), 100);
  }
}

bool BridgeBackend::handshake(std::string& error) {
  pb::Hello hello;
  hello.team = static_cast<std::uint8_t>(options_.team);
  hello.player = static_cast<std::uint8_t>(options_.player);
  hello.motionPeriodUs = static_cast<std::uint32_t>(options_.motionPeriod / kNsPerUs);
  hello.cameraPeriodUs = static_cast<std::uint32_t>(options_.cameraPeriod / kNsPerUs);
  pb::setText(hello.firmware, "trot-firmware");
  if (link_.send(pb::Kind::Hello, 0, pb::encode(hello, link_.sendPayload()), kSendTimeoutMs) != bridge::Link::Status::Ok) {
    error = "bridge " + options_.connect + ": could not send hello";
    return false;
  }
  const auto status = link_.receive(options_.silenceTimeoutMs);
  if (status != bridge::Link::Status::Ok) {
    error = "bridge " + options_.connect + ": no welcome within " + std::to_string(options_.silenceTimeoutMs) + " ms (" +
            std::string(bridge::statusName(status)) + (link_.lastError().empty() ? "" : ": " + link_.lastError()) + ")";
    return false;
  }
  if (link_.header().kind != pb::Kind::Welcome) {
    error = "bridge " + options_.connect + ": expected a welcome frame, got " + std::string(pb::kindName(link_.header().kind));
    return false;
  }
  pb::Welcome welcome;
  const pb::ParseResult parsed = pb::decode(link_.payload(), link_.header().payloadSize, welcome);
  if (!parsed.ok()) {
    error = "bridge " + options_.connect + ": bad welcome: " + parsed.message();
    return false;
  }
  if (!welcome.accepted) {
    error = "bridge " + options_.connect + " refused team " + std::to_string(options_.team) + " player " +
            std::to_string(options_.player) + ": " + std::string(pb::text(welcome.text));
    return false;
  }
  const auto motionUs = static_cast<std::uint32_t>(options_.motionPeriod / kNsPerUs);
  const auto cameraUs = static_cast<std::uint32_t>(options_.cameraPeriod / kNsPerUs);
  if (welcome.motionPeriodUs != motionUs || welcome.cameraPeriodUs != cameraUs) {
    error = "bridge " + options_.connect + ": the daemon runs motion every " + std::to_string(welcome.motionPeriodUs) +
            " us and the camera every " + std::to_string(welcome.cameraPeriodUs) + " us, the firmware is configured for " +
            std::to_string(motionUs) + " / " + std::to_string(cameraUs) + " us (motion.period_ms, cognition.period_ms)";
    return false;
  }
  lockstep_ = welcome.lockstep;
  const pb::NetworkPlan& plan = welcome.network;
  if (plan.bindAddress != 0) networkSettings_.bindAddress = ipv4(plan.bindAddress);
  if (plan.sendAddress != 0) networkSettings_.sendAddress = ipv4(plan.sendAddress);
  networkSettings_.gameControllerPort = plan.gameControllerPort;
  networkSettings_.returnPort = plan.returnPort;
  networkSettings_.teamPortBase = plan.teamPortBase;
  network_ = std::make_unique<UdpNetwork>(networkSettings_.bindAddress.empty() ? options_.bindAddress : networkSettings_.bindAddress,
                                          networkSettings_.sendAddress.empty() ? options_.sendAddress : networkSettings_.sendAddress);
  spdlog::info("bridge: connected to {} as {} ({}; network {} -> {})", options_.connect, pb::text(welcome.text),
               lockstep_ ? "lockstep" : "real time", networkSettings_.bindAddress, networkSettings_.sendAddress);
  return true;
}

void BridgeBackend::fail(std::string message) {
  {
    std::lock_guard lock(mutex_);
    if (failed_) return;
    failed_ = true;
    failure_ = std::move(message);
  }
  alive_.store(false, std::memory_order_release);
  spdlog::error("{}", failure_);
  changed_.notify_all();
}

void BridgeBackend::end(std::string message) {
  {
    std::lock_guard lock(mutex_);
    if (failed_) return;
    failed_ = true;  // no more frames, but nothing went wrong: failure() stays empty
  }
  alive_.store(false, std::memory_order_release);
  spdlog::info("{}", message);
  changed_.notify_all();
}

std::string BridgeBackend::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

bool BridgeBackend::sendActuators(std::uint32_t sequence) {
  pb::Actuators out;
  {
    std::lock_guard lock(mutex_);
    out.angles = targets_.angles;
    out.stiffness = targets_.stiffness;
    for (std::size_t i = 0; i < out.motion.size() && i < targets_.motion.size(); ++i) out.motion[i] = targets_.motion[i];
    out.motion.back() = '\0';
    out.motionStep = targets_.motionStep;
    out.leds = leds_.intensity;
  }
  std::lock_guard lock(sendMutex_);
  const auto status = link_.send(pb::Kind::Actuators, sequence, pb::encode(out, link_.sendPayload()), kSendTimeoutMs);
  if (status == bridge::Link::Status::Ok) return true;
  // A daemon that removed this robot said why before closing.
  pb::Bye bye;
  if (status == bridge::Link::Status::Closed && link_.receive(0) == bridge::Link::Status::Ok && link_.header().kind == pb::Kind::Bye &&
      pb::decode(link_.payload(), link_.header().payloadSize, bye).ok()) {
    fail("bridge " + options_.connect + ": the daemon removed this robot at step " + std::to_string(sequence) + ": " +
         std::string(pb::text(bye.text)));
    return false;
  }
  fail("bridge " + options_.connect + ": cannot send actuator frame " + std::to_string(sequence) + " (" +
       std::string(bridge::statusName(status)) + ")");
  return false;
}

bool BridgeBackend::receiveStep(int timeoutMs) {
  const TimeNs deadline = monotonicNs() + static_cast<TimeNs>(timeoutMs) * kNsPerMs;
  for (;;) {
    const int left = static_cast<int>(std::max<TimeNs>(0, deadline - monotonicNs()) / kNsPerMs);
    const auto status = link_.receive(left);
    if (status == bridge::Link::Status::Timeout) {
      fail("bridge " + options_.connect + ": the daemon went silent: no sensor frame after step " + std::to_string(lastStep_) +
           " within " + std::to_string(timeoutMs) + " ms");
      return false;
    }
    if (status != bridge::Link::Status::Ok) {
      fail("bridge " + options_.connect + ": " + std::string(bridge::statusName(status)) + " after step " +
           std::to_string(lastStep_) + (link_.lastError().empty() ? "" : ": " + link_.lastError()));
      return false;
    }
    const pb::Header& header = link_.header();
    pb::ParseResult parsed;
    switch (header.kind) {
      case pb::Kind::Camera: {
        pb::CameraHeader camera;
        parsed = pb::decode(link_.payload(), header.payloadSize, camera);
        if (!parsed.ok()) break;
        std::lock_guard lock(mutex_);
        auto& buffer = frameBuffers_[static_cast<std::size_t>(fillBuffer_)];
        std::memcpy(buffer.data(), link_.payload() + pb::kCameraHeaderSize, camera.pixelBytes());
        pending_.yuyv = buffer.data();
        pending_.width = camera.width;
        pending_.height = camera.height;
        pending_.timestamp = camera.timestamp;
        pending_.sequence = header.sequence;
        pendingFrame_ = true;
        continue;
      }
      case pb::Kind::Audio: {
        pb::Audio block;
        parsed = pb::decode(link_.payload(), header.payloadSize, block);
        if (!parsed.ok()) break;
        microphones_.push(block);
        continue;
      }
      case pb::Kind::Sensors: {
        pb::Sensors in;
        parsed = pb::decode(link_.payload(), header.payloadSize, in);
        if (!parsed.ok()) break;
        {
          std::lock_guard lock(mutex_);
          sensors_.angles = in.angles;
          sensors_.timestamp = in.time;
          sensors_.sequence = header.sequence;
          lastStep_ = header.sequence;
          haveStep_ = true;
          now_.store(in.time, std::memory_order_release);
          if (in.cameraFrame && pendingFrame_) {
            latestFrame_ = pending_;
            latestBuffer_ = fillBuffer_;
            // The next fill goes to the buffer that is neither the latest nor held by the reader.
            for (int b = 0; b < 3; ++b)
              if (b != latestBuffer_ && b != heldBuffer_) fillBuffer_ = b;
            pendingFrame_ = false;
          }
        }
        ImuSample imu;
        imu.acceleration = in.acceleration;
        imu.gyro = in.gyro;
        imu.timestamp = in.time;
        imu_.set(imu);
        PsdSample psd;
        psd.chestMm = in.chestMm;
        psd.headMm = in.headMm;
        psd.chestValid = in.chestValid;
        psd.headValid = in.headValid;
        psd.timestamp = in.time;
        psd_.set(psd);
        ButtonState buttons;
        for (std::size_t b = 0; b < kButtonCount; ++b) buttons.pressed[b] = (in.buttons >> b & 1U) != 0;
        buttons_.set(buttons);
        changed_.notify_all();
        return true;
      }
      case pb::Kind::Bye: {
        pb::Bye bye;
        parsed = pb::decode(link_.payload(), header.payloadSize, bye);
        if (!parsed.ok()) break;
        const char* reasons[] = {"the match is over", "this robot was removed", "the daemon shut down", "protocol error"};
        std::string message = "bridge " + options_.connect + ": session ended by the daemon after step " +
                              std::to_string(lastStep_) + ": " + reasons[static_cast<int>(bye.reason)] +
                              (pb::text(bye.text).empty() ? "" : " (" + std::string(pb::text(bye.text)) + ")");
        if (bye.reason == pb::ByeReason::Finished) {
          end(std::move(message));
        } else {
          fail(std::move(message));
        }
        return false;
      }
      default:
        fail("bridge " + options_.connect + ": unexpected " + std::string(pb::kindName(header.kind)) + " frame from the daemon");
        return false;
    }
    fail("bridge " + options_.connect + ": bad " + std::string(pb::kindName(header.kind)) + " frame " +
         std::to_string(header.sequence) + ": " + parsed.message());
    return false;
  }
}

bool BridgeBackend::advance() {
  if (!lockstep_) return false;
  {
    std::lock_guard lock(mutex_);
    if (failed_ || stopping_) return false;
  }
  if (haveStep_ && !sendActuators(lastStep_)) return false;
  return receiveStep(options_.silenceTimeoutMs);
}

void BridgeBackend::readerLoop() {
  while (receiveStep(options_.silenceTimeoutMs)) {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
  }
}

void BridgeBackend::start() {
  if (lockstep_ || reader_.joinable()) return;
  reader_ = std::thread([this] { readerLoop(); });
}

void BridgeBackend::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (reader_.joinable()) {
    ::shutdown(link_.fd(), SHUT_RD);  // wakes the reader's poll
    reader_.join();
  }
}

TimeNs BridgeBackend::now() const {
  if (lockstep_) return now_.load(std::memory_order_acquire);
  return monotonicNs() - epochCost_;
}

TimeNs BridgeBackend::costNow() const { return monotonicNs(); }

bool BridgeBackend::waitFrame(CameraFrame& frame, TimeNs deadline) {
  std::unique_lock lock(mutex_);
  return waitForFrame(
      lock, changed_, lockstep_, deadline,
      [&] {
        if (!takeIfNewer(latestFrame_, frameReadSequence_, frame)) return false;
        // The reader now holds the latest buffer: the next fill must go elsewhere.
        heldBuffer_ = latestBuffer_;
        if (fillBuffer_ == heldBuffer_)
          for (int b = 0; b < 3; ++b)
            if (b != latestBuffer_ && b != heldBuffer_) fillBuffer_ = b;
        return true;
      },
      [&] { return stopping_ || failed_; }, [&] { return now(); });
}

bool BridgeBackend::waitFrame(JointSensorFrame& frame, TimeNs deadline) {
  std::unique_lock lock(mutex_);
  return waitForFrame(
      lock, changed_, lockstep_, deadline, [&] { return takeIfNewer(sensors_, sensorsReadSequence_, frame); },
      [&] { return stopping_ || failed_; }, [&] { return now(); });
}

void BridgeBackend::write(const JointTargets& targets) {
  std::uint32_t step = 0;
  {
    std::lock_guard lock(mutex_);
    targets_ = targets;
    step = lastStep_;
    if (lockstep_ || failed_ || !haveStep_) return;  // lockstep: advance() sends the reply
  }
  (void)sendActuators(step);
}

void BridgeBackend::write(const LedState& state) {
  std::lock_guard lock(mutex_);
  leds_ = state;
}

}  // namespace trot::hal
