#include "particle_weighting.hpp"

#include <cmath>

#include "fast_math.hpp"

namespace trot::worldmodel::weighting {

namespace {
// One loop per kind of landmark: a bearing-only landmark skips the distance factor, and only a
// goal centre has the width term.
template <bool kDistance, bool kWidth>
void weighLandmarkKind(const ParticleLanes& particles, const LandmarkTerm& term, Mixture mixture, double* weights) {
  const float* const xs = particles.x;
  const float* const ys = particles.y;
  const float* const cs = particles.cosTheta;
  const float* const ss = particles.sinTheta;
  const float fixedBearingScale = 0.5F / term.bearingVariance;
#pragma omp simd
  for (std::size_t i = 0; i < particles.count; ++i) {
    const float dx = term.targetX - xs[i];
    const float dy = term.targetY - ys[i];
    // The target in the particle's frame, then its angle from the measured direction.
    const float rx = cs[i] * dx + ss[i] * dy;
    const float ry = cs[i] * dy - ss[i] * dx;
    const float error =
        detail::fastAtan2(term.cosBearing * ry - term.sinBearing * rx, term.cosBearing * rx + term.sinBearing * ry);
    float bearingScale = fixedBearingScale;
    float range = 0.0F;
    if constexpr (kDistance || kWidth) range = std::sqrt(dx * dx + dy * dy);
    if constexpr (kWidth) {
      // The goal's angular half-width seen from the particle, near enough: half width / distance.
      const float spread = term.widthSigma / (range > term.minDistance ? range : term.minDistance);
      bearingScale = 0.5F / (term.bearingVariance + spread * spread);
    }
    float fit = mixture.floor + mixture.keep * detail::fastNegExpPoly(error * error * bearingScale);
    if constexpr (kDistance) {
      const float rangeError = rangeResidual(term.distance, range, term.distanceSlack);
      fit *= mixture.floor + mixture.keep * detail::fastNegExpPoly(rangeError * rangeError * term.distanceScale);
    }
    weights[i] *= static_cast<double>(fit);
  }
}
}  // namespace

void weighLandmark(const ParticleLanes& particles, const LandmarkTerm& term, Mixture mixture, double* weights) {
  const bool distance = term.distanceScale > 0.0F;
  const bool width = term.widthSigma > 0.0F;
  if (distance && width)
    weighLandmarkKind<true, true>(particles, term, mixture, weights);
  else if (distance)
    weighLandmarkKind<true, false>(particles, term, mixture, weights);
  else if (width)
    weighLandmarkKind<false, true>(particles, term, mixture, weights);
  else
    weighLandmarkKind<false, false>(particles, term, mixture, weights);
}

void weighLinePoint(const ParticleLanes& particles, float pointX, float pointY, float scale, Mixture mixture,
                    LineMapView map, float* lineWeights) {
  // `map` is a copy: the loop's stores to lineWeights cannot alias it, so it vectorises.
  const float* const xs = particles.x;
  const float* const ys = particles.y;
  const float* const cs = particles.cosTheta;
  const float* const ss = particles.sinTheta;
#pragma omp simd
  for (std::size_t i = 0; i < particles.count; ++i) {
    const float distance =
        lineMapDistance(map, xs[i] + cs[i] * pointX - ss[i] * pointY, ys[i] + ss[i] * pointX + cs[i] * pointY);
    lineWeights[i] *= mixture.floor + mixture.keep * detail::fastNegExpPoly(distance * distance * scale);
  }
}

void applyLineWeights(const float* lineWeights, float exponent, std::size_t count, double* weights) {
  if (exponent < 1.0F) {
#pragma omp simd
    for (std::size_t i = 0; i < count; ++i)
      weights[i] *= static_cast<double>(detail::fastExp2(detail::fastLog2(lineWeights[i]) * exponent));
  } else {
#pragma omp simd
    for (std::size_t i = 0; i < count; ++i) weights[i] *= static_cast<double>(lineWeights[i]);
  }
}

double sumOfPowers(const double* weights, float exponent, std::size_t count) {
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (std::size_t i = 0; i < count; ++i) {
    const double w = weights[i];
    const float power = detail::fastExp2(detail::fastLog2(static_cast<float>(w)) * exponent);
    sum += w > 0.0 ? static_cast<double>(power) : 0.0;
  }
  return sum;
}

}  // namespace trot::worldmodel::weighting
