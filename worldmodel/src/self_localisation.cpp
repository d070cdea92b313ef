#include "trot/worldmodel/self_localisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fast_math.hpp"
#include "particle_weighting.hpp"
#include "trot/worldmodel/observation_model.hpp"

namespace trot::worldmodel {
namespace {
constexpr float kPi = std::numbers::pi_v<float>;

float segmentDistance(Vec2 p, const LineSegment& s) {
  const float dx = s.to.x - s.from.x;
  const float dy = s.to.y - s.from.y;
  const float length2 = dx * dx + dy * dy;
  float t = length2 > 0.0F ? ((p.x - s.from.x) * dx + (p.y - s.from.y) * dy) / length2 : 0.0F;
  t = std::clamp(t, 0.0F, 1.0F);
  return std::hypot(p.x - (s.from.x + t * dx), p.y - (s.from.y + t * dy));
}

bool finitePose(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }
}  // namespace

SelfLocalisation::SelfLocalisation(const FieldModel& field, const LocalisationParams& params, std::uint64_t seed)
    : field_(field),
      params_(params),
      rng_(seed),
      particles_(static_cast<std::size_t>(std::max(1, params.particles))),
      scratch_(particles_.size()),
      cos_(particles_.size()),
      sin_(particles_.size()),
      scratchCos_(particles_.size()),
      scratchSin_(particles_.size()),
      laneX_(particles_.size()),
      laneY_(particles_.size()),
      weights_(particles_.size()),
      lineWeights_(particles_.size()) {
  observations_.reserve(LandmarkPercepts{}.landmarks.capacity());
  buildLineMap();
  resetUniform();
}

// A distance map of the field lines (and the centre circle), so a line point costs one lookup.
void SelfLocalisation::buildLineMap() {
  mapMinX_ = -field_.halfLength() - field_.fringeEnd;
  mapMinY_ = -field_.halfWidth() - field_.fringeSide;
  mapWidth_ = static_cast<int>(std::ceil(-2.0F * mapMinX_ / mapCell_)) + 1;
  mapHeight_ = static_cast<int>(std::ceil(-2.0F * mapMinY_ / mapCell_)) + 1;
  lineMap_.assign(static_cast<std::size_t>(mapWidth_) * static_cast<std::size_t>(mapHeight_), 0.0F);
  const auto lines = field_.lines();
  const float radius = field_.centerCircleDiameter / 2.0F;
  for (int j = 0; j < mapHeight_; ++j) {
    for (int i = 0; i < mapWidth_; ++i) {
      const Vec2 p{mapMinX_ + static_cast<float>(i) * mapCell_, mapMinY_ + static_cast<float>(j) * mapCell_};
      float best = std::fabs(std::hypot(p.x, p.y) - radius);
      for (const auto& line : lines) best = std::min(best, segmentDistance(p, line));
      lineMap_[static_cast<std::size_t>(j) * static_cast<std::size_t>(mapWidth_) + static_cast<std::size_t>(i)] = best;
    }
  }
}

float SelfLocalisation::lineDistance(Vec2 p) const {
  return weighting::lineMapDistance({lineMap_.data(), mapWidth_, mapHeight_, mapMinX_, mapMinY_, mapCell_}, p.x, p.y);
}

Pose2 SelfLocalisation::uniformPose() {
  return {rng_.uniformf(-field_.halfLength(), field_.halfLength()),
          rng_.uniformf(-field_.halfWidth(), field_.halfWidth()), rng_.uniformf(-kPi, kPi)};
}

Pose2 SelfLocalisation::poseNear(const Pose2& centre, float spreadMm, float spreadRad) {
  return {centre.x + spreadMm * detail::quickNormal(rng_), centre.y + spreadMm * detail::quickNormal(rng_),
          wrapAngle(centre.theta + spreadRad * detail::quickNormal(rng_))};
}

void SelfLocalisation::clampToCarpet(Pose2& pose) const {
  pose.x = std::clamp(pose.x, -field_.halfLength() - field_.fringeEnd, field_.halfLength() + field_.fringeEnd);
  pose.y = std::clamp(pose.y, -field_.halfWidth() - field_.fringeSide, field_.halfWidth() + field_.fringeSide);
}

void SelfLocalisation::resetUniform() {
  trigValid_ = false;
  for (auto& p : particles_) {
    p.pose = uniformPose();
    p.weight = 1.0F / static_cast<float>(particles_.size());
  }
  wSlow_ = wFast_ = 0.0F;
  smoothedFit_ = 0.0F;
  resetFit_ = -1.0F;
  lostUpdates_ = 1 << 20;
  goodUpdates_ = 0;
  computeEstimate(0.0F, 0.0F);
  estimateValid_ = false;  // the mean of a uniform set is no cluster to stay with
}

void SelfLocalisation::resetTo(const Pose2& pose, float spreadMm, float spreadRad) {
  trigValid_ = false;
  for (auto& p : particles_) {
    p.pose = {rng_.normalf(pose.x, spreadMm), rng_.normalf(pose.y, spreadMm),
              wrapAngle(rng_.normalf(pose.theta, spreadRad))};
    p.weight = 1.0F / static_cast<float>(particles_.size());
  }
  smoothedFit_ = 0.5F;
  computeEstimate(0.5F, 0.0F);
}

void SelfLocalisation::resetToPlacements(const Pose2* poses, int count, float spreadMm, float spreadRad) {
  if (poses == nullptr || count <= 0) return;
  trigValid_ = false;
  const std::size_t n = particles_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2& q = poses[i * static_cast<std::size_t>(count) / n];
    particles_[i].pose = poseNear(q, spreadMm, spreadRad);
    particles_[i].weight = 1.0F / static_cast<float>(n);
  }
  // What was remembered and averaged belongs to the place the robot was taken from.
  for (auto& r : recent_) r.key = -1;
  wSlow_ = wFast_ = 0.0F;
  resetFit_ = -1.0F;
  smoothedFit_ = 0.5F;
  lostUpdates_ = 1 << 20;  // which of the poses is right is the landmarks' to say, anywhere
  goodUpdates_ = 0;
  estimate_.pose = poses[0];
  estimateValid_ = false;  // the first weighted update picks the hypothesis
  computeEstimate(0.5F, 0.0F, false);
}

