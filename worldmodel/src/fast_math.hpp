#pragma once
// Cheap approximations for the per-particle and per-sample inner loops of the world model,
// where exp, atan2 and Gaussian draws dominated the cost. Each one is far more accurate than the
// noise models it feeds (errors stated below); none allocates.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "trot/util/rng.hpp"

namespace trot::worldmodel::detail {

// exp(-x) for x >= 0 from a table with linear interpolation: relative error below 2e-5 up to
// x = kNegExpMax, 0 beyond (exp(-16) = 1e-7, far below every likelihood floor).
inline constexpr float kNegExpMax = 16.0F;
inline constexpr int kNegExpCells = 2048;
inline const std::array<float, kNegExpCells + 2>& negExpTable() {
  static const std::array<float, kNegExpCells + 2> table = [] {
    std::array<float, kNegExpCells + 2> t{};
    for (int i = 0; i <= kNegExpCells + 1; ++i)
      t[static_cast<std::size_t>(i)] =
          static_cast<float>(std::exp(-static_cast<double>(i) * kNegExpMax / kNegExpCells));
    return t;
  }();
  return table;
}
// With the table passed in: inner loops fetch it once instead of checking its initialisation per call.
inline float fastNegExp(float x, const std::array<float, kNegExpCells + 2>& t) {
  if (!(x < kNegExpMax)) return 0.0F;  // also NaN
  if (x <= 0.0F) return x == 0.0F ? 1.0F : std::exp(-x);
  const float f = x * (static_cast<float>(kNegExpCells) / kNegExpMax);
  const int i = static_cast<int>(f);
  const float a = f - static_cast<float>(i);
  return t[static_cast<std::size_t>(i)] + a * (t[static_cast<std::size_t>(i) + 1] - t[static_cast<std::size_t>(i)]);
}
inline float fastNegExp(float x) { return fastNegExp(x, negExpTable()); }

// atan2 by octant reduction and a degree-9 odd polynomial for atan on [0, 1] (Abramowitz and
// Stegun 4.4.49 form): absolute error below 2e-5 rad. atan2(0, 0) = 0, and so is a NaN input.
// Selects only, no branches: the particle weighting runs it four particles at a time.
inline float fastAtan2(float y, float x) {
  const float ax = std::fabs(x);
  const float ay = std::fabs(y);
  const float big = ax > ay ? ax : ay;
  const float small = ax > ay ? ay : ax;
  const bool defined = big > 0.0F && small >= 0.0F;  // false for (0, 0) and NaN
  const float z = (defined ? small : 0.0F) / (defined ? big : 1.0F);
  const float z2 = z * z;
  float r = z * (0.9998660F + z2 * (-0.3302995F + z2 * (0.1801410F + z2 * (-0.0851330F + z2 * 0.0208351F))));
  r = ay > ax ? std::numbers::pi_v<float> / 2.0F - r : r;
  r = x < 0.0F ? std::numbers::pi_v<float> - r : r;
  r = y < 0.0F ? -r : r;
  return defined ? r : 0.0F;
}

// log2 for positive floats: exponent bits plus log2 of the mantissa m in [1, 2) as
// (2 / ln 2) atanh((m - 1) / (m + 1)), four terms of the series: absolute error below 3e-5.
// Zero, denormals, negatives and NaN give -127. Selects only, like fastAtan2.
inline float fastLog2(float x) {
  const bool normal = x >= 1.17549435e-38F;  // false for NaN too
  const auto bits = std::bit_cast<std::uint32_t>(normal ? x : 1.0F);
  const auto exponent = static_cast<float>(static_cast<int>(bits >> 23) - 127);
  const float m = std::bit_cast<float>((bits & 0x007FFFFFU) | 0x3F800000U);
  const float t = (m - 1.0F) / (m + 1.0F);
  const float t2 = t * t;
  const float log2 = exponent + 2.8853900F * t * (1.0F + t2 * (1.0F / 3.0F + t2 * (0.2F + t2 * (1.0F / 7.0F))));
  return normal ? log2 : -127.0F;
}

// 2^y: integer part into the exponent bits, 2^f = e^(f ln 2) for f in [0, 1) by its Taylor
// series to the 6th power: relative error below 2e-5. Below -126 (and NaN) it is 0, from 128
// on infinity. Selects only, like fastAtan2.
inline float fastExp2(float y) {
  const float clamped = y > -126.0F ? (y < 128.0F ? y : 127.0F) : -126.0F;  // NaN: -126
  // floor by truncation (exact in this range; std::floor is a library sequence without SSE4.1).
  float whole = static_cast<float>(static_cast<int>(clamped));
  whole = whole > clamped ? whole - 1.0F : whole;
  const float x = (clamped - whole) * 0.69314718F;
  const float e =
      1.0F +
      x * (1.0F + x * (0.5F + x * (1.0F / 6.0F + x * (1.0F / 24.0F + x * (1.0F / 120.0F + x * (1.0F / 720.0F))))));
  const float value = e * std::bit_cast<float>(static_cast<std::uint32_t>(static_cast<int>(whole) + 127) << 23);
  return y > -126.0F ? (y < 128.0F ? value : std::numeric_limits<float>::infinity()) : 0.0F;
}

// exp(-x) through fastExp2, without a table: where four particles are weighed at a time, one
// table lookup per particle would cost more than the polynomial.
inline float fastNegExpPoly(float x) { return fastExp2(-1.44269504F * x); }

// A zero-mean, unit-variance draw from one 64-bit word: the sum of four 16-bit uniforms
// (Irwin-Hall), scaled. Bell-shaped with tails cut at 3.46 sigma: for motion and diffusion noise
// the difference from a Gaussian is far below what the models know about the real noise, and it
// costs one generator step instead of a logarithm and a square root.
inline float quickNormal(Rng& rng) {
  const std::uint64_t bits = rng.next();
  const auto lane = [bits](int k) { return static_cast<float>((bits >> (16 * k)) & 0xFFFFU); };
  const float sum = lane(0) + lane(1) + lane(2) + lane(3);  // mean 4 * 32767.5
  // Variance of one lane ~ 65536^2 / 12; of the sum 4x that; sd = 65536 / sqrt(3).
  return (sum - 131070.0F) * (1.7320508F / 65536.0F);
}

}  // namespace trot::worldmodel::detail
