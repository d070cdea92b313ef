#include "trot/framework/pipeline.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace trot {

namespace {
std::vector<Declarations> withOptionalReadsResolved(std::vector<Declarations> declarations,
                                                    const Declarations& loopInputs) {
  std::bitset<kMaxRepresentations> written = loopInputs.writeSet();
  for (const auto& d : declarations) written |= d.writeSet();
  for (auto& d : declarations) d.resolveOptionalReads(written);
  return declarations;
}

// The ready module (no unmet writer) whose name comes first, or n when none is ready.
std::size_t firstReady(const std::vector<std::string>& names, const std::vector<bool>& done,
                       const std::vector<std::size_t>& indegree) {
  const std::size_t n = names.size();
  std::size_t best = n;
  for (std::size_t m = 0; m < n; ++m) {
    if (done[m] || indegree[m] != 0) continue;
    if (best == n || names[m] < names[best]) best = m;
  }
  return best;
}
}  // namespace

std::vector<std::size_t> deriveOrder(const std::vector<std::string>& names, const std::vector<Declarations>& unresolved,
                                     const Declarations& loopInputs) {
  const std::vector<Declarations> declarations = withOptionalReadsResolved(unresolved, loopInputs);
  const std::size_t n = declarations.size();
  std::vector<int> writerOf(kMaxRepresentations, -1);
  for (std::size_t m = 0; m < n; ++m) {
    for (RepresentationId id = 0; id < kMaxRepresentations; ++id) {
      if (!declarations[m].writeSet().test(id)) continue;
      if (loopInputs.writeSet().test(id))
        throw OrderError("module " + names[m] + " writes " + std::string(representationName(id)) +
                         ", which is an input of the loop");
      if (writerOf[id] >= 0)
        throw OrderError("modules " + names[static_cast<std::size_t>(writerOf[id])] + " and " + names[m] +
                         " both write " + std::string(representationName(id)));
      writerOf[id] = static_cast<int>(m);
    }
  }
  // Edges writer -> reader.
  std::vector<std::set<std::size_t>> successors(n);
  std::vector<std::size_t> indegree(n, 0);
  for (std::size_t m = 0; m < n; ++m) {
    for (RepresentationId id = 0; id < kMaxRepresentations; ++id) {
      if (!declarations[m].readSet().test(id) || declarations[m].writeSet().test(id)) continue;
      const int writer = writerOf[id];
      if (writer < 0) {
        if (loopInputs.writeSet().test(id)) continue;
        throw OrderError("module " + names[m] + " reads " + std::string(representationName(id)) +
                         ", which no module writes and the loop does not provide");
      }
      if (successors[static_cast<std::size_t>(writer)].insert(m).second) ++indegree[m];
    }
  }
  // Kahn's algorithm; ties broken by module name, so the list's order plays no part.
  std::vector<std::size_t> order;
  std::vector<bool> done(n, false);
  while (order.size() < n) {
    const std::size_t next = firstReady(names, done, indegree);
    if (next < n) {
      done[next] = true;
      order.push_back(next);
      for (std::size_t s : successors[next]) --indegree[s];
    } else {
      // Every remaining module waits on another: walk predecessors to name one actual cycle.
      std::size_t start = 0;
      while (done[start]) ++start;
      std::vector<std::size_t> path;
      std::map<std::size_t, std::size_t> seenAt;
      std::size_t current = start;
      while (!seenAt.contains(current)) {
        seenAt[current] = path.size();
        path.push_back(current);
        for (std::size_t p = 0; p < n; ++p) {
          if (!done[p] && successors[p].contains(current)) {
            current = p;
            break;
          }
        }
      }
      std::vector<std::string> cycle;
      for (std::size_t i = seenAt[current]; i < path.size(); ++i) cycle.push_back(names[path[i]]);
      std::reverse(cycle.begin(), cycle.end());
      // Start the chain at the first name, so the message is the same every time.
      const auto first = std::min_element(cycle.begin(), cycle.end());
      std::rotate(cycle.begin(), first, cycle.end());
      cycle.push_back(cycle.front());
      std::string chain;
      for (const auto& c : cycle) chain += (chain.empty() ? "" : " -> ") + c;
      throw OrderError("cycle in module declarations: " + chain);
    }
  }
  return order;
}

Pipeline::Pipeline(std::string name, std::vector<ModuleEntry> modules, const Declarations& inputs, hal::TimeNs period)
    : name_(std::move(name)), inputs_(inputs) {
  std::vector<std::string> names;
  std::vector<Declarations> declarations(modules.size());
  std::set<std::string> unique;
  for (std::size_t i = 0; i < modules.size(); ++i) {
    names.emplace_back(modules[i].module->name());
    if (!unique.insert(names.back()).second) throw OrderError("module " + names.back() + " appears twice in " + name_);
    modules[i].module->declare(declarations[i]);
  }
  const auto order = deriveOrder(names, declarations, inputs);
  declarations = withOptionalReadsResolved(std::move(declarations), inputs);
  hal::TimeNs defaultBudget = modules.empty() ? period : period / static_cast<hal::TimeNs>(modules.size());
  hal::TimeNs offset = 0;
  for (std::size_t index : order) {
    ModuleEntry entry = std::move(modules[index]);
    if (entry.budget <= 0) entry.budget = defaultBudget;
    StageStats stats;
    stats.name = names[index];
    stats.budget = entry.budget;
    stats.plannedOffset = offset;
    offset += entry.budget;
    stats_.push_back(std::move(stats));
    declarations_.push_back(declarations[index]);
    modules_.push_back(std::move(entry));
  }
  loopStats_.name = name_;
  loopStats_.period = period;
}

void Pipeline::start() {
  inputs_.createAll(blackboard_);
  for (const auto& d : declarations_) d.createAll(blackboard_);
  contexts_.clear();
  contexts_.reserve(modules_.size());
  for (std::size_t i = 0; i < modules_.size(); ++i)
    contexts_.emplace_back(blackboard_, declarations_[i], stats_[i].name);
  for (auto& entry : modules_) entry.module->start(blackboard_);
}

void Pipeline::run(hal::TimeNs cycleStart, const hal::Clock& clock) {
  for (std::size_t i = 0; i < modules_.size(); ++i) {
    StageStats& stats = stats_[i];
    const hal::TimeNs begin = clock.costNow();
    if (begin - cycleStart > stats.plannedOffset + stats.budget / 4) ++stats.slips;
    modules_[i].module->run(contexts_[i]);
    const hal::TimeNs elapsed = clock.costNow() - begin;
    ++stats.runs;
    if (elapsed > stats.budget) ++stats.overruns;
    stats.duration.add(elapsed);
  }
}

std::vector<std::string> Pipeline::orderedNames() const {
  std::vector<std::string> out;
  for (const auto& s : stats_) out.push_back(s.name);
  return out;
}

Module* Pipeline::find(std::string_view name) {
  for (std::size_t i = 0; i < modules_.size(); ++i)
    if (stats_[i].name == name) return modules_[i].module.get();
  return nullptr;
}

}  // namespace trot