void SelfLocalisation::seedAround(const Pose2& pose, float share, float spreadMm, float spreadRad) {
  if (!finitePose(pose)) return;
  trigValid_ = false;
  const std::size_t n = particles_.size();
  const auto seeded =
      std::min(n, static_cast<std::size_t>(std::clamp(share, 0.0F, 1.0F) * static_cast<float>(n) + 0.5F));
  const std::size_t kept = n - seeded;
  // An even stride through the set keeps a fair sample of it (after resampling its order is the
  // order of the sources, not random).
  for (std::size_t i = 0; i < kept; ++i) scratch_[i] = {particles_[i * n / kept].pose, 1.0F};
  for (std::size_t i = kept; i < n; ++i) scratch_[i] = {poseNear(pose, spreadMm, spreadRad), 1.0F};
  particles_.swap(scratch_);
  for (auto& p : particles_) p.weight = 1.0F / static_cast<float>(n);
  for (auto& r : recent_) r.key = -1;
  wSlow_ = wFast_ = 0.0F;
  resetFit_ = -1.0F;
  smoothedFit_ = 0.5F;
  estimate_.pose = pose;
  estimateValid_ = false;  // the first weighted update picks the cluster
  computeEstimate(0.5F, 0.0F, false);
}

void SelfLocalisation::predict(const Pose2& d) {
  if (!finitePose(d) || std::fabs(d.x) > 1000.0F || std::fabs(d.y) > 1000.0F || std::fabs(d.theta) > 2.0F) {
    ++rejected_;
    return;
  }
  const float travelled = std::hypot(d.x, d.y);
  const float turned = std::fabs(d.theta);
  const float transBase =
      contact_ ? std::max(params_.transNoiseBase, params_.contactTransNoiseBase) : params_.transNoiseBase;
  const float transGain =
      contact_ ? std::max(params_.transNoisePerMm, params_.contactTransNoisePerMm) : params_.transNoisePerMm;
  const float rotBase = contact_ ? std::max(params_.rotNoiseBase, params_.contactRotNoiseBase) : params_.rotNoiseBase;
  const float rotGain =
      contact_ ? std::max(params_.rotNoisePerRad, params_.contactRotNoisePerRad) : params_.rotNoisePerRad;
  const float sigmaT = transBase + transGain * travelled + params_.transNoisePerRad * turned;
  const float sigmaR = rotBase + rotGain * turned + params_.rotNoisePerMm * travelled;
  const float limitX = field_.halfLength() + field_.fringeEnd;
  const float limitY = field_.halfWidth() + field_.fringeSide;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Particle& p = particles_[i];
    const Pose2 noisy{d.x + sigmaT * detail::quickNormal(rng_), d.y + sigmaT * detail::quickNormal(rng_),
                      d.theta + sigmaR * detail::quickNormal(rng_)};
    // applyMotion, with the heading's cosine and sine from the last weighting when it had them.
    const float c = trigValid_ ? cos_[i] : std::cos(p.pose.theta);
    const float s = trigValid_ ? sin_[i] : std::sin(p.pose.theta);
    p.pose = {p.pose.x + c * noisy.x - s * noisy.y, p.pose.y + s * noisy.x + c * noisy.y,
              wrapAngle(p.pose.theta + noisy.theta)};
    // A robot cannot leave the carpet; keeping particles on it keeps the line map meaningful.
    p.pose.x = std::clamp(p.pose.x, -limitX, limitX);
    p.pose.y = std::clamp(p.pose.y, -limitY, limitY);
  }
  trigValid_ = false;
  // Remembered landmarks move in the robot frame by the inverse of the motion.
  const float cd = std::cos(d.theta);
  const float sd = std::sin(d.theta);
  for (auto& r : recent_) {
    if (r.key < 0) continue;
    if (r.hasPoint) {
      const float px = r.point.x - d.x;
      const float py = r.point.y - d.y;
      r.point = {cd * px + sd * py, -sd * px + cd * py};
      r.observation.bearing = std::atan2(r.point.y, r.point.x);
      if (r.observation.distance > 0.0F) r.observation.distance = std::max(1.0F, std::hypot(r.point.x, r.point.y));
    } else {
      r.observation.bearing = wrapAngle(r.observation.bearing - d.theta);
    }
  }
  // Between observations the estimate follows the odometry.
  estimate_.pose = applyMotion(estimate_.pose, d);
}

