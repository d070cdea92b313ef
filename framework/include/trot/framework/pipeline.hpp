#pragma once
// A pipeline is one loop's modules in the order derived from their declarations alone: a writer
// of a representation runs before every reader of it, and modules that do not depend on each
// other run in the order of their names, so the order of the list handed in never matters.
// Representations read but written by no module must be named as the loop's inputs; optional
// reads (Declarations::readsIfWritten) become reads where a writer exists. Two writers of one
// representation, an undeclared input or a cycle stop start-up with an OrderError naming the
// modules involved.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "trot/framework/module.hpp"
#include "trot/framework/stage_timer.hpp"
#include "trot/hal/hal.hpp"

namespace trot {

class OrderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModuleEntry {
  std::unique_ptr<Module> module;
  hal::TimeNs budget = 0;  // 0: share of the loop period by default
};

// Derives the order; returns indices into `declarations`. Optional reads are resolved against
// what the modules and the loop write. Exposed separately for tests.
std::vector<std::size_t> deriveOrder(const std::vector<std::string>& names, const std::vector<Declarations>& declarations,
                                     const Declarations& loopInputs);

class Pipeline {
 public:
  // `inputs` lists what the loop itself writes before running the modules.
  Pipeline(std::string name, std::vector<ModuleEntry> modules, const Declarations& inputs, hal::TimeNs period);

  // Creates the representations and starts the modules. Call once.
  void start();
  // Runs every module once in order. `cycleStart` is a clock.costNow() reading.
  void run(hal::TimeNs cycleStart, const hal::Clock& clock);

  Blackboard& blackboard() { return blackboard_; }
  const std::vector<StageStats>& stages() const { return stats_; }
  LoopStats& loopStats() { return loopStats_; }
  const LoopStats& loopStats() const { return loopStats_; }
  std::vector<std::string> orderedNames() const;
  Module* find(std::string_view name);

 private:
  std::string name_;
  std::vector<ModuleEntry> modules_;  // in run order
  std::vector<Declarations> declarations_;
  std::vector<ModuleContext> contexts_;
  std::vector<StageStats> stats_;
  LoopStats loopStats_;
  Declarations inputs_;
  Blackboard blackboard_;
};

}  // namespace trot
