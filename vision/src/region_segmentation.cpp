#include "trot/vision/region_segmentation.hpp"

#include <array>
#include <cstdlib>

namespace trot::vision {
namespace {
struct UnionFind {
  std::vector<std::int32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::int32_t>(i);
  }
  std::int32_t find(std::int32_t i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      i = parent[static_cast<std::size_t>(i)];
    }
    return i;
  }
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a < b)
      parent[static_cast<std::size_t>(b)] = a;
    else if (b < a)
      parent[static_cast<std::size_t>(a)] = b;
  }
};

int difference(const std::uint8_t* a, const std::uint8_t* b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}
}  // namespace

int segmentRegions(const std::uint8_t* yuv, int width, int height, const RegionParameters& parameters,
                   std::vector<std::int32_t>& regionOf) {
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  regionOf.assign(n, 0);
  if (n == 0) return 0;
  UnionFind pixels(n);
  const auto forEachNeighbourPair = [&](auto&& visit) {
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const auto i = static_cast<std::int32_t>(y * width + x);
        if (x + 1 < width) visit(i, i + 1);
        if (y + 1 < height) visit(i, i + width);
      }
  };
  forEachNeighbourPair([&](std::int32_t a, std::int32_t b) {
    if (difference(yuv + 3 * a, yuv + 3 * b) <= parameters.pixelThreshold) pixels.unite(a, b);
  });
  // Mean colour of each step-1 region (indexed by its root).
  std::vector<std::array<std::int64_t, 4>> sums(n, {0, 0, 0, 0});
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = sums[static_cast<std::size_t>(pixels.find(static_cast<std::int32_t>(i)))];
    for (int c = 0; c < 3; ++c) s[static_cast<std::size_t>(c)] += yuv[3 * i + static_cast<std::size_t>(c)];
    ++s[3];
  }
  const auto mean = [&](std::int32_t root, int c) {
    const auto& s = sums[static_cast<std::size_t>(root)];
    return static_cast<int>(s[static_cast<std::size_t>(c)] / s[3]);
  };
  UnionFind regions(n);
  forEachNeighbourPair([&](std::int32_t a, std::int32_t b) {
    const std::int32_t ra = pixels.find(a);
    const std::int32_t rb = pixels.find(b);
    if (ra == rb) return;
    const int d = std::abs(mean(ra, 0) - mean(rb, 0)) + std::abs(mean(ra, 1) - mean(rb, 1)) + std::abs(mean(ra, 2) - mean(rb, 2));
    if (d <= parameters.regionThreshold) regions.unite(ra, rb);
  });
  std::vector<std::int32_t> id(n, -1);
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto root = static_cast<std::size_t>(regions.find(pixels.find(static_cast<std::int32_t>(i))));
    if (id[root] < 0) id[root] = count++;
    regionOf[i] = id[root];
  }
  return count;
}

}  // namespace trot::vision
