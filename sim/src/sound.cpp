#include "trot/sim/sound.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trot::sim {
namespace {
constexpr double kWarbleHz = 25.0;
constexpr double kWarbleDepthHz = 80.0;
constexpr double kAttackS = 0.03;
constexpr double kReleaseS = 0.05;
constexpr double kSecondHarmonic = 0.3;
constexpr double kSampleS = 1.0 / hal::kAudioSampleRate;
// A whistle from nearer than this sounds as loud as from here (the microphones saturate).
constexpr double kNearestM = 0.3;

double envelope(double t, double duration) {
  if (t < 0.0 || t > duration) return 0.0;
  return std::min({1.0, t / kAttackS, (duration - t) / kReleaseS});
}

// Uniform noise of unit variance: cheaper than a normal draw and just as white.
double unitNoise(Rng& rng) { return (rng.uniform() * 2.0 - 1.0) * std::numbers::sqrt3; }

std::int16_t toSample(double value) {
  return static_cast<std::int16_t>(std::lround(std::clamp(value, -1.0, 32767.0 / 32768.0) * 32768.0));
}
}  // namespace

Soundscape::Soundscape(const FieldModel& field, SoundOptions options, std::uint64_t seed)
    : options_(options), refereeY_(-(field.halfWidth() + 500.0)), rng_(Rng::stream(seed, 0x50D)) {
  whistles_.reserve(512);
  if (options_.neighbourWhistlesPerMinute > 0.0)
    nextNeighbour_ = -std::log(1.0 - rng_.uniform()) * 60.0 / options_.neighbourWhistlesPerMinute;
  else
    nextNeighbour_ = 1e300;
}

void Soundscape::refereeWhistle(double time) {
  Whistle w;
  w.source = WhistleSource::Referee;
  w.start = time;
  w.duration = rng_.uniform(0.5, 1.0);
  w.pitchHz = rng_.uniform(2800.0, 3600.0);
  w.x = 0.0;
  w.y = refereeY_;
  whistles_.push_back(w);
}

void Soundscape::advance(double time) {
  while (nextNeighbour_ <= time) {
    Whistle w;
    w.source = WhistleSource::NeighbourField;
    w.start = nextNeighbour_;
    w.duration = rng_.uniform(0.3, 1.0);
    w.pitchHz = rng_.uniform(2600.0, 3800.0);
    w.amplitude = options_.neighbourAmplitude * std::exp(rng_.uniform(std::log(0.3), std::log(2.0)));
    whistles_.push_back(w);
    nextNeighbour_ += -std::log(1.0 - rng_.uniform()) * 60.0 / options_.neighbourWhistlesPerMinute;
  }
  while (firstActive_ < whistles_.size() && whistles_[firstActive_].start + whistles_[firstActive_].duration < time - 1.0)
    ++firstActive_;
}

double Soundscape::whistleSample(const Whistle& w, double t, double amplitude) const {
  const double e = envelope(t, w.duration);
  if (e <= 0.0) return 0.0;
  // The phase of a tone whose frequency is pitch + depth * sin(2 pi f_w t).
  const double phase = 2.0 * std::numbers::pi * (w.pitchHz * t) -
                       kWarbleDepthHz / kWarbleHz * std::cos(2.0 * std::numbers::pi * kWarbleHz * t);
  return amplitude * e * (std::sin(phase) + kSecondHarmonic * std::sin(2.0 * phase)) / (1.0 + kSecondHarmonic);
}

void Soundscape::render(double time, double x, double y, double motorActivity, Rng& rng, hal::AudioBlock& block) const {
  const double blockEnd = time + static_cast<double>(hal::kAudioBlockFrames) * kSampleS;
  // The whistles that sound in this block, with the amplitude they have at this robot.
  struct Active {
    const Whistle* whistle;
    double amplitude;
  };
  std::array<Active, 8> active{};
  std::size_t count = 0;
  for (std::size_t i = firstActive_; i < whistles_.size() && count < active.size(); ++i) {
    const Whistle& w = whistles_[i];
    if (w.start > blockEnd || w.start + w.duration < time) continue;
    const double amplitude = w.source == WhistleSource::Referee
                                 ? options_.whistleAmplitude / std::max(kNearestM, std::hypot(w.x - x, w.y - y) / 1000.0)
                                 : w.amplitude;
    active[count++] = {&w, amplitude};
  }
  const double motor = options_.motorRms * std::clamp(motorActivity, 0.0, 1.0);
  for (std::size_t n = 0; n < hal::kAudioBlockFrames; ++n) {
    const double t = time + static_cast<double>(n) * kSampleS;
    double tone = 0.0;
    for (std::size_t a = 0; a < count; ++a) tone += whistleSample(*active[a].whistle, t - active[a].whistle->start, active[a].amplitude);
    for (std::size_t channel = 0; channel < hal::kAudioChannels; ++channel) {
      const double noise = options_.crowdRms * unitNoise(rng) + motor * unitNoise(rng);
      block.samples[n * hal::kAudioChannels + channel] = toSample(tone + noise);
    }
  }
}

}  // namespace trot::sim
