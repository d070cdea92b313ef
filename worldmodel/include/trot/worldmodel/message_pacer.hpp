#pragma once
// When a robot may send a team message under the GameController's message budget. The
// GameController gives each team a number of messages for the whole game, counted in Ready, Set
// and Playing, and takes a team's goals away when it sends more. The pacer spreads what is left,
// less a reserve, over the game time left and the team's robots: that gives the interval of a
// slow heartbeat. Events that matter (the ball seen again after a long time, a new role or
// intention, a change of chaser) may go out sooner, spending the same credit, which builds up at
// the planned rate and holds at most `burst` messages. Nothing is sent while penalised or in
// Initial or Finished. Without a GameController there is no budget: a fixed heartbeat.
#include <cstdint>

#include "trot/hal/types.hpp"

namespace trot::worldmodel {

struct PacerSettings {
  double halfSeconds = 600.0;        // a half's playing time (the GameController's secsRemaining counts it down)
  double stoppageFactor = 1.3;       // counted time per playing second: Ready and Set count too
  double reserveShare = 0.05;        // share of the game's budget the team keeps back for the end
  double minIntervalS = 1.0;         // no robot sends more often than this, events included
  double burst = 2.0;                // the most credit a robot may save up, in messages
  double withoutBudgetIntervalS = 0.2;  // the heartbeat without a GameController
};

struct PacerInput {
  bool fromGameController = false;
  bool countedState = false;   // Ready, Set or Playing
  bool penalized = false;
  bool firstHalf = true;
  double secsRemaining = 0.0;  // of this half
  int budgetLeft = 0;          // the team's
  int robots = 1;              // the team's robots that send
  bool event = false;          // something the team should hear of now
};

class MessagePacer {
 public:
  explicit MessagePacer(const PacerSettings& settings) : settings_(settings) {}
  // Called once a cycle; true when a message should go out now (then call sent()).
  bool due(hal::TimeNs now, const PacerInput& input);
  void sent(hal::TimeNs now);
  // The heartbeat interval the budget allows now (s); infinite when nothing may be sent.
  double plannedInterval(const PacerInput& input);
  double credit() const { return credit_; }

 private:
  PacerSettings settings_;
  double credit_ = 1.0;
  int gameBudget_ = 0;  // the largest budget seen: the game's whole budget
  hal::TimeNs lastUpdate_ = -1;
  hal::TimeNs lastSent_ = -1;
};

}  // namespace trot::worldmodel
