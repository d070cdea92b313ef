#include "trot/vision/image_statistics.hpp"

#include <array>
#include <bit>
#include <cstring>

#include "trot/representations/frame.hpp"
#include "trot/util/crc32.hpp"

namespace trot::vision {
namespace {
constexpr std::uint64_t kMultiplier = 0x9E3779B97F4A7C15ULL;

std::uint64_t mixWord(std::uint64_t lane, std::uint64_t word) {
  return std::rotl(lane ^ (word * 0xC2B2AE3D27D4EB4FULL), 27) * kMultiplier;
}

}  // namespace

// Every row, one 8-byte word (four pixels) in four, the first word at the row's index mod 4:
// a change over any 7 by 4 pixel rectangle touches a sampled word. Four independent lanes, so
// that the multiplies overlap.
std::uint32_t imageFingerprint(const std::uint8_t* yuyv, int width, int height) {
  const std::size_t rowBytes = std::size_t{static_cast<unsigned>(width)} * 2;
  const std::size_t words = rowBytes / 8;
  std::array<std::uint64_t, 4> lanes{1, 2, 3, 4};
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* bytes = yuyv + static_cast<std::size_t>(row) * rowBytes;
    for (std::size_t i = static_cast<std::size_t>(row) % 4, lane = 0; i < words; i += 4, lane = (lane + 1) % 4) {
      std::uint64_t word = 0;
      std::memcpy(&word, bytes + 8 * i, 8);
      lanes[lane] = mixWord(lanes[lane], word);
    }
  }
  std::uint64_t h = lanes[0] ^ std::rotl(lanes[1], 16) ^ std::rotl(lanes[2], 32) ^ std::rotl(lanes[3], 48);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDULL;
  h ^= h >> 33;
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

namespace {
class ImageStatistics final : public Module {
 public:
  std::string_view name() const override { return "ImageStatistics"; }
  void declare(Declarations& d) const override { d.reads<CameraImage>().writes<ImageSummary>(); }
  void run(const ModuleContext& context) override {
    const auto& image = context.read<CameraImage>();
    auto& summary = context.write<ImageSummary>();
    summary = {};
    if (image.yuyv == nullptr || image.width == 0 || image.height == 0) return;
    std::uint64_t sumY = 0;
    std::uint64_t sumU = 0;
    std::uint64_t sumV = 0;
    std::uint64_t samples = 0;
    for (int row = 0; row < image.height; row += 4) {
      for (int x = 0; x < image.width; x += 4) {
        sumY += image.y(x, row);
        sumU += image.u(x, row);
        sumV += image.v(x, row);
        ++samples;
      }
    }
    summary.meanY = static_cast<std::uint32_t>(sumY / samples);
    summary.meanU = static_cast<std::uint32_t>(sumU / samples);
    summary.meanV = static_cast<std::uint32_t>(sumV / samples);
    summary.fingerprint = imageFingerprint(image.yuyv, image.width, image.height);
    if (image.recorded) summary.checksum = crc32(image.yuyv, std::size_t{image.width} * image.height * 2);
  }
};
}  // namespace

std::unique_ptr<Module> makeImageStatistics() { return std::make_unique<ImageStatistics>(); }
}  // namespace trot::vision
