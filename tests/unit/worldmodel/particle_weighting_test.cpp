// The particle filter's vectorised weighting loops against the formulas they stand for, written
// out with the standard library, and the branch-free fast functions they use at their edges.
#include "../../../worldmodel/src/particle_weighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "../../../worldmodel/src/fast_math.hpp"
#include "trot/util/rng.hpp"

namespace trot::worldmodel {
namespace {
using namespace weighting;

// 203 particles: not a multiple of any vector width, so the loops' tails run too.
struct Particles {
  std::vector<float> x, y, c, s, theta;
  explicit Particles(std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    for (std::size_t i = 0; i < n; ++i) {
      x.push_back(rng.uniformf(-3000.0F, 3000.0F));
      y.push_back(rng.uniformf(-2000.0F, 2000.0F));
      theta.push_back(rng.uniformf(-std::numbers::pi_v<float>, std::numbers::pi_v<float>));
      c.push_back(std::cos(theta.back()));
      s.push_back(std::sin(theta.back()));
    }
  }
  ParticleLanes lanes() const { return {x.data(), y.data(), c.data(), s.data(), x.size()}; }
};

double mixed(double floor, double z2) { return floor + (1.0 - floor) * std::exp(-0.5 * z2); }

double wrapped(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// The likelihood written out: the bearing error against sigma^2 = variance + (width / range)^2,
// and the distance error when there is one (none while the measured distance is between the
// expected one and the slack beyond it).
double referenceLandmark(const Particles& p, std::size_t i, const LandmarkTerm& t, float bearing, float bearingSigma,
                         float distanceSigma, float floor) {
  const double dx = t.targetX - p.x[i];
  const double dy = t.targetY - p.y[i];
  const double range = std::hypot(dx, dy);
  const double error = wrapped(std::atan2(dy, dx) - p.theta[i] - bearing);
  const double spread = t.widthSigma / std::max(range, static_cast<double>(t.minDistance));
  double l = mixed(floor, error * error / (bearingSigma * bearingSigma + spread * spread));
  if (t.distanceScale > 0.0F) {
    double over = t.distance - range;
    if (over > 0.0) over = std::max(0.0, over - static_cast<double>(t.distanceSlack));
    l *= mixed(floor, over * over / (distanceSigma * distanceSigma));
  }
  return l;
}

TEST(ParticleWeighting, LandmarkFactorsMatchTheWrittenOutLikelihood) {
  const Particles p(203, 7);
  const Mixture mixture{0.05F, 0.95F};
  struct Case {
    float bearing, bearingSigma, distance, distanceSigma, halfWidth, slack;
  };
  // A beacon with distance, a goal centre (width term), a post (bearing only), a goal centre with
  // its distance and the goal's depth as slack.
  for (const Case& k :
       {Case{0.4F, 0.05F, 1800.0F, 150.0F, 0.0F, 0.0F}, Case{-1.2F, 0.08F, 0.0F, 0.0F, 400.0F, 0.0F},
        Case{2.9F, 0.05F, 0.0F, 0.0F, 0.0F, 0.0F}, Case{-0.6F, 0.08F, 1400.0F, 350.0F, 400.0F, 300.0F}}) {
    LandmarkTerm t;
    t.targetX = 1350.0F;
    t.targetY = -1000.0F;
    t.cosBearing = std::cos(k.bearing);
    t.sinBearing = std::sin(k.bearing);
    t.bearingVariance = k.bearingSigma * k.bearingSigma;
    t.widthSigma = 0.5F * k.halfWidth;
    t.minDistance = std::max(1.0F, 2.0F * k.halfWidth);
    t.distance = k.distance;
    t.distanceScale = k.distance > 0.0F ? 0.5F / (k.distanceSigma * k.distanceSigma) : 0.0F;
    t.distanceSlack = k.slack;
    // Particle 0 sees the target at the case's bearing and distance (1500 mm without one).
    Particles q = p;
    const float seen = k.distance > 0.0F ? k.distance : 1500.0F;
    q.theta[0] = 0.3F;
    q.c[0] = std::cos(q.theta[0]);
    q.s[0] = std::sin(q.theta[0]);
    q.x[0] = t.targetX - seen * std::cos(q.theta[0] + k.bearing);
    q.y[0] = t.targetY - seen * std::sin(q.theta[0] + k.bearing);
    std::vector<double> weights(q.x.size(), 2.0);
    weighLandmark(q.lanes(), t, mixture, weights.data());
    int below = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
      const double expected = 2.0 * referenceLandmark(q, i, t, k.bearing, k.bearingSigma, k.distanceSigma, 0.05F);
      // fastAtan2 is off by up to 2e-5 rad: up to 2e-5 / sigma^2 x error in the exponent, about 1e-3 of the
      // factor two sigmas out.
      EXPECT_NEAR(weights[i], expected, 2e-3 * expected) << "particle " << i << ", bearing " << k.bearing;
      below += weights[i] < 2.0 * 0.5 ? 1 : 0;
    }
    EXPECT_NEAR(weights[0], 2.0, 1e-3);  // the particle that fits
    EXPECT_GT(below, 100);               // and most of the others do not
  }
}

TEST(ParticleWeighting, LinePointFactorsMatchTheMapLookup) {
  const Particles p(203, 11);
  // A 9 x 7 map of 500 mm cells from (-2000, -1500); cell (i, j) holds 10 i + j mm. Points off the
  // map add their distance from its edge.
  std::vector<float> cells;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 9; ++i) cells.push_back(static_cast<float>(10 * i + j));
  const LineMapView map{cells.data(), 9, 7, -2000.0F, -1500.0F, 500.0F};
  const float px = 700.0F, py = -250.0F, scale = 0.5F / (40.0F * 40.0F);
  std::vector<float> weights(p.x.size(), 1.0F);
  weighLinePoint(p.lanes(), px, py, scale, {0.05F, 0.95F}, map, weights.data());
  int outside = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double fx = (p.x[i] + p.c[i] * px - p.s[i] * py + 2000.0) / 500.0;
    const double fy = (p.y[i] + p.s[i] * px + p.c[i] * py + 1500.0) / 500.0;
    const double cx = std::clamp(fx, 0.0, 8.0);
    const double cy = std::clamp(fy, 0.0, 6.0);
    const auto column = static_cast<int>(cx + 0.5);
    const auto row = static_cast<int>(cy + 0.5);
    const double distance = 10.0 * column + row + 500.0 * std::hypot(fx - cx, fy - cy);
    outside += fx != cx || fy != cy ? 1 : 0;
    const double expected = mixed(0.05, distance * distance / (40.0 * 40.0));
    EXPECT_NEAR(weights[i], expected, 1e-4 * expected + 1e-7) << "particle " << i;
  }
  EXPECT_GT(outside, 10);  // the edge rule was exercised
}

