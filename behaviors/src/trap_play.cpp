#include "trot/behaviors/trap_play.hpp"

#include <exception>

namespace trot::behaviors {

learning::TileCoding TrapPlaySettings::coding() const {
  learning::TileCoding c;
  c.tilings = tilings;
  c.memory = memory;
  c.width[0] = xTileMm;
  c.width[1] = dxTileMm;
  return c;
}

TrapPlay::TrapPlay(const TrapPlaySettings& settings)
    : settings_(settings),
      // In play the decisions are greedy: the learning parameters and the seed do not matter.
      learner_(std::make_unique<learning::TrapLearner>(settings.coding(), learning::SarsaParameters{}, 1)) {}

void TrapPlay::load() {
  learned_ = false;
  error_.clear();
  try {
    learner_->loadWeights(settings_.weightsPath);
    learned_ = true;
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

learning::TrapAction TrapPlay::decide(double xMm, double dxMm) const {
  return learner_->greedy(learning::TrapState{xMm, dxMm, 0.0});
}

}  // namespace trot::behaviors
