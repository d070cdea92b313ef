#include "trot/worldmodel/world_modules.hpp"

namespace trot::worldmodel {

void declareWorldModelConfig(ConfigSchema& s) {
  s.addInt("worldmodel.particles", 200, 10, 5000, "self-localisation particles (allocated once at start-up)");
  s.addDouble("worldmodel.odometry_trans_noise", 0.3, 0.0, 2.0,
              "self-localisation motion noise: translation sigma per mm walked (covers slip)");
  s.addDouble("worldmodel.odometry_rot_noise", 0.1, 0.0, 2.0,
              "self-localisation motion noise: rotation sigma per rad turned");
  s.addDouble(
      "worldmodel.odometry_scale", 1.0, 0.1, 3.0,
      "factor on the odometry delta before the motion model (1.0: the leg odometry needs none in the simulator)");
  s.addDouble("worldmodel.line_point_max_range_mm", 2000.0, 0.0, 9000.0, "line points farther than this are not used");
  s.addDouble("worldmodel.line_point_sigma_mm", 30.0, 1.0, 1000.0,
              "line point noise (distance to the nearest line) at range 0, mm");
  s.addDouble("worldmodel.line_point_sigma_per_mm", 0.06, 0.0, 1.0,
              "line point noise growth per mm of range");
  s.addDouble("worldmodel.reset_fit_threshold", 0.35, 0.0, 1.0,
              "sensor resetting also when the mean per-observation fit is below this (0: only augmented MCL)");
  s.addDouble("worldmodel.reset_fit_smoothing", 0.3, 0.0, 1.0,
              "weight of each update in the averaged fit that the reset threshold looks at (1: the frame's own fit)");
  s.addDouble("worldmodel.goal_width_sigma", 0.5, 0.0, 2.0,
              "a goal centre's bearing sigma grows by this share of the goal's angular half-width (0: off)");
  s.addDouble("worldmodel.bearing_sigma", 0.08, 0.001, 1.0,
              "least sigma of a goal centre's bearing from vision, and of the ball's set against the team's ball, rad "
              "(vision's own counts when larger)");
  s.addDouble("worldmodel.post_bearing_sigma", 0.03, 0.001, 1.0,
              "least sigma of a goal post's bearing from vision, rad (vision's own counts when larger)");
  s.addDouble("worldmodel.beacon_bearing_sigma", 0.03, 0.001, 1.0,
              "least sigma of a beacon's bearing from vision, rad (vision's own counts when larger)");
  s.addDouble(
      "worldmodel.beacon_distance_sigma", 0.05, 0.0, 2.0,
      "least sigma of a beacon's distance from vision, as a share of it (vision's own sigma counts when larger)");
  s.addDouble("worldmodel.goal_distance_sigma", 0.25, 0.0, 2.0,
              "weigh a goal's and a goal post's distance from vision too, with at least this share of it as its sigma "
              "(0: goals are bearing only)");
  s.addDouble("worldmodel.post_reset_range_mm", 2000.0, 0.0, 9000.0,
              "a goal post's distance from vision places reset poses (as a beacon's does) when it is at most this far "
              "and the goal's other post is in the frame, the goal's width apart (0: only beacons' distances place "
              "them; needs goal_distance_sigma > 0)");
  s.addBool("worldmodel.penalty_return_reset", true,
            "when the GameController ends the robot's penalty, put the particles at the return poses (both touchlines "
            "of the own half)");
  s.addBool("worldmodel.own_half_prior", true,
            "in INITIAL and SET (robots at their kick-off positions) particles outside the own half (GameController "
            "colour) weigh as an outlier");
  s.addDouble("worldmodel.contact_distance_mm", 0.0, 0.0, 2000.0,
              "a robot seen nearer than this means probable contact: the odometry noise grows (0: off, the default: "
              "400 made 3 ten-minute matches worse on average, README)");
  s.addDouble("worldmodel.contact_hold_s", 1.0, 0.0, 10.0, "contact is assumed for this long after such a sighting");
  s.addDouble("worldmodel.local_reset_share", 0.5, 0.0, 1.0,
              "share of the particles reset from single observations that are drawn near the estimate (a push puts "
              "the odometry off locally; 0: all anywhere the observation allows)");
  s.addDouble("worldmodel.local_reset_mm", 500.0, 10.0, 5000.0, "how near the estimate those are drawn, mm");
  s.addInt("worldmodel.global_reset_delay", 25, 0, 1000,
           "updates without a trusted estimate (worldmodel.trusted_confidence, worldmodel.trust_updates) before "
           "resets may draw poses far from it (until then all resets are local; 0: global resets at once)");
  s.addBool("worldmodel.global_reset_delay_pairs", true,
            "the delay holds back landmark-pair poses far from the estimate too (false: only single-observation "
            "poses wait)");
  s.addInt("worldmodel.trust_updates", 25, 0, 1000,
           "the estimate counts as trusted only after this many updates in a row at worldmodel.trusted_confidence");
  s.addDouble("worldmodel.trusted_confidence", 0.6, 0.0, 1.0,
              "confidence at which the estimate counts as trusted (for worldmodel.global_reset_delay)");
  s.addBool("worldmodel.team_ball_observation", true,
            "weigh the ball seen in a frame against where teammates that trust their pose put it (one more "
            "observation; false: off)");
  s.addDouble("worldmodel.team_ball_min_pose_confidence", 0.5, 0.0, 1.0,
              "a teammate's ball counts for worldmodel.team_ball_observation only at this pose confidence or more");
  s.addDouble("worldmodel.team_ball_max_age_s", 0.5, 0.0, 10.0,
              "... and only when that teammate saw the ball at most this long ago (its message's age included)");
  s.addDouble("worldmodel.team_ball_sigma_mm", 300.0, 1.0, 5000.0,
              "how far off a teammate's ball may be (sigma, mm), plus a tenth of its distance to the ball");
  s.addDouble("worldmodel.team_ball_sigma_per_s", 1000.0, 0.0, 10000.0,
              "... plus this much per second since that teammate saw it (the ball rolls)");
  s.addDouble("worldmodel.team_ball_reset_share", 0.0, 0.0, 1.0,
              "share of the single-observation reset particles drawn around the team's ball when it is used (on the "
              "circle of the seen distance; 0, the default: the ball is weighed only; 0.25 made one match worse, README)");
  s.addBool("worldmodel.kickoff_reset", true,
            "in SET, seed the particles around the player's kick-off slot (data/kickoff/fll2006.yaml, the file the "
            "simulator's referee places the robots by)");
  s.addDouble("worldmodel.kickoff_share", 0.8, 0.0, 1.0,
              "share of the particles seeded at the kick-off slot (the rest: the current set)");
  s.addDouble("worldmodel.kickoff_spread_mm", 100.0, 0.0, 2000.0, "spread of the particles seeded at the kick-off slot");
  s.addDouble("worldmodel.kickoff_far_mm", 500.0, 0.0, 10000.0,
              "in SET, seed again (at most once a second) when the estimate is farther than this from the slot (0: only "
              "on entering SET)");
  s.addDouble("worldmodel.penalty_return_x_mm", 500.0, 0.0, 5000.0,
              "return pose: distance from the halfway line into the own half, mm");
  s.addDouble("worldmodel.penalty_return_inset_mm", 100.0, -500.0, 2000.0,
              "return pose: distance inside the touchline, mm (the robot faces across the field)");
  s.addDouble("worldmodel.line_points_worth", 3.0, 0.1, 10.0,
              "one frame's line points together count as this many independent observations");
  s.addInt("worldmodel.pair_memory", 25, 0, 250,
           "updates a landmark is remembered for poses from landmark pairs (0: no pair resets)");
  s.addDouble("worldmodel.pair_inject", 0.0, 0.0, 1.0,
              "share of the particles reset around landmark-pair poses when none is near the estimate (0: off; 0.1 made "
              "rare jumps to a wrong pair pose)");
  s.addString("worldmodel.ball_method", "two-sets", {"two-sets", "two-sets-literal", "pos", "pos-vel", "kalman"},
              "ball tracker (Jolly Pochie 3.3 variants, or the Kalman filter)");
  s.addInt("worldmodel.ball_samples", 300, 10, 5000, "samples per set of the Monte-Carlo ball tracker");
  s.addDouble("worldmodel.ball_roll_friction_per_s", 0.5, 0.0, 20.0,
              "an unseen ball slows as exp(-this * t) from its last seen velocity (the carpet's rolling friction; 0: "
              "the tracker's constant-velocity prediction)");
  s.addDouble("worldmodel.ball_lost_s", 3.0, 0.1, 60.0, "ball confidence falls to 0 over this long unseen");
  s.addDouble("worldmodel.teammate_timeout_s", 12.0, 0.1, 60.0,
              "a teammate silent for longer is dropped, s (the message budget allows one message per robot every 4-5 s)");
  s.addInt("worldmodel.team_send_period_ms", 200, 40, 10000, "how often the team message is sent without a GameController (no budget), ms");
  s.addInt("worldmodel.message_reserve", 60, 0, 1200, "team messages the team keeps back from the GameController's budget");
  s.addDouble("worldmodel.message_min_interval_s", 1.0, 0.04, 60.0, "no robot sends team messages more often than this, events included, s");
  s.addDouble("worldmodel.message_stoppage_factor", 1.3, 1.0, 5.0,
              "counted game time per second of playing time (Ready and Set count against the budget too)");
  s.addDouble("worldmodel.message_ball_lost_s", 3.0, 0.1, 60.0, "a ball unseen this long and then seen again is news for the team, s");
  s.addInt("stage.SelfLocator.budget_us", 2000, 10, 1000000, "budget of the self-localisation stage");
  s.addInt("stage.BallLocator.budget_us", 500, 10, 1000000, "budget of the ball tracking stage");
  s.addInt("stage.TeamReceiver.budget_us", 300, 10, 1000000, "budget of the team message receiver");
  s.addInt("stage.TeamSender.budget_us", 300, 10, 1000000, "budget of the team message sender");
  s.addInt("stage.TeamBallLocator.budget_us", 200, 10, 1000000, "budget of the team ball stage");
}

}  // namespace trot::worldmodel
