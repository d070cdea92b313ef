#include <array>

#include "trot/hal/types.hpp"

namespace trot::hal {
std::string_view jointName(Joint joint) {
  static constexpr std::array<std::string_view, kJointCount> kNames = {
      "head_tilt",   "head_pan",    "head_nod",    "lf_rotator", "lf_abductor",
      "lf_knee",     "rf_rotator",  "rf_abductor", "rf_knee",    "lh_rotator",
      "lh_abductor", "lh_knee",     "rh_rotator",  "rh_abductor", "rh_knee"};
  const auto index = static_cast<std::size_t>(joint);
  return index < kNames.size() ? kNames[index] : std::string_view("unknown");
}
}  // namespace trot::hal
