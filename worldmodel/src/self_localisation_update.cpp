// SelfLocalisation::update and its steps: this frame's observations, the particles weighed by
// them, the share of the set to reset, and the resampling.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "fast_math.hpp"
#include "particle_weighting.hpp"
#include "trot/worldmodel/observation_model.hpp"
#include "trot/worldmodel/self_localisation.hpp"

namespace trot::worldmodel {
namespace {
weighting::Mixture mixtureOf(const LocalisationParams& params) {
  return {params.outlierFloor, 1.0F - params.outlierFloor};
}
}  // namespace

// The frame's percepts and how many of them were unusable (not finite, or impossibly far).
struct SelfLocalisation::Tally {
  int bad = 0;
  int total = 0;
  float badFraction() const { return total > 0 ? static_cast<float>(bad) / static_cast<float>(total) : 0.0F; }
};

// The line points weighed this frame, each with its likelihood's 1 / (2 sigma^2).
struct SelfLocalisation::LinePoints {
  std::array<Vec2, 48> points{};
  std::array<float, 48> scales{};
  int count = 0;
};

void SelfLocalisation::update(const LandmarkPercepts& landmarks, const LinePointPercepts& linePoints) {
  Tally tally;
  const std::size_t landmarkCount = collectObservations(landmarks, tally);
  LinePoints lines;
  selectLinePoints(linePoints, tally, lines);
  rejected_ += static_cast<std::uint64_t>(tally.bad);
  const float badFraction = tally.badFraction();
  if (static_cast<int>(observations_.size()) + lines.count == 0) {
    // Nothing to weigh by: the belief only spreads with the motion; confidence fades slowly.
    smoothedFit_ *= badFraction > 0.0F ? 0.9F : 0.99F;
    computeEstimate(smoothedFit_, badFraction, false);
    noteTrust();
    return;
  }
  const float fit = weigh(lines);
  float resetFraction = resetShare(fit);
  smoothedFit_ += 0.2F * (fit - smoothedFit_);
  computeEstimate(smoothedFit_, badFraction);
  noteTrust();
  // A recently trusted estimate is off by a push at most: its resets stay near it (see
  // LocalisationParams::globalResetDelay).
  const bool localOnly = params_.globalResetDelay > 0 && estimateValid_ && lostUpdates_ < params_.globalResetDelay;
  resetFraction = checkPairPoses(landmarkCount, localOnly, resetFraction);
  resample(landmarkCount, resetFraction, localOnly);
}

// The frame's landmarks as observations (remembered for the pair poses), then the ball set against
// the team's ball (setBallReference), which is weighed with them; returns how many are landmarks,
// the reset's sources (the ball is drawn from only with ballResetShare > 0).
std::size_t SelfLocalisation::collectObservations(const LandmarkPercepts& landmarks, Tally& tally) {
  observations_.clear();
  for (auto& r : recent_)
    if (r.key >= 0 && ++r.age > params_.pairMemory) r.key = -1;
  const std::uint32_t postPairs = goalsWithPostPair(landmarks);
  for (const Landmark& l : landmarks.landmarks) {
    ++tally.total;
    Observation o;
    if (toObservation(l, postPairs, o)) {
      observations_.push_back(o);
      remember(l, o);
    } else {
      ++tally.bad;
    }
  }
  const std::size_t landmarkCount = observations_.size();
  if (ballReferenceSet_ && observations_.size() < LandmarkPercepts{}.landmarks.capacity())
    observations_.push_back(ballReference_);
  ballReferenceSet_ = false;
  return landmarkCount;
}

// Points beyond linePointMaxRange are not bad, only too uncertain to use: they are skipped first,
// then a spread of at most maxLinePoints of the rest is taken.
void SelfLocalisation::selectLinePoints(const LinePointPercepts& linePoints, Tally& tally, LinePoints& out) const {
  const std::size_t lineCount = linePoints.points.size();
  std::array<Vec2, 48> near{};
  std::size_t nearCount = 0;
  for (std::size_t i = 0; i < lineCount; ++i) {
    const Vec2 p = linePoints.points[i];
    const float range = std::sqrt(p.x * p.x + p.y * p.y);
    if (!std::isfinite(range) || range > params_.maxDistanceMm) {
      ++tally.total;
      ++tally.bad;
      continue;
    }
    if (range <= params_.linePointMaxRange) near[nearCount++] = p;
  }
  const std::size_t lineStride =
      std::max<std::size_t>(1, (nearCount + static_cast<std::size_t>(std::max(1, params_.maxLinePoints)) - 1) /
                                   static_cast<std::size_t>(std::max(1, params_.maxLinePoints)));
  for (std::size_t i = 0; i < nearCount; i += lineStride) {
    const Vec2 p = near[i];
    ++tally.total;
    const float sigma = params_.linePointSigma + params_.linePointSigmaPerMm * std::sqrt(p.x * p.x + p.y * p.y);
    out.scales[static_cast<std::size_t>(out.count)] = 0.5F / (sigma * sigma);
    out.points[static_cast<std::size_t>(out.count++)] = p;
  }
}

// Each particle's weight is the product of its observations' factors; returns the mean
// per-observation fit (the weights' geometric mean per observation, over the particles).
float SelfLocalisation::weigh(const LinePoints& lines) {
  const float lineExponent =
      lines.count > 0 ? std::min(1.0F, params_.linePointsWorth / static_cast<float>(lines.count)) : 1.0F;
  const float exponent =
      1.0F / (static_cast<float>(observations_.size()) + lineExponent * static_cast<float>(lines.count));
  loadLanes();
  weighLandmarks();
  if (lines.count > 0) weighLinePoints(lines, lineExponent);
  if (halfSign_ != 0.0F) weighHalfConstraint();
  return normaliseWeights(exponent);
}

// The particles as separate arrays, for the weighting loops (four or more particles per
// instruction), and every weight 1.
void SelfLocalisation::loadLanes() {
  for (std::size_t pi = 0; pi < particles_.size(); ++pi) {
    const Pose2& pose = particles_[pi].pose;
    cos_[pi] = std::cos(pose.theta);  // also for the next predict (resampling carries them)
    sin_[pi] = std::sin(pose.theta);
    laneX_[pi] = pose.x;
    laneY_[pi] = pose.y;
    weights_[pi] = 1.0;
  }
}

void SelfLocalisation::weighLandmarks() {
  const weighting::ParticleLanes lanes{laneX_.data(), laneY_.data(), cos_.data(), sin_.data(), particles_.size()};
  for (const Observation& o : observations_) {
    weighting::LandmarkTerm term;
    term.targetX = o.target.x;
    term.targetY = o.target.y;
    term.cosBearing = std::cos(o.bearing);
    term.sinBearing = std::sin(o.bearing);
    term.bearingVariance = o.bearingSigma * o.bearingSigma;
    term.widthSigma = params_.goalWidthSigma * o.halfWidth;
    term.minDistance = std::max(1.0F, 2.0F * o.halfWidth);
    term.distance = o.distance;
    term.distanceScale = o.distance > 0.0F ? 0.5F / (o.distanceSigma * o.distanceSigma) : 0.0F;
    term.distanceSlack = o.distanceSlack;
    weighting::weighLandmark(lanes, term, mixtureOf(params_), weights_.data());
  }
}

// The line points' factors, multiplied in float (at most 10 factors >= the floor each: no
// underflow), count as `exponent` of an observation each.
void SelfLocalisation::weighLinePoints(const LinePoints& lines, float exponent) {
  const weighting::ParticleLanes lanes{laneX_.data(), laneY_.data(), cos_.data(), sin_.data(), particles_.size()};
  std::fill(lineWeights_.begin(), lineWeights_.end(), 1.0F);
  const weighting::LineMapView map{lineMap_.data(), mapWidth_, mapHeight_, mapMinX_, mapMinY_, mapCell_};
  for (int i = 0; i < lines.count; ++i) {
    const Vec2 p = lines.points[static_cast<std::size_t>(i)];
    weighting::weighLinePoint(lanes, p.x, p.y, lines.scales[static_cast<std::size_t>(i)], mixtureOf(params_), map,
                              lineWeights_.data());
  }
  weighting::applyLineWeights(lineWeights_.data(), exponent, particles_.size(), weights_.data());
}

// Particles outside the half the game puts the robot in weigh as an outlier observation.
void SelfLocalisation::weighHalfConstraint() {
  const auto floor = static_cast<double>(mixtureOf(params_).floor);
  for (std::size_t pi = 0; pi < particles_.size(); ++pi)
    if (particles_[pi].pose.x * halfSign_ < -halfMargin_) weights_[pi] *= floor;
}

// The weights into the particles, normalised (all equal when they sum to nothing); returns the fit.
float SelfLocalisation::normaliseWeights(float exponent) {
  const std::size_t size = particles_.size();
  double sum = 0.0;
  for (std::size_t pi = 0; pi < size; ++pi) {
    particles_[pi].weight = static_cast<float>(weights_[pi]);
    sum += weights_[pi];
  }
  const double perObservation = weighting::sumOfPowers(weights_.data(), exponent, size);
  const auto n = static_cast<double>(size);
  const auto fit = static_cast<float>(perObservation / n);
  ++updates_;
  fitSum_ += static_cast<double>(fit);
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    for (auto& particle : particles_) particle.weight = 1.0F;
    sum = n;
  }
  for (auto& particle : particles_) particle.weight = static_cast<float>(particle.weight / sum);
  return fit;
}