// Goals (bit = id) whose two posts are both in the frame, as far apart as the goal is wide (within
// 30 %). Seen obliquely, vision takes the goal's back corner for a post and the near post for the
// other one: the pair then measures a few hundred millimetres apart (a kidnapped robot beside the
// blue goal saw 260 mm), and reset poses on those circles land beside the other post.
std::uint32_t SelfLocalisation::goalsWithPostPair(const LandmarkPercepts& landmarks) const {
  std::uint32_t goals = 0;
  for (const Landmark& a : landmarks.landmarks) {
    if (a.type != LandmarkType::GoalPostLeft || a.id >= field_.goals.size() || a.id >= 32) continue;
    for (const Landmark& b : landmarks.landmarks) {
      if (b.type != LandmarkType::GoalPostRight || b.id != a.id) continue;
      if (!(a.distanceMm > 0.0F) || !(b.distanceMm > 0.0F) || !std::isfinite(a.bearing) || !std::isfinite(b.bearing))
        continue;
      const float dx = a.distanceMm * std::cos(a.bearing) - b.distanceMm * std::cos(b.bearing);
      const float dy = a.distanceMm * std::sin(a.bearing) - b.distanceMm * std::sin(b.bearing);
      const float width = field_.goals[a.id].width;
      if (std::fabs(std::sqrt(dx * dx + dy * dy) - width) <= 0.3F * width) goals |= 1U << a.id;
    }
  }
  return goals;
}

