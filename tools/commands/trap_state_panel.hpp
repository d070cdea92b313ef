#pragma once
// A chart panel over the trap learner's state space (x, dx), with the axes spanning the range
// its tile coding covers (learning::TileCoding), so that the figures and the learner agree.
#include <string>

#include "trot/behaviors/trap_learner.hpp"
#include "trot/evaluation/line_chart.hpp"

namespace trot::tools::trap {

inline evaluation::LinePanel statePanel(const std::string& title) {
  const learning::TileCoding coding;
  evaluation::LinePanel p;
  p.title = title;
  p.xLabel = "x (mm)";
  p.yLabel = "dx (mm/step)";
  p.xMin = coding.low[0];
  p.xMax = coding.high[0];
  p.yMin = coding.low[1];
  p.yMax = coding.high[1];
  return p;
}

}  // namespace trot::tools::trap