// Augmented MCL: when the short-term fit drops well below the long-term one, the robot has
// probably been moved, and part of the set is drawn from the observations instead. Returns that
// part.
float SelfLocalisation::resetShare(float fit) {
  wSlow_ = wSlow_ == 0.0F ? fit : wSlow_ + params_.alphaSlow * (fit - wSlow_);
  wFast_ = wFast_ == 0.0F ? fit : wFast_ + params_.alphaFast * (fit - wFast_);
  float resetFraction = wSlow_ > 0.0F ? std::clamp(1.0F - wFast_ / (std::max(1e-3F, params_.resetRatio) * wSlow_), 0.0F,
                                                   params_.maxResetFraction)
                                      : 0.0F;
  // The ratio alone misses a collapse that was there from the start (uniform prior, or a long
  // time lost): a poor absolute fit resets too.
  // Averaged over a few updates: one frame with a false line point or a goal seen in part halves
  // the fit of a right estimate, and a reset then only scatters particles to where that frame's
  // few observations fit too.
  resetFit_ =
      resetFit_ < 0.0F ? fit : resetFit_ + std::clamp(params_.resetFitSmoothing, 0.0F, 1.0F) * (fit - resetFit_);
  if (params_.resetFitThreshold > 0.0F && resetFit_ < params_.resetFitThreshold)
    resetFraction = std::max(resetFraction, params_.maxResetFraction * (1.0F - resetFit_ / params_.resetFitThreshold));
  return resetFraction;
}