TEST(ParticleWeighting, LineWeightsAreTemperedAndPowersSummed) {
  std::vector<float> lines;
  std::vector<double> weights;
  for (int i = 0; i < 203; ++i) {
    lines.push_back(0.001F + 0.004F * static_cast<float>(i));
    weights.push_back(0.5 + 0.001 * i);
  }
  weights[5] = 0.0;  // a zero weight contributes nothing to the fit
  std::vector<double> tempered = weights;
  applyLineWeights(lines.data(), 0.3F, lines.size(), tempered.data());
  double expectedSum = 0.0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double expected = weights[i] * std::pow(static_cast<double>(lines[i]), 0.3);
    EXPECT_NEAR(tempered[i], expected, 1e-4 * expected + 1e-12) << i;
    if (tempered[i] > 0.0) expectedSum += std::pow(tempered[i], 0.25);
  }
  EXPECT_NEAR(sumOfPowers(tempered.data(), 0.25F, tempered.size()), expectedSum, 1e-4 * expectedSum);
  std::vector<double> untempered = weights;
  applyLineWeights(lines.data(), 1.0F, lines.size(), untempered.data());
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_DOUBLE_EQ(untempered[i], weights[i] * lines[i]);
}

TEST(FastMath, BranchFreeFunctionsKeepTheirEdges) {
  using namespace detail;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(fastAtan2(0.0F, 0.0F), 0.0F);
  EXPECT_EQ(fastAtan2(nan, 1.0F), 0.0F);
  EXPECT_EQ(fastAtan2(1.0F, nan), 0.0F);
  for (float a = -3.14F; a < 3.14F; a += 0.01F)
    EXPECT_NEAR(fastAtan2(7.0F * std::sin(a), 7.0F * std::cos(a)), std::atan2(std::sin(a), std::cos(a)), 2e-5F) << a;
  EXPECT_EQ(fastExp2(-200.0F), 0.0F);
  EXPECT_EQ(fastExp2(nan), 0.0F);
  EXPECT_EQ(fastExp2(200.0F), inf);
  EXPECT_EQ(fastExp2(0.0F), 1.0F);
  for (float y = -120.0F; y < 120.0F; y += 0.37F) EXPECT_NEAR(fastExp2(y) / std::exp2(y), 1.0F, 2e-5F) << y;
  EXPECT_EQ(fastLog2(0.0F), -127.0F);
  EXPECT_EQ(fastLog2(-1.0F), -127.0F);
  EXPECT_EQ(fastLog2(nan), -127.0F);
  for (float x = 1e-30F; x < 1e30F; x *= 3.7F) EXPECT_NEAR(fastLog2(x), std::log2(x), 3e-5F) << x;
  EXPECT_EQ(fastNegExpPoly(0.0F), 1.0F);
  EXPECT_EQ(fastNegExpPoly(1000.0F), 0.0F);
  for (float x = 0.0F; x < 16.0F; x += 0.01F) EXPECT_NEAR(fastNegExpPoly(x) / std::exp(-x), 1.0F, 2e-5F) << x;
}

}  // namespace
}  // namespace trot::worldmodel
