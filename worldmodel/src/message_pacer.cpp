#include "trot/worldmodel/message_pacer.hpp"

#include <algorithm>
#include <limits>

namespace trot::worldmodel {

double MessagePacer::plannedInterval(const PacerInput& in) {
  if (!in.fromGameController) return settings_.withoutBudgetIntervalS;
  gameBudget_ = std::max(gameBudget_, in.budgetLeft);
  const double usable = static_cast<double>(in.budgetLeft) - settings_.reserveShare * gameBudget_;
  if (usable <= 0.0) return std::numeric_limits<double>::infinity();
  const double playLeft = std::max(0.0, in.secsRemaining) + (in.firstHalf ? settings_.halfSeconds : 0.0);
  const double countedLeft = std::max(1.0, playLeft * settings_.stoppageFactor);
  return std::max(settings_.minIntervalS, countedLeft * std::max(1, in.robots) / usable);
}

bool MessagePacer::due(hal::TimeNs now, const PacerInput& in) {
  const double interval = plannedInterval(in);
  const bool allowed = in.fromGameController ? in.countedState && !in.penalized : !in.penalized;
  if (lastUpdate_ >= 0 && interval < std::numeric_limits<double>::infinity())
    credit_ = std::min(settings_.burst, credit_ + static_cast<double>(now - lastUpdate_) * 1e-9 / interval);
  lastUpdate_ = now;
  const bool budgetLeft = interval < std::numeric_limits<double>::infinity();
  if (!allowed || !budgetLeft || credit_ < 1.0) return false;
  const double since = lastSent_ < 0 ? std::numeric_limits<double>::infinity() : static_cast<double>(now - lastSent_) * 1e-9;
  if (since < std::min(settings_.minIntervalS, interval)) return false;
  return in.event || since >= interval;
}

void MessagePacer::sent(hal::TimeNs now) {
  credit_ -= 1.0;
  lastSent_ = now;
}

}  // namespace trot::worldmodel
