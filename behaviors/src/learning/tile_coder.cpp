#include <algorithm>
#include <cmath>
#include <string>

#include "trot/behaviors/trap_learner.hpp"

namespace trot::learning {
namespace {
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  // splitmix64's finaliser over the running hash: every coordinate changes every bit of the index.
  std::uint64_t z = h ^ (v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("tile coding: " + what);
}
}  // namespace

void checkTileCoding(const TileCoding& c) {
  require(c.tilings >= 1 && c.tilings <= kMaxTilings, "tilings " + std::to_string(c.tilings) + " is not in [1, 64]");
  require(c.dims >= 1 && c.dims <= kMaxStateDims, "dims " + std::to_string(c.dims) + " is not in [1, 3]");
  require(c.memory >= 1, "memory must be at least 1");
  for (int d = 0; d < c.dims; ++d) {
    const auto i = static_cast<std::size_t>(d);
    const std::string name = "dimension " + std::to_string(d);
    require(std::isfinite(c.low[i]) && std::isfinite(c.high[i]) && c.low[i] < c.high[i],
            name + ": low must be below high");
    require(std::isfinite(c.width[i]) && c.width[i] > 0.0, name + ": width must be positive");
  }
}

TileCoder::TileCoder(const TileCoding& coding) : c_(coding) { checkTileCoding(c_); }

std::uint64_t TileCoder::tilesPerTiling() const {
  std::uint64_t n = 1;
  for (int d = 0; d < c_.dims; ++d) {
    const auto i = static_cast<std::size_t>(d);
    n *= static_cast<std::uint64_t>(std::floor((c_.high[i] - c_.low[i]) / c_.width[i])) + 1;
  }
  return n;
}

void TileCoder::activeTiles(const TrapState& s, TrapAction a, std::span<std::uint32_t> out) const {
  for (int t = 0; t < c_.tilings; ++t) {
    std::uint64_t h = mix(static_cast<std::uint64_t>(t), static_cast<std::uint64_t>(a));
    for (int d = 0; d < c_.dims; ++d) {
      const auto i = static_cast<std::size_t>(d);
      // Tiling t is displaced by t/tilings of a tile times an odd factor per dimension (1, 3, 5),
      // so that the tilings do not all shift along the diagonal.
      const double shift = std::fmod(t * (2.0 * d + 1.0) / c_.tilings, 1.0) * c_.width[i];
      const double v = std::clamp(s[i], c_.low[i], c_.high[i]) - c_.low[i] + shift;
      h = mix(h, static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / c_.width[i]))));
    }
    out[static_cast<std::size_t>(t)] = static_cast<std::uint32_t>(h % c_.memory);
  }
}

}  // namespace trot::learning