// Landmark pairs: when resetting, and every pairEvery updates to catch a wrong cluster that fits
// this frame's few observations well. When none of their poses is near the estimate, at least
// pairInject of the set is reset; returns the share to reset.
float SelfLocalisation::checkPairPoses(std::size_t landmarkCount, bool localOnly, float resetFraction) {
  const bool check =
      landmarkCount > 0 && params_.pairMemory > 0 &&
      (resetFraction > 0.0F ||
       (params_.pairInject > 0.0F && updates_ % static_cast<std::uint64_t>(std::max(1, params_.pairEvery)) == 0));
  if (!check) {
    pairCount_ = 0;
    return resetFraction;
  }
  computePairPoses();
  if (localOnly && params_.delayPairResets) keepPairPosesNear(estimate_.pose, 2.0F * params_.localResetMm);
  bool agrees = pairCount_ == 0;
  for (int i = 0; i < pairCount_ && !agrees; ++i) {
    const Pose2& q = pairPoses_[static_cast<std::size_t>(i)];
    agrees = std::hypot(q.x - estimate_.pose.x, q.y - estimate_.pose.y) <= params_.pairAgreeMm &&
             std::fabs(wrapAngle(q.theta - estimate_.pose.theta)) <= params_.pairAgreeRad;
  }
  return agrees ? resetFraction : std::max(resetFraction, std::min(params_.pairInject, params_.maxResetFraction));
}