bool SelfLocalisation::toObservation(const Landmark& l, std::uint32_t postPairs, Observation& out) const {
  if (!std::isfinite(l.bearing) || std::fabs(l.bearing) > kPi || !std::isfinite(l.distanceMm) || l.distanceMm < 0.0F ||
      l.distanceMm > params_.maxDistanceMm)
    return false;
  out.bearing = l.bearing;
  // Vision's bearings of beacons and posts are good to 0.3 deg and 0.7 deg (p90 over the
  // experiment's runs); a goal centre seen in part is off by far more.
  const bool post = l.type == LandmarkType::GoalPostLeft || l.type == LandmarkType::GoalPostRight;
  const float leastSigma = l.type == LandmarkType::Beacon ? params_.beaconBearingSigma
                           : post                         ? params_.postBearingSigma
                                                          : params_.bearingSigma;
  out.bearingSigma = std::isfinite(l.bearingSigma) ? std::max(l.bearingSigma, leastSigma) : leastSigma;
  out.distance = 0.0F;
  out.distanceSigma = 0.0F;
  float sigmaFraction = params_.distanceSigmaFraction;
  bool placesResets = false;
  switch (l.type) {
    case LandmarkType::Beacon:
      if (l.id >= field_.beacons.size()) return false;
      out.target = field_.beacons[l.id].position;
      out.distance = l.distanceMm;
      sigmaFraction = params_.beaconDistanceSigmaFraction;
      placesResets = true;
      break;
    case LandmarkType::GoalCenter:
    case LandmarkType::GoalPostLeft:
    case LandmarkType::GoalPostRight: {
      if (l.id >= field_.goals.size()) return false;
      const GoalModel& goal = field_.goals[l.id];
      out.target = l.type == LandmarkType::GoalCenter
                       ? goal.center()
                       : (l.type == LandmarkType::GoalPostLeft ? goal.leftPost() : goal.rightPost());
      out.halfWidth = l.type == LandmarkType::GoalCenter ? goal.width / 2.0F : 0.0F;
      // The centre's distance is to the goal's foot in the image, which near the goal is the back
      // wall (a goalie 25 cm before its goal line measured 55 cm and was pulled 30 cm out).
      out.distanceSlack = l.type == LandmarkType::GoalCenter ? std::max(0.0F, goal.depth) : 0.0F;
      if (params_.goalDistanceSigmaFraction > 0.0F && l.distanceMm > 0.0F) {
        out.distance = l.distanceMm;
        sigmaFraction = params_.goalDistanceSigmaFraction;
        // Only with the goal's other post in the same frame, the goal's width apart: a lone
        // post's side (left or right) is vision's guess, and seen along the goal line with the
        // centre it fits a pose beside either post (a match had a robot 1.2 m beside the right
        // post put beside the left one).
        const bool pair = l.id < 32 && ((postPairs >> l.id) & 1U) != 0;
        placesResets = l.type != LandmarkType::GoalCenter && pair && l.distanceMm <= params_.postResetRangeMm;
      }
      break;
    }
    default:
      return false;
  }
  if (out.distance > 0.0F) {
    const float given = std::isfinite(l.distanceSigmaMm) ? l.distanceSigmaMm : 0.0F;
    out.distanceSigma = std::max({given, sigmaFraction * out.distance, 20.0F});
  }
  out.resetDistance = placesResets && out.distance > 0.0F;
  return true;
}

Pose2 SelfLocalisation::poseFromObservation(const Observation& o) {
  Pose2 pose;
  if (o.resetDistance) {
    // On the circle around the landmark: pick where on it, then face so the bearing fits.
    // A point off the carpet is drawn again (a few times): clamped to the edge, such points would
    // pile up there as a dense, wrong cluster.
    const float limitX = field_.halfLength() + field_.fringeEnd;
    const float limitY = field_.halfWidth() + field_.fringeSide;
    for (int attempt = 0; attempt < 6; ++attempt) {
      const float phi = rng_.uniformf(-kPi, kPi);
      const float d = o.distance + rng_.normalf(0.0F, o.distanceSigma);
      pose.x = o.target.x - d * std::cos(phi) + rng_.normalf(0.0F, params_.resetSpread);
      pose.y = o.target.y - d * std::sin(phi) + rng_.normalf(0.0F, params_.resetSpread);
      if (std::fabs(pose.x) <= limitX && std::fabs(pose.y) <= limitY) break;
    }
  } else {
    pose.x = rng_.uniformf(-field_.halfLength(), field_.halfLength());
    pose.y = rng_.uniformf(-field_.halfWidth(), field_.halfWidth());
  }
  pose.theta =
      wrapAngle(std::atan2(o.target.y - pose.y, o.target.x - pose.x) - o.bearing + rng_.normalf(0.0F, o.bearingSigma));
  clampToCarpet(pose);
  return pose;
}

