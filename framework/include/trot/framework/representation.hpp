#pragma once
// A representation is a plain struct on the blackboard, named once with TROT_REPRESENTATION so
// that declarations, errors and logs can say which one they mean.
#include <cstdint>
#include <string_view>

namespace trot {

using RepresentationId = std::uint16_t;
constexpr RepresentationId kMaxRepresentations = 128;

namespace detail {
RepresentationId registerRepresentation(std::string_view name);
}

std::string_view representationName(RepresentationId id);

template <class T>
concept Representation = requires { T::kRepresentationName; };

// Ids are handed out by name on first use, so the same name always maps to the same id within a
// process; logs store names, never ids.
template <Representation T>
RepresentationId representationId() {
  static const RepresentationId id = detail::registerRepresentation(T::kRepresentationName);
  return id;
}

}  // namespace trot

#define TROT_REPRESENTATION(Name) static constexpr std::string_view kRepresentationName = #Name
