#include "trot/behaviors/trap_play.hpp"

#include <exception>

namespace trot::behaviors {

TrapPlay::TrapPlay(const TrapPlaySettings& settings)
    : settings_(settings),
      // The paper's coding; in play the decisions are greedy, so the seed and epsilon do not matter.
      learner_(std::make_unique<learning::TrapLearner>(learning::TileCoding{}, learning::SarsaParameters{}, 1)) {}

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
