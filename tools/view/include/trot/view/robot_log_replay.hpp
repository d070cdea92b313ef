#pragma once
// One robot's cycle log (`trot match --robot-logs all`, or `trot-firmware --log`) as the replay
// shows it: the cycle at a time of the match decoded into a blackboard and turned into the live
// view's snapshot by the same code (firmware::fillSnapshot), with the team messages counted up to
// it, and the newest logged camera image. The log holds no timing, so the tick and cycle costs
// read 0; the behaviour engine's report (combo path, reloads, last error) is not logged either,
// only the running behaviour and its state.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trot/firmware/cognition.hpp"
#include "trot/firmware/cycle_log.hpp"
#include "trot/firmware/view_probe.hpp"
#include "trot/framework/blackboard.hpp"
#include "trot/vision/color_table.hpp"

namespace trot::view {

class RobotLogReplay {
 public:
  // Reads and indexes the whole log. Throws std::runtime_error naming the file when it cannot be
  // read, has no valid header or a cognition frame cannot be decoded; a log cut short (a killed
  // robot) keeps its complete frames.
  explicit RobotLogReplay(const std::string& path);

  // The last cycle at or before `t` (s of the robot's clock, which in a match is the simulator's).
  // False before the first cycle.
  bool snapshotAt(double t, firmware::RobotSnapshot& out);
  // The newest camera image logged at or before `t` and no older than `maxAgeS`, with the
  // snapshot of its cycle (the percepts drawn over it).
  bool cameraAt(double t, double maxAgeS, firmware::CameraShot& shot, firmware::RobotSnapshot& at);

  const vision::ColorTable* colorTable() const { return table_.get(); }
  std::size_t cycles() const { return cycles_.size(); }
  std::size_t images() const;
  double firstTime() const { return cycles_.empty() ? 0.0 : cycles_.front().t; }
  double lastTime() const { return cycles_.empty() ? 0.0 : cycles_.back().t; }
  bool complete() const { return log_.complete; }

 private:
  struct Cycle {
    double t = 0.0;
    std::size_t frame = 0;              // index into log_.frames
    std::uint64_t sent = 0, heard = 0;  // team messages up to and including this cycle
    bool image = false;
  };
  void addRepresentations();
  void decode(std::size_t frame);
  void index(std::uint16_t teamPort);
  // The index of the last cycle at or before `t`, or cycles_.size() when there is none.
  std::size_t cycleAt(double t) const;
  void snapshotOf(const Cycle& c, firmware::RobotSnapshot& out);

  std::string path_;
  firmware::LogContents log_;
  std::vector<Cycle> cycles_;
  Blackboard board_;
  firmware::DecodedCycle decoded_;
  std::shared_ptr<const vision::ColorTable> table_;
};

}  // namespace trot::view
