#pragma once
// TROT_FIELDS lists a struct's members once, so that logging, replay comparison and JSON can walk
// them without hand-written code per type and without copying padding bytes. fieldNames() gives
// the same list as written ("a, b, c"), so a reader can name what it prints.
#include <tuple>

#define TROT_FIELDS(...)                                                    \
  auto fields() { return std::tie(__VA_ARGS__); }                           \
  auto fields() const { return std::tie(__VA_ARGS__); }                     \
  static constexpr const char* fieldNames() { return #__VA_ARGS__; }

namespace trot {
template <class T>
concept HasFields = requires(T& t) { t.fields(); };
}  // namespace trot
