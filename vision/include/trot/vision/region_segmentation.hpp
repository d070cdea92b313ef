#pragma once
// Regions of similar colour for the labelling tool's "click a region" (Jolly Pochie ch. 2).
// The report merges hierarchically over a pyramid, then by colour. This is the simpler merger
// the design allows, in the same two steps: (1) neighbouring pixels (4-connected) whose YUV
// differ by at most `pixelThreshold` (sum of absolute differences) join one region, by
// union-find; (2) colour merging: neighbouring regions whose mean YUV differ by at most
// `regionThreshold` are merged, with the means of step 1. Unlike the pyramid it can leak along a
// slow gradient; step 1's small threshold keeps that rare at the sizes the tool shows.
#include <cstdint>
#include <vector>

namespace trot::vision {

struct RegionParameters {
  int pixelThreshold = 12;
  int regionThreshold = 24;
};

// yuv: three bytes per pixel. Fills regionOf (one id per pixel, ids 0..n-1 in scan order of
// first appearance) and returns n. Host tool code: it allocates.
int segmentRegions(const std::uint8_t* yuv, int width, int height, const RegionParameters& parameters,
                   std::vector<std::int32_t>& regionOf);

}  // namespace trot::vision
