#pragma once
// Which of two colour tables a frame is classified with when the hall's light changes during a
// match (a cloud, a stand light switched off): the normal table, or one learnt under dim light,
// chosen from the image's mean luma (ImageSummary.meanY) with hysteresis, so that a frame that
// looks at the dark hall or the bright carpet does not flip the table back and forth.
//
//   LightTableSwitch s({.dimBelow = 70, .normalAbove = 80, .frames = 3});
//   const ColorTable& table = s.update(summary.meanY) ? dimTable : normalTable;
#include <cstdint>

namespace trot::vision {

struct LightSwitchSettings {
  float dimBelow = 0.0F;     // mean luma under which frames count towards the dim table
  float normalAbove = 0.0F;  // mean luma over which frames count towards the normal table
  int frames = 1;            // consecutive frames beyond a threshold before the table changes
};

class LightTableSwitch {
 public:
  // Throws std::invalid_argument unless 0 <= dimBelow < normalAbove <= 255 and frames >= 1: a
  // gap between the thresholds is what keeps the choice from flickering.
  explicit LightTableSwitch(const LightSwitchSettings& settings);
  // The table for this frame: true for the dim one. Starts on the normal table.
  bool update(float meanLuma);
  bool dim() const { return dim_; }
  std::uint64_t switches() const { return switches_; }
  void reset();

 private:
  LightSwitchSettings settings_;
  bool dim_ = false;
  int streak_ = 0;  // consecutive frames asking for the other table
  std::uint64_t switches_ = 0;
};

}  // namespace trot::vision