// As poseFromObservation, but near `near`: with a distance, the point of the circle around the
// landmark in the direction of `near` (moved along the circle by up to localResetMm); bearing only,
// a point within localResetMm of `near`. The heading then fits the bearing.
Pose2 SelfLocalisation::poseFromObservationNear(const Observation& o, const Pose2& near) {
  Pose2 pose;
  const float spread = params_.localResetMm;
  if (o.resetDistance) {
    const float d = std::max(1.0F, o.distance + o.distanceSigma * detail::quickNormal(rng_));
    const float phi = detail::fastAtan2(near.y - o.target.y, near.x - o.target.x) +
                      spread / std::max(d, spread) * detail::quickNormal(rng_);
    pose.x = o.target.x + d * std::cos(phi);
    pose.y = o.target.y + d * std::sin(phi);
  } else {
    pose.x = near.x + spread * detail::quickNormal(rng_);
    pose.y = near.y + spread * detail::quickNormal(rng_);
  }
  clampToCarpet(pose);
  pose.theta = wrapAngle(detail::fastAtan2(o.target.y - pose.y, o.target.x - pose.x) - o.bearing +
                         o.bearingSigma * detail::quickNormal(rng_));
  return pose;
}

void SelfLocalisation::remember(const Landmark& l, const Observation& o) {
  const int key = static_cast<int>(l.type) * 64 + static_cast<int>(l.id);
  Recent* slot = nullptr;
  for (auto& r : recent_)
    if (r.key == key) slot = &r;
  if (slot == nullptr)
    for (auto& r : recent_)
      if (slot == nullptr || r.key < 0 || (slot->key >= 0 && r.age > slot->age)) slot = &r;
  slot->observation = o;
  slot->key = key;
  slot->age = 0;
  const float distance = o.distance > 0.0F ? o.distance : l.distanceMm;
  slot->hasPoint = std::isfinite(distance) && distance > 0.0F && distance <= params_.maxDistanceMm;
  if (slot->hasPoint) slot->point = {distance * std::cos(o.bearing), distance * std::sin(o.bearing)};
}

// Poses from pairs of remembered landmarks, each checked against all remembered ones (bearing
// and distance errors within 3 sigma on average); at most pairPoses_.size(), best first.
void SelfLocalisation::computePairPoses() {
  pairCount_ = 0;
  std::array<float, 8> scores{};
  const float limitX = field_.halfLength() + field_.fringeEnd;
  const float limitY = field_.halfWidth() + field_.fringeSide;
  int solves = 0;
  for (const auto& a : recent_) {
    if (a.key < 0 || !a.observation.resetDistance) continue;
    for (const auto& b : recent_) {
      if (b.key < 0 || &a == &b || solves >= 8) continue;
      const Vec2 ta = a.observation.target;
      const Vec2 tb = b.observation.target;
      if (std::hypot(ta.x - tb.x, ta.y - tb.y) < 300.0F) continue;
      ++solves;
      std::array<Pose2, 2> candidates{};
      const int n = posesFromTwoLandmarks(ta, a.observation.bearing, a.observation.distance, tb, b.observation.bearing,
                                          candidates.data(), 2);
      for (int i = 0; i < n; ++i) {
        const Pose2 c = candidates[static_cast<std::size_t>(i)];
        if (std::fabs(c.x) > limitX || std::fabs(c.y) > limitY) continue;
        float score = 0.0F;
        int terms = 0;
        for (const auto& r : recent_) {
          if (r.key < 0) continue;
          const Observation& o = r.observation;
          const float dx = o.target.x - c.x;
          const float dy = o.target.y - c.y;
          const float e = wrapAngle(detail::fastAtan2(dy, dx) - c.theta - o.bearing) / o.bearingSigma;
          score += e * e;
          ++terms;
          if (o.distance > 0.0F) {
            const float ed =
                weighting::rangeResidual(o.distance, std::sqrt(dx * dx + dy * dy), o.distanceSlack) / o.distanceSigma;
            score += ed * ed;
            ++terms;
          }
        }
        score /= static_cast<float>(std::max(1, terms));
        if (score > 9.0F) continue;
        // Insert by score.
        int at = pairCount_;
        if (at == static_cast<int>(pairPoses_.size())) {
          if (score >= scores[static_cast<std::size_t>(at - 1)]) continue;
          --at;
        } else {
          ++pairCount_;
        }
        while (at > 0 && scores[static_cast<std::size_t>(at - 1)] > score) {
          scores[static_cast<std::size_t>(at)] = scores[static_cast<std::size_t>(at - 1)];
          pairPoses_[static_cast<std::size_t>(at)] = pairPoses_[static_cast<std::size_t>(at - 1)];
          --at;
        }
        scores[static_cast<std::size_t>(at)] = score;
        pairPoses_[static_cast<std::size_t>(at)] = c;
      }
    }
  }
}

