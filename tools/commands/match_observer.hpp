#pragma once
// Something that watches a `trot match` from the match thread after every step, while the robots
// are idle: the feedback on hot edits and the live view (match_view.hpp).
#include <cstdint>

namespace trot::tools {

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // After step `step` (counted from 1) at `simTime` s. True when the observer paced the step
  // itself (the view's controls), so that the loop's own --realtime pacing stands aside.
  virtual bool stepped(double simTime, std::uint64_t step) = 0;
};

}  // namespace trot::tools
