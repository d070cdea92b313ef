// The image checksum of every camera frame (ImageStatistics) and every log frame: CRC-32 over
// a 208 x 160 YUYV frame, the sliced implementation against a byte-at-a-time loop in the same run.
#include <array>
#include <vector>

#include <benchmark/benchmark.h>

#include "trot/util/crc32.hpp"

namespace {
std::uint32_t bytewiseCrc32(const std::uint8_t* p, std::size_t size) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFU;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFFU] ^ (c >> 8);
  return c ^ 0xFFFFFFFFU;
}

std::vector<std::uint8_t> frame() {
  std::vector<std::uint8_t> f(208 * 160 * 2);
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = static_cast<std::uint8_t>(i * 131 + 7);
  return f;
}

void BM_Crc32Frame(benchmark::State& state) {
  const auto f = frame();
  for (auto _ : state) benchmark::DoNotOptimize(trot::crc32(f.data(), f.size()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.size()));
}
BENCHMARK(BM_Crc32Frame);

void BM_Crc32FrameBytewiseBaseline(benchmark::State& state) {
  const auto f = frame();
  for (auto _ : state) benchmark::DoNotOptimize(bytewiseCrc32(f.data(), f.size()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.size()));
}
BENCHMARK(BM_Crc32FrameBytewiseBaseline);
}  // namespace
