#pragma once
// The daemon's side of the bridge protocol: serves robots whose sensors come from hal::Backend
// objects (the simulator's sim backends for hardware-in-the-loop tests; a hardware backend on a
// robot) to firmware processes that connect with `--backend bridge --connect ADDRESS`.
//
// Lockstep, per motion step: the caller advances every served backend, calls sendStep() (Camera
// and Sensors frames out), does its other work, then collectReplies() waits for every robot's
// Actuators frame and writes the targets into its backend. A robot that closes its connection,
// sends a bad frame or stays silent past the reply timeout is dropped with a message that says
// which robot, at which step and why; the rest go on.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trot/hal/bridge_link.hpp"
#include "trot/hal/hal.hpp"

namespace trot::hal::bridge {

struct ServerOptions {
  int replyTimeoutMs = 2000;   // a robot that does not answer a step within this is gone
  int admitTimeoutMs = 30000;  // how long to wait for the robots to connect
  int helloTimeoutMs = 2000;   // a connection must say hello within this
  std::uint16_t cameraWidth = 208;
  std::uint16_t cameraHeight = 160;
  TimeNs motionPeriod = 5 * kNsPerMs;
  TimeNs cameraPeriod = 40 * kNsPerMs;
};

// A robot that left the session, and why.
struct Departure {
  int slot = -1;
  std::string name;
  std::uint32_t step = 0;
  std::string reason;
};

class Server {
 public:
  // Decides on a hello: returns the slot (>= 0) and a name such as "red 2", or -1 and a reason.
  using Admit = std::function<int(const protocol::bridge::Hello& hello, std::string& name, std::string& reason)>;
  // The network plan told to the robot in `slot`.
  using Plan = std::function<protocol::bridge::NetworkPlan(int slot)>;

  explicit Server(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  bool listen(const std::string& address, std::string& error);
  const std::string& address() const { return address_.text; }
  // Accepts connections until `count` robots are admitted or the admit timeout passes. Refused
  // connections get a Welcome that says why and do not count. Connections wait for their hello
  // side by side: a silent one costs its own hello timeout, not everybody's.
  bool admit(int count, const Admit& admit, const Plan& plan, std::string& error);
  // The backend whose sensors robot `slot` receives and whose actuators it drives.
  void attach(int slot, Backend& backend);

  void sendStep();
  // Appends robots dropped in this step to `departures`.
  void collectReplies(std::vector<Departure>& departures);
  // Says goodbye to every robot still connected.
  void finish(protocol::bridge::ByeReason reason, std::string_view text);

  // Forgets robots that left, so that admit() can take new connections for their slots (a
  // robot's own daemon serves its firmware again after a restart).
  void forgetDeparted();
  int connected() const;
  bool isConnected(int slot) const;
  std::vector<int> slots() const;
  std::uint64_t stepsServed() const { return steps_; }

 private:
  struct Peer;
  Peer* find(int slot);
  // Answers a connection's first frame (received with `status`): welcome or refusal.
  void greet(std::unique_ptr<Peer> peer, int status, const Admit& admit, const Plan& plan);
  void drop(Peer& peer, std::string reason, std::vector<Departure>& departures);

  ServerOptions options_;
  Address address_;
  int listenFd_ = -1;
  std::vector<std::unique_ptr<Peer>> peers_;
  std::vector<Departure> pendingDepartures_;
  std::uint64_t steps_ = 0;
};

}  // namespace trot::hal::bridge