void SelfLocalisation::keepPairPosesNear(const Pose2& pose, float radiusMm) {
  int kept = 0;
  for (int i = 0; i < pairCount_; ++i) {
    const Pose2& q = pairPoses_[static_cast<std::size_t>(i)];
    if (std::hypot(q.x - pose.x, q.y - pose.y) <= radiusMm) pairPoses_[static_cast<std::size_t>(kept++)] = q;
  }
  pairCount_ = kept;
}

// A pose from which the team's ball is seen as this frame's ball: anywhere on the circle of the seen
// distance around it, facing so the bearing fits; then the whole pose shifted by the team ball's own
// uncertainty (which moves the robot with the ball, not its heading).
Pose2 SelfLocalisation::poseFromBall() {
  const Observation& o = ballReference_;
  const float phi = rng_.uniformf(-kPi, kPi);
  const float d = std::max(1.0F, o.distance + ballSeenDistanceSigma_ * detail::quickNormal(rng_));
  Pose2 pose{o.target.x - d * std::cos(phi) + ballFieldSigma_ * detail::quickNormal(rng_),
             o.target.y - d * std::sin(phi) + ballFieldSigma_ * detail::quickNormal(rng_),
             wrapAngle(phi - o.bearing + params_.bearingSigma * detail::quickNormal(rng_))};
  clampToCarpet(pose);
  return pose;
}

void SelfLocalisation::setBallReference(Vec2 fieldBall, float fieldSigmaMm, float bearing, float distanceMm,
                                        float distanceSigmaMm) {
  ballReferenceSet_ = false;
  if (!std::isfinite(fieldBall.x) || !std::isfinite(fieldBall.y) || !std::isfinite(bearing) ||
      std::fabs(bearing) > kPi || !std::isfinite(distanceMm) || !(distanceMm > 0.0F) ||
      distanceMm > params_.maxDistanceMm || !std::isfinite(fieldSigmaMm) || !(fieldSigmaMm > 0.0F))
    return;
  const float given = std::isfinite(distanceSigmaMm) ? std::max(0.0F, distanceSigmaMm) : 0.0F;
  const float seen = std::max({given, params_.distanceSigmaFraction * distanceMm, 20.0F});
  Observation& o = ballReference_;
  o = Observation{};
  o.target = fieldBall;
  o.bearing = bearing;
  // Where the team puts the ball is off by up to fieldSigmaMm: seen from distanceMm that is an
  // angle of about fieldSigmaMm / distanceMm, and it adds to the distance's own noise.
  const float angle = std::atan(fieldSigmaMm / distanceMm);
  o.bearingSigma = std::sqrt(params_.bearingSigma * params_.bearingSigma + angle * angle);
  o.distance = distanceMm;
  o.distanceSigma = std::sqrt(seen * seen + fieldSigmaMm * fieldSigmaMm);
  ballSeenDistanceSigma_ = seen;
  ballFieldSigma_ = fieldSigmaMm;
  ballReferenceSet_ = true;
}

