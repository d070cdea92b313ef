#pragma once
// Feedback on hot edits in `trot match`'s log: each robot's reload, or rejected reload with
// file:line, as soon as the robot's next cognition frame shows it.
#include <cstdint>
#include <ostream>
#include <vector>

#include "match_setup.hpp"

namespace trot::tools {

class ReloadFeedback {
 public:
  explicit ReloadFeedback(const Match& match);
  // After a cognition frame, on the match thread (the robots are idle).
  void check(const Match& match, double simTime, std::ostream& out);

 private:
  struct Seen {
    std::uint64_t reloads = 0;
    std::uint64_t failures = 0;
    bool checked = false;  // a frame was seen: failures since then are rejected edits
  };
  std::vector<Seen> seen_;
};

}  // namespace trot::tools
