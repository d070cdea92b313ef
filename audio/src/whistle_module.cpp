#include "trot/audio/whistle_module.hpp"

#include "trot/representations/audio.hpp"
#include "trot/representations/frame.hpp"

namespace trot::audio {
namespace {

class WhistleModule final : public Module {
 public:
  explicit WhistleModule(const WhistleParams& params) : detector_(params) {}
  std::string_view name() const override { return "WhistleDetector"; }
  void declare(Declarations& d) const override { d.reads<AudioData>().writes<WhistleState>(); }

  void run(const ModuleContext& context) override {
    const auto& audio = context.read<AudioData>();
    auto& state = context.write<WhistleState>();
    state.heard = false;
    state.tonality = 0.0F;
    state.level = 0.0F;
    for (const AudioSamples& block : audio.blocks) {
      if (detector_.process(block.samples.data(), block.timestamp)) {
        state.heard = true;
        state.lastOnset = detector_.onset();
        state.lastPitchHz = static_cast<float>(detector_.pitch());
        ++state.whistles;
      }
      const WhistleWindow& best = detector_.bestWindow();
      if (best.tonality > state.tonality) {
        state.tonality = static_cast<float>(best.tonality);
        state.level = static_cast<float>(best.level);
      }
    }
  }

 private:
  WhistleDetector detector_;
};
}  // namespace

void declareAudioConfig(ConfigSchema& s) { param::declare<WhistleParams>(s); }

WhistleParams whistleParamsFrom(const Config& config) { return param::load<WhistleParams>(config); }

std::unique_ptr<Module> makeWhistleDetector(const WhistleParams& params) { return std::make_unique<WhistleModule>(params); }

}  // namespace trot::audio
