#pragma once
// The only door to hardware. Firmware code sees these interfaces and nothing else; the backend
// (sim, bridge, null) is chosen at start-up.
#include <memory>
#include <optional>
#include <string>

#include "trot/hal/types.hpp"

namespace trot::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  // The robot's time. In lockstep the backend owns it, so a run is deterministic.
  virtual TimeNs now() const = 0;
  // Real elapsed time, only for measuring how long work takes (stage budgets). Never feeds
  // decisions, so lockstep runs stay deterministic.
  virtual TimeNs costNow() const = 0;
};

class Camera {
 public:
  virtual ~Camera() = default;
  // Blocks until a frame newer than the last one read is available, or the deadline (robot time)
  // passes. Returns false on timeout or when the backend is shutting down.
  virtual bool waitFrame(CameraFrame& frame, TimeNs deadline) = 0;
};

class JointSensors {
 public:
  virtual ~JointSensors() = default;
  virtual bool waitFrame(JointSensorFrame& frame, TimeNs deadline) = 0;
};

class JointActuators {
 public:
  virtual ~JointActuators() = default;
  virtual void write(const JointTargets& targets) = 0;
};

class Imu {
 public:
  virtual ~Imu() = default;
  virtual ImuSample read() = 0;
};

class DistanceSensors {
 public:
  virtual ~DistanceSensors() = default;
  virtual PsdSample read() = 0;
};

class Buttons {
 public:
  virtual ~Buttons() = default;
  virtual ButtonState read() = 0;
};

class Leds {
 public:
  virtual ~Leds() = default;
  virtual void write(const LedState& state) = 0;
};

class Microphones {
 public:
  virtual ~Microphones() = default;
  // Non-blocking: the oldest block not read yet, or false when none is waiting. A backend keeps
  // a few blocks (AudioQueue); a reader that falls further behind loses the oldest ones and sees
  // the gap in AudioBlock::sequence.
  virtual bool read(AudioBlock& block) = 0;
};

class Network {
 public:
  virtual ~Network() = default;
  // Starts listening on a UDP port. Called at start-up only.
  virtual bool open(std::uint16_t port, std::string& error) = 0;
  // Non-blocking: false when nothing is queued.
  virtual bool receive(Datagram& datagram) = 0;
  // To the team's address (the robot network's broadcast address): team messages.
  virtual bool send(std::uint16_t port, const std::uint8_t* data, std::size_t size) = 0;
  // To one host (IPv4, host order): return data to the GameController that sent the last packet.
  virtual bool sendTo(std::uint32_t address, std::uint16_t port, const std::uint8_t* data, std::size_t size) = 0;
  // From now on `port` takes datagrams from `source` only (IPv4, host order; 0: from anyone
  // again), dropped before they queue where the network can: the GameController's port, once
  // the receiver obeys one GameController, under a flood from elsewhere. Default: no filter.
  virtual void acceptOnlyFrom(std::uint16_t /*port*/, std::uint32_t /*source*/) {}
};

// Network settings a backend imposes: a bridge daemon decides where a robot's UDP ports live
// (each simulated robot gets its own loopback address). Empty / zero fields keep the config.
struct NetworkSettings {
  std::string bindAddress;
  std::string sendAddress;
  std::uint16_t gameControllerPort = 0;
  std::uint16_t returnPort = 0;
  std::uint16_t teamPortBase = 0;
};

// A whole backend: one object per robot.
class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string_view name() const = 0;
  virtual Clock& clock() = 0;
  virtual Camera& camera() = 0;
  virtual JointSensors& jointSensors() = 0;
  virtual JointActuators& jointActuators() = 0;
  virtual Imu& imu() = 0;
  virtual DistanceSensors& distanceSensors() = 0;
  virtual Buttons& buttons() = 0;
  virtual Leds& leds() = 0;
  virtual Network& network() = 0;
  virtual Microphones& microphones() = 0;

  // Lockstep: the backend owns time. advance() moves the world one motion step (5 ms by
  // default) so that the next joint frame, and every eighth step a camera frame, is ready.
  virtual bool ownsTime() const { return false; }
  virtual bool advance() { return false; }
  // Real time: start producing frames; stop() wakes any waiter.
  virtual void start() {}
  virtual void stop() {}
  virtual NetworkSettings networkSettings() const { return {}; }
  // False once the backend will deliver no more frames. Cheap: the loops poll it.
  virtual bool alive() const { return true; }
  // Why the backend stopped delivering frames (daemon gone silent, session ended), or empty.
  virtual std::string failure() const { return {}; }
};

struct BackendOptions {
  std::string kind = "sim";  // sim | null | bridge
  bool lockstep = false;
  std::uint64_t seed = 1;
  TimeNs motionPeriod = 5 * kNsPerMs;
  TimeNs cameraPeriod = 40 * kNsPerMs;
  std::string connect;                    // bridge address
  int connectTimeoutMs = 10000;           // bridge: how long to retry connecting
  int silenceTimeoutMs = 5000;            // bridge: no frame for this long means the daemon is gone
  std::string bindAddress = "127.0.0.1";  // UDP ports bind here unless the daemon says otherwise
  std::string sendAddress = "127.0.0.1";  // datagrams go here unless the daemon says otherwise
  int team = 1;
  int player = 1;
};

}  // namespace trot::hal
