#pragma once
#include <cstdint>
#include <memory>

#include "trot/framework/module.hpp"

namespace trot::vision {
// Mean Y, U, V over a sparse grid, a sampled fingerprint of the image every frame (the health
// monitor's frozen-camera check: a camera that repeats its frame repeats it) and, when the cycle
// log records the image, a CRC-32 of every pixel (so that a log's outputs depend on every pixel,
// which replay relies on).
std::unique_ptr<Module> makeImageStatistics();

// The sampled fingerprint: a quarter of each row's bytes, in 8-byte words at an offset that
// turns with the row, so that any change over a 7 by 4 pixel rectangle changes it (barring a
// 32-bit collision).
std::uint32_t imageFingerprint(const std::uint8_t* yuyv, int width, int height);
}  // namespace trot::vision
