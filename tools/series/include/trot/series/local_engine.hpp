#pragma once
// Runs the tasks as child processes of this one, at most `jobs` at a time.
#include <cstddef>
#include <vector>

#include "trot/series/engine.hpp"

namespace trot::series {

class LocalEngine : public Engine {
 public:
  explicit LocalEngine(int jobs);
  int jobs() const { return jobs_; }

 protected:
  void runAttempt(const std::vector<Task>& tasks, const std::vector<std::size_t>& which, int attempt,
                  AttemptSink& sink) override;

 private:
  int jobs_;
};

}  // namespace trot::series
