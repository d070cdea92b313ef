#pragma once
// Modules declare what they read and write (B-Human's REQUIRES/PROVIDES); the run order of a
// pipeline is derived from those declarations. Access through ModuleContext is checked against
// them, so a declaration cannot silently go stale.
#include <array>
#include <bitset>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "trot/framework/blackboard.hpp"
#include "trot/framework/representation.hpp"

namespace trot {

class Config;

class Declarations {
 public:
  using Creator = void (*)(Blackboard&);

  template <Representation T>
  Declarations& reads() {
    const RepresentationId id = representationId<T>();
    reads_.set(id);
    creators_[id] = &create<T>;
    return *this;
  }
  // Reads T when some module of the loop (or the loop itself) writes it, and does without it
  // otherwise: the pipeline resolves this once, at start-up (ModuleContext::readIfPresent).
  template <Representation T>
  Declarations& readsIfWritten() {
    const RepresentationId id = representationId<T>();
    optionalReads_.set(id);
    creators_[id] = &create<T>;
    return *this;
  }
  template <Representation T>
  Declarations& writes() {
    const RepresentationId id = representationId<T>();
    writes_.set(id);
    creators_[id] = &create<T>;
    return *this;
  }
  const std::bitset<kMaxRepresentations>& readSet() const { return reads_; }
  const std::bitset<kMaxRepresentations>& writeSet() const { return writes_; }
  const std::bitset<kMaxRepresentations>& optionalReadSet() const { return optionalReads_; }
  // Turns the optional reads that `written` holds into reads (the pipeline, before ordering).
  void resolveOptionalReads(const std::bitset<kMaxRepresentations>& written) {
    reads_ |= optionalReads_ & written & ~writes_;
    for (RepresentationId id = 0; id < kMaxRepresentations; ++id)
      if (optionalReads_.test(id) && !reads_.test(id) && !writes_.test(id)) creators_[id] = nullptr;
    optionalReads_.reset();
  }
  // Puts every declared representation on the blackboard (at start-up).
  void createAll(Blackboard& blackboard) const {
    for (RepresentationId id = 0; id < kMaxRepresentations; ++id)
      if (creators_[id] != nullptr) creators_[id](blackboard);
  }

 private:
  template <Representation T>
  static void create(Blackboard& blackboard) {
    blackboard.add<T>();
  }
  std::bitset<kMaxRepresentations> reads_;
  std::bitset<kMaxRepresentations> writes_;
  std::bitset<kMaxRepresentations> optionalReads_;
  std::array<Creator, kMaxRepresentations> creators_{};
};

// What a module sees while it runs: only what it declared.
class ModuleContext {
 public:
  ModuleContext(Blackboard& blackboard, const Declarations& declarations, std::string_view module)
      : blackboard_(blackboard), declarations_(declarations), module_(module) {}

  template <Representation T>
  const T& read() const {
    check(representationId<T>(), declarations_.readSet() | declarations_.writeSet(), "read");
    return blackboard_.get<T>();
  }
  // For an optional read: the value when some module writes it, nullptr when none does.
  template <Representation T>
  const T* readIfPresent() const {
    const RepresentationId id = representationId<T>();
    if (!(declarations_.readSet() | declarations_.writeSet()).test(id)) return nullptr;
    return &blackboard_.get<T>();
  }
  template <Representation T>
  T& write() const {
    check(representationId<T>(), declarations_.writeSet(), "write");
    return blackboard_.get<T>();
  }

 private:
  void check(RepresentationId id, const std::bitset<kMaxRepresentations>& allowed, const char* verb) const;
  Blackboard& blackboard_;
  const Declarations& declarations_;
  std::string_view module_;
};

class Module {
 public:
  virtual ~Module() = default;
  virtual std::string_view name() const = 0;
  virtual void declare(Declarations& declarations) const = 0;
  // Called once at start-up, after every representation exists: allocate here, never in run().
  virtual void start(Blackboard& /*blackboard*/) {}
  virtual void run(const ModuleContext& context) = 0;
  // Optional figures for `trot-firmware --stats`: a key and a JSON object text, e.g. the Lua
  // host reports {"reloads": ..., "errors": ...} under "lua". Called at exit, not in the loop.
  virtual std::string_view statsKey() const { return {}; }
  virtual std::string statsJson() const { return {}; }
};

}  // namespace trot
