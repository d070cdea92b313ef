#include "trot/evaluation/kicks.hpp"

#include <bit>
#include <cmath>

namespace trot::evaluation {

Geometry Geometry::of(const FieldModel& field) {
  Geometry g;
  g.halfLength = field.halfLength();
  g.halfWidth = field.halfWidth();
  g.goalHalfWidth = field.goals.empty() ? g.goalHalfWidth : field.goals[0].width / 2.0;
  g.ballRadius = field.ballDiameter / 2.0;
  return g;
}

KickTracker::KickTracker(Geometry geometry, KickOptions options) : geometry_(geometry), options_(options) {
  shots_.reserve(256);
}

void KickTracker::add(const Frame& f) {
  if (!havePrevious_) {
    prevBallX_ = f.ballX, prevBallY_ = f.ballY, prevT_ = f.t - f.dt;
    prevLastTouch_ = f.lastTouch;
    havePrevious_ = true;
  }
  const bool interrupted = f.ballOut || f.goal || !f.playing;
  const bool touched = f.lastTouch != prevLastTouch_ && f.lastTouch >= 0;
  if (pending_.active && !pending_.resolved) {
    // A reset ball no longer shows where the kick sent it: the step before does.
    if (interrupted) {
      resolve(f, prevBallX_, prevBallY_, prevT_);
    } else if (touched || f.t - pending_.startT >= options_.directionS - 1e-9) {
      resolve(f, f.ballX, f.ballY, f.t);
    }
  }
  if (pending_.active && pending_.resolved) {
    if (touched && f.lastTouch != pending_.robot) {
      end(f.robot(f.lastTouch).team == pending_.team);
    } else if (interrupted || f.t - pending_.startT > options_.passWindowS) {
      end(false);
    } else {
      for (std::uint32_t mates = pending_.aimedAt; mates != 0; mates &= mates - 1) {
        const RobotState& r = f.robot(std::countr_zero(mates));
        if (std::hypot(r.x - f.ballX, r.y - f.ballY) <= options_.nearMm) pending_.cameNear |= mates & (~mates + 1);
      }
    }
  }
  if (f.kicked != 0 && f.playing) {
    const bool byToucher = f.lastTouch >= 0 && (f.kicked >> f.lastTouch & 1U) != 0;
    start(f, byToucher ? f.lastTouch : std::countr_zero(f.kicked));
  }
  prevBallX_ = f.ballX, prevBallY_ = f.ballY, prevT_ = f.t;
  prevLastTouch_ = f.lastTouch;
}

void KickTracker::start(const Frame& f, int robot) {
  if (pending_.active) {
    if (!pending_.resolved) resolve(f, prevBallX_, prevBallY_, prevT_);
    if (pending_.active) end(false);
  }
  const RobotState& r = f.robot(robot);
  pending_ = Pending{};
  pending_.active = true;
  pending_.robot = robot;
  pending_.team = r.team;
  pending_.player = r.player;
  pending_.startT = prevT_;
  pending_.matchTime = f.matchTime;
  pending_.x0 = prevBallX_;
  pending_.y0 = prevBallY_;
  ++counts_[static_cast<std::size_t>(r.team)].kicks;
}

void KickTracker::resolve(const Frame& f, double ballX, double ballY, double t) {
  const double dx = ballX - pending_.x0, dy = ballY - pending_.y0;
  const double moved = std::hypot(dx, dy);
  const double elapsed = t - pending_.startT;
  if (moved < 1.0 || elapsed <= 0.0) {
    pending_.active = false;  // the ball did not go anywhere: no path to judge
    return;
  }
  pending_.ux = dx / moved;
  pending_.uy = dy / moved;
  pending_.reachMm = moved / elapsed / options_.ballDampingPerS;
  pending_.resolved = true;
  classifyShot(f);
  aim(f);
}

void KickTracker::classifyShot(const Frame& f) {
  const int team = pending_.team;
  const double xs = f.teamX(team, pending_.x0), ys = f.teamY(team, pending_.y0);
  const double ux = f.teamX(team, pending_.ux), uy = f.teamY(team, pending_.uy);
  if (ux <= 1e-6) return;
  const double along = (geometry_.halfLength - xs) / ux;
  if (along < 0.0 || along > pending_.reachMm) return;
  const double crossY = ys + along * uy;
  if (std::abs(crossY) > geometry_.goalHalfWidth + options_.nearPostMm) return;
  const bool onTarget = std::abs(crossY) <= geometry_.goalHalfWidth;
  KickCounts& c = counts_[static_cast<std::size_t>(team)];
  ++(onTarget ? c.shotsOnTarget : c.shotsOffTarget);
  shots_.push_back({pending_.matchTime, team, pending_.player, pending_.x0, pending_.y0, crossY, onTarget});
}

void KickTracker::aim(const Frame& f) {
  const double cone = std::cos(options_.passConeRad);
  for (int i = 0; i < f.robotCount; ++i) {
    const RobotState& r = f.robot(i);
    if (i == pending_.robot || r.team != pending_.team || !r.active) continue;
    const double vx = r.x - pending_.x0, vy = r.y - pending_.y0;
    const double d = std::hypot(vx, vy);
    if (d < 1.0 || d > pending_.reachMm + options_.nearMm) continue;
    if ((vx * pending_.ux + vy * pending_.uy) / d >= cone) pending_.aimedAt |= 1U << i;
  }
}

void KickTracker::end(bool caught) {
  KickCounts& c = counts_[static_cast<std::size_t>(pending_.team)];
  if (caught) {
    ++c.passCatch;
  } else if (pending_.cameNear != 0) {
    ++c.passNear;
  }
  pending_.active = false;
}

void KickTracker::finish() {
  if (pending_.active && pending_.resolved) end(false);
  pending_.active = false;
}

}  // namespace trot::evaluation
