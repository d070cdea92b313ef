#include "trot/vision/table_switch.hpp"

#include <stdexcept>
#include <string>

namespace trot::vision {

LightTableSwitch::LightTableSwitch(const LightSwitchSettings& settings) : settings_(settings) {
  if (!(settings.dimBelow >= 0.0F && settings.dimBelow < settings.normalAbove && settings.normalAbove <= 255.0F))
    throw std::invalid_argument("light switch: need 0 <= dim luma (" + std::to_string(settings.dimBelow) +
                                ") < normal luma (" + std::to_string(settings.normalAbove) + ") <= 255");
  if (settings.frames < 1)
    throw std::invalid_argument("light switch: frames must be at least 1, not " + std::to_string(settings.frames));
}

bool LightTableSwitch::update(float meanLuma) {
  const bool wantsOther = dim_ ? meanLuma > settings_.normalAbove : meanLuma < settings_.dimBelow;
  streak_ = wantsOther ? streak_ + 1 : 0;
  if (streak_ >= settings_.frames) {
    dim_ = !dim_;
    streak_ = 0;
    ++switches_;
  }
  return dim_;
}

void LightTableSwitch::reset() {
  dim_ = false;
  streak_ = 0;
  switches_ = 0;
}

}  // namespace trot::vision
