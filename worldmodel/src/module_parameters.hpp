#pragma once
// The world-model modules' own parameters (docs/parameters.md#worldmodel); the filters' are in
// LocalisationParams. declareWorldModelConfig declares them all.
#include "trot/framework/parameters.hpp"
#include "trot/worldmodel/ball_tracker.hpp"

namespace trot::worldmodel {

// SelfLocator: what the game and the team tell the filter.
#define TROT_SELF_LOCATOR_PARAMETERS(P)                                                                          \
  P(param::Float, odometryScale, "worldmodel.odometry_scale", 1.0, (0.1, 3.0), "",                               \
    "factor on each odometry delta before the motion model (1: the leg odometry as it is)")                      \
  P(param::Bool, penaltyReturnReset, "worldmodel.penalty_return_reset", true, (), "",                            \
    "when the GameController ends the robot's penalty, put the particles at the return poses (both touchlines "  \
    "of the own half)")                                                                                          \
  P(param::Float, penaltyReturnX, "worldmodel.penalty_return_x_mm", 500.0, (0.0, 5000.0), "mm",                  \
    "return pose: distance from the halfway line into the own half")                                             \
  P(param::Float, penaltyReturnInset, "worldmodel.penalty_return_inset_mm", 100.0, (-500.0, 2000.0), "mm",       \
    "return pose: distance inside the touchline (the robot faces across the field)")                             \
  P(param::Bool, ownHalfPrior, "worldmodel.own_half_prior", true, (), "",                                        \
    "in INITIAL and SET (robots at their kick-off positions) particles outside the own half (the side the "       \
    "GameController's packet gives) weigh as an outlier")                                                              \
  P(param::Bool, kickoffReset, "worldmodel.kickoff_reset", true, (), "",                                         \
    "in SET, seed the particles around the player's kick-off slot (data/kickoff/fll2006.yaml, the file the "     \
    "simulator's referee places the robots by)")                                                                 \
  P(param::Float, kickoffShare, "worldmodel.kickoff_share", 0.8, (0.0, 1.0), "",                                 \
    "share of the particles seeded at the kick-off slot (the rest: an even pick of the current set)")            \
  P(param::Float, kickoffSpread, "worldmodel.kickoff_spread_mm", 100.0, (0.0, 2000.0), "mm",                     \
    "spread of the particles seeded at the kick-off slot")                                                       \
  P(param::Float, kickoffFar, "worldmodel.kickoff_far_mm", 500.0, (0.0, 10000.0), "mm",                          \
    "in SET, seed again (at most once a second) when the estimate is farther than this from the slot (0: only "  \
    "on entering SET)")                                                                                          \
  P(param::Float, contactMm, "worldmodel.contact_distance_mm", 0.0, (0.0, 2000.0), "mm",                         \
    "a robot seen nearer than this means probable contact, and the odometry noise grows to the contact noise "   \
    "(0: off)")                                                                                                  \
  P(param::SecondsAsNs, contactHold, "worldmodel.contact_hold_s", 1.0, (0.0, 10.0), "s",                         \
    "contact is assumed for this long after a robot was seen within worldmodel.contact_distance_mm")             \
  P(param::Bool, teamBall, "worldmodel.team_ball_observation", true, (), "",                                     \
    "weigh the ball seen in a frame against where the teammates that trust their pose put it, as one more "      \
    "observation")                                                                                               \
  P(param::Float, teamBallConfidence, "worldmodel.team_ball_min_pose_confidence", 0.5, (0.0, 1.0), "",           \
    "a teammate's ball counts for worldmodel.team_ball_observation only at this pose confidence or more")        \
  P(param::SecondsAsNs, teamBallMaxAge, "worldmodel.team_ball_max_age_s", 0.5, (0.0, 10.0), "s",                 \
    "a teammate's ball counts for worldmodel.team_ball_observation only when that teammate saw it at most this " \
    "long ago (its message's age included)")                                                                     \
  P(param::Float, teamBallSigma, "worldmodel.team_ball_sigma_mm", 300.0, (1.0, 5000.0), "mm",                    \
    "how far off a teammate's ball may be (sigma), plus a tenth of the teammate's distance to it and "           \
    "worldmodel.team_ball_sigma_per_s")                                                                          \
  P(param::Float, teamBallSigmaPerS, "worldmodel.team_ball_sigma_per_s", 1000.0, (0.0, 10000.0), "mm/s",         \
    "how much farther off a teammate's ball may be per second since that teammate saw it (the ball rolls)")

struct SelfLocatorParams {
  TROT_PARAMETERS(SelfLocatorParams, TROT_SELF_LOCATOR_PARAMETERS)
};

using BallMethodChoice = param::Choice<BallMethod, parseBallMethod>;

// BallLocator (and TeamBallLocator, for ball_lost_s). The tracker's own BallTrackerParams default
// to the report's figures; the firmware's sample count is this key's.
#define TROT_BALL_LOCATOR_PARAMETERS(P)                                                                          \
  P(BallMethodChoice, method, "worldmodel.ball_method", "two-sets",                                              \
    ("two-sets", "two-sets-literal", "pos", "pos-vel", "kalman"), "",                                            \
    "ball tracker: Jolly Pochie's two sample sets (Fig. 3.6) with the improvements or exactly as printed, "      \
    "positions only (Fig. 3.2), positions and velocities (Fig. 3.2 with 3.5), or the Kalman filter")             \
  P(param::Int, samples, "worldmodel.ball_samples", 300, (10, 5000), "",                                         \
    "samples per set of the Monte-Carlo ball trackers")                                                          \
  P(param::Double, rollFrictionPerS, "worldmodel.ball_roll_friction_per_s", 0.5, (0.0, 20.0), "1/s",             \
    "an unseen ball slows as exp(-this * t) from its last seen velocity, the carpet's rolling friction (0: the " \
    "tracker's constant-velocity prediction)")                                                                   \
  P(param::SecondsAsNs, lost, "worldmodel.ball_lost_s", 3.0, (0.1, 60.0), "s",                                   \
    "the ball's confidence falls to 0 over this long unseen")

struct BallLocatorParams {
  TROT_PARAMETERS(BallLocatorParams, TROT_BALL_LOCATOR_PARAMETERS)
};

// TeamReceiver and TeamSender (the port is network.team_port_base). The sender spends the
// GameController's message budget (MessagePacer); the GameController's half length plans it.
#define TROT_TEAM_COMM_PARAMETERS(P)                                                                            \
  P(param::SecondsAsNs, mateTimeout, "worldmodel.teammate_timeout_s", 12.0, (0.1, 60.0), "s",                   \
    "a teammate silent for longer is dropped (the message budget allows a message per robot every 4-5 s)")      \
  P(param::MsAsNs, sendPeriod, "worldmodel.team_send_period_ms", 200, (40, 10000), "ms",                        \
    "how often the team message is sent without a GameController (and so without a budget)")                   \
  P(param::Double, messageReserveShare, "worldmodel.message_reserve_share", 0.05, (0.0, 0.9), "",             \
    "share of the GameController's message budget the team keeps back for the end of the game")                 \
  P(param::Double, messageMinInterval, "worldmodel.message_min_interval_s", 1.0, (0.04, 60.0), "s",             \
    "no robot sends team messages more often than this, events included")                                       \
  P(param::Double, messageStoppageFactor, "worldmodel.message_stoppage_factor", 1.3, (1.0, 5.0), "",            \
    "game time counted against the budget per second of playing time (READY and SET count too)")                \
  P(param::SecondsAsNs, messageBallLost, "worldmodel.message_ball_lost_s", 3.0, (0.1, 60.0), "s",               \
    "a ball unseen this long and then seen again is news for the team: a message goes out at once")

struct TeamCommParams {
  TROT_PARAMETERS(TeamCommParams, TROT_TEAM_COMM_PARAMETERS)
};

}  // namespace trot::worldmodel
