#pragma once
// Where the page's data comes from: a live run (a match, one firmware) or a finished match's
// folder (replay). The server's threads call these; an implementation serialises them itself.
#include <nlohmann/json.hpp>
#include <string>

#include "trot/view/controls.hpp"

namespace trot::view {

class ViewSource {
 public:
  virtual ~ViewSource() = default;
  // What does not change: the mode (live or replay), the field, the teams, the seed.
  virtual nlohmann::json info() = 0;
  // The newest state: truth, clock, score and every robot.
  virtual nlohmann::json state() = 0;
  // Robot `robot`'s camera (camera_frame.hpp), false when there is none (yet).
  virtual bool camera(int robot, std::string& out) = 0;
  virtual ViewControls& controls() = 0;
  // Replay only: jump to `t` seconds of the recording.
  virtual bool seek(double /*t*/) { return false; }
};

}  // namespace trot::view
