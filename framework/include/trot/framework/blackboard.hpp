#pragma once
// One instance of each representation per loop, created at start-up. Lookup is an index into a
// fixed table, so the loops never allocate or hash.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "trot/framework/representation.hpp"

namespace trot {

class Blackboard {
 public:
  template <Representation T>
  T& add() {
    const RepresentationId id = representationId<T>();
    if (!slots_[id]) slots_[id] = std::make_unique<Slot<T>>();
    return get<T>();
  }
  template <Representation T>
  T& get() {
    auto* slot = slots_[representationId<T>()].get();
    if (slot == nullptr) throwMissing(T::kRepresentationName);
    return static_cast<Slot<T>*>(slot)->value;
  }
  template <Representation T>
  const T& get() const {
    return const_cast<Blackboard*>(this)->get<T>();
  }
  template <Representation T>
  bool has() const {
    return slots_[representationId<T>()] != nullptr;
  }
  bool has(RepresentationId id) const { return slots_[id] != nullptr; }

 private:
  struct SlotBase {
    virtual ~SlotBase() = default;
  };
  template <class T>
  struct Slot final : SlotBase {
    T value{};
  };
  [[noreturn]] static void throwMissing(std::string_view name) {
    throw std::logic_error("representation " + std::string(name) + " is not on this blackboard");
  }
  std::array<std::unique_ptr<SlotBase>, kMaxRepresentations> slots_{};
};

}  // namespace trot
