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

void declareAudioConfig(ConfigSchema& s) {
  const WhistleParams d;
  s.addDouble("whistle.min_hz", d.minHz, 500.0, 7900.0, "lower edge of the whistle band, Hz");
  s.addDouble("whistle.max_hz", d.maxHz, 500.0, 7900.0, "upper edge of the whistle band, Hz");
  s.addDouble("whistle.min_tonality", d.minTonality, 1.0, 1e6,
              "a window counts when the band's strongest bin has this many times the spectrum's median power");
  s.addDouble("whistle.min_level", d.minLevel, 0.0, 1.0,
              "and when that peak's amplitude reaches this share of the microphones' full scale");
  s.addDouble("whistle.min_duration_s", d.minDurationS, 0.032, 5.0, "counting windows in a row that make a whistle, s");
  s.addDouble("whistle.refractory_s", d.refractoryS, 0.0, 60.0, "after a whistle ends, the next starts no sooner, s");
  s.addInt("stage.WhistleDetector.budget_us", 1000, 10, 1000000, "budget of the whistle detector stage");
}

WhistleParams whistleParamsFrom(const Config& c) {
  WhistleParams p;
  p.minHz = c.getDouble("whistle.min_hz");
  p.maxHz = c.getDouble("whistle.max_hz");
  p.minTonality = c.getDouble("whistle.min_tonality");
  p.minLevel = c.getDouble("whistle.min_level");
  p.minDurationS = c.getDouble("whistle.min_duration_s");
  p.refractoryS = c.getDouble("whistle.refractory_s");
  return p;
}

std::unique_ptr<Module> makeWhistleDetector(const WhistleParams& params) { return std::make_unique<WhistleModule>(params); }

}  // namespace trot::audio
