#include "trot/vision/image_statistics.hpp"

#include "trot/representations/frame.hpp"
#include "trot/util/crc32.hpp"

namespace trot::vision {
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
    summary.checksum = crc32(image.yuyv, std::size_t{image.width} * image.height * 2);
  }
};
}  // namespace

std::unique_ptr<Module> makeImageStatistics() { return std::make_unique<ImageStatistics>(); }
}  // namespace trot::vision