void SelfLocalisation::noteTrust() {
  goodUpdates_ = estimate_.confidence >= params_.trustedConfidence ? std::min(goodUpdates_ + 1, 1 << 20) : 0;
  lostUpdates_ = goodUpdates_ > params_.trustUpdates ? 0 : std::min(lostUpdates_ + 1, 1 << 20);
}

// The estimate is the weighted mean of the cluster around the best particle, not of the whole
// set: while the set is still split between two places their mean would lie in neither.
void SelfLocalisation::computeEstimate(float fit, float badFraction, bool aroundBest) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < particles_.size(); ++i)
    if (particles_[i].weight > particles_[best].weight) best = i;
  // Without fresh weights (all equal) the previous estimate marks the cluster. With them, the
  // estimate stays with the cluster at the previous estimate while that holds a good share of
  // the best particle's cluster's weight: a lucky particle drawn from an ambiguous observation
  // (anywhere on the circle around one beacon) must not make the estimate jump.
  // The weighted sums of the cluster (600 mm, 0.7 rad) around a centre. Inside it headings are
  // within 0.7 rad of the centre's, so the mean of the offsets is the mean heading (no sine and
  // cosine per particle).
  struct Sums {
    double w = 0, x = 0, y = 0, t = 0;
    void add(const Particle& p, const Pose2& c) {
      const float dx = p.pose.x - c.x;
      const float dy = p.pose.y - c.y;
      const float dt = wrapAngle(p.pose.theta - c.theta);
      if (dx * dx + dy * dy > 600.0F * 600.0F || std::fabs(dt) > 0.7F) return;
      const double pw = p.weight;
      w += pw;
      x += pw * static_cast<double>(p.pose.x);
      y += pw * static_cast<double>(p.pose.y);
      t += pw * static_cast<double>(dt);
    }
  };
  Pose2 centre = aroundBest ? particles_[best].pose : estimate_.pose;
  Sums sums;
  if (aroundBest && estimateValid_ && params_.keepClusterRatio > 0.0F) {
    // Both clusters in one pass; their weights decide which one the estimate is.
    Sums atBest, atPrevious;
    for (const auto& p : particles_) {
      atBest.add(p, centre);
      atPrevious.add(p, estimate_.pose);
    }
    const bool stay = atPrevious.w >= static_cast<double>(params_.keepClusterRatio) * atBest.w;
    if (stay) centre = estimate_.pose;
    sums = stay ? atPrevious : atBest;
  } else {
    for (const auto& p : particles_) sums.add(p, centre);
  }
  const double w = sums.w, x = sums.x, y = sums.y, t = sums.t;
  if (!(w > 0.0)) return;
  const Pose2 mean{static_cast<float>(x / w), static_cast<float>(y / w),
                   wrapAngle(centre.theta + static_cast<float>(t / w))};
  std::array<double, 9> cov{};
  double total = 0.0;
  for (const auto& p : particles_) {
    const double e[3] = {static_cast<double>(p.pose.x - mean.x), static_cast<double>(p.pose.y - mean.y),
                         static_cast<double>(wrapAngle(p.pose.theta - mean.theta))};
    const double pw = p.weight;
    total += pw;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) cov[static_cast<std::size_t>(r * 3 + k)] += pw * e[r] * e[k];
  }
  for (std::size_t i = 0; i < 9; ++i) estimate_.covariance[i] = static_cast<float>(cov[i] / total);
  estimate_.pose = mean;
  estimateValid_ = aroundBest || estimateValid_;
  const float spread = std::sqrt(std::max(0.0F, estimate_.covariance[0] + estimate_.covariance[4]));
  const float confidence = std::clamp(fit, 0.0F, 1.0F) * std::exp(-spread / 500.0F) * (1.0F - 0.5F * badFraction);
  estimate_.confidence = std::isfinite(confidence) ? std::clamp(confidence, 0.0F, 1.0F) : 0.0F;
}

}  // namespace trot::worldmodel