// Low-variance resampling into the scratch set, with the reset share drawn from observations.
// Line points alone never reset: the field is full of lines, and poses drawn uniformly that happen
// to fit one frame's points would only scatter the set. The team's ball (setBallReference) is a
// source too when ballResetShare > 0: its poses lie within the seen distance of a ball the team
// places, so they do not scatter the set.
void SelfLocalisation::resample(std::size_t landmarkCount, float resetFraction, bool localOnly) {
  const std::size_t size = particles_.size();
  const bool ballSource = observations_.size() > landmarkCount && params_.ballResetShare > 0.0F;
  const auto resets = landmarkCount == 0 && !ballSource
                          ? std::size_t{0}
                          : static_cast<std::size_t>(resetFraction * static_cast<float>(size) + 0.5F);
  const std::size_t kept = size - resets;
  keepByWeight(kept);
  for (std::size_t i = kept; i < size; ++i) scratch_[i] = {resetPose(landmarkCount, ballSource, localOnly), 1.0F};
  for (std::size_t i = kept; i < size; ++i) {
    scratchCos_[i] = std::cos(scratch_[i].pose.theta);
    scratchSin_[i] = std::sin(scratch_[i].pose.theta);
  }
  resetCount_ += resets;
  particles_.swap(scratch_);
  cos_.swap(scratchCos_);
  sin_.swap(scratchSin_);
  trigValid_ = true;
  for (auto& particle : particles_) particle.weight = 1.0F / static_cast<float>(size);
}

// The first `kept` of the scratch set, drawn by weight (one uniform offset, evenly spaced), with
// their headings' cosine and sine.
void SelfLocalisation::keepByWeight(std::size_t kept) {
  const std::size_t size = particles_.size();
  const double step = 1.0 / static_cast<double>(std::max<std::size_t>(1, kept));
  double target = rng_.uniform() * step;
  double cumulative = particles_[0].weight;
  std::size_t source = 0;
  for (std::size_t i = 0; i < kept; ++i) {
    while (target > cumulative && source + 1 < size) cumulative += particles_[++source].weight;
    scratch_[i] = {particles_[source].pose, 1.0F};
    scratchCos_[i] = cos_[source];
    scratchSin_[i] = sin_[source];
    target += step;
  }
}

// One reset particle: around a landmark-pair pose (pairShare of them), around the team's ball, from
// one landmark (near the estimate, or anywhere it allows), or uniform.
Pose2 SelfLocalisation::resetPose(std::size_t landmarkCount, bool ballSource, bool localOnly) {
  if (pairCount_ > 0 && rng_.uniform() < static_cast<double>(params_.pairShare))
    return poseNear(pairPoses_[rng_.below(static_cast<std::size_t>(pairCount_))], params_.pairSpreadMm,
                    params_.pairSpreadRad);
  if (ballSource && (landmarkCount == 0 || rng_.uniform() < static_cast<double>(params_.ballResetShare)))
    return poseFromBall();
  if (landmarkCount > 0) {
    const Observation& o = observations_[rng_.below(landmarkCount)];
    const bool local = localOnly || (estimateValid_ && params_.localResetShare > 0.0F &&
                                     rng_.uniform() < static_cast<double>(params_.localResetShare));
    return local ? poseFromObservationNear(o, estimate_.pose) : poseFromObservation(o);
  }
  return uniformPose();
}

}  // namespace trot::worldmodel
