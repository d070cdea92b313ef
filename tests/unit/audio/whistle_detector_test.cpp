// The whistle detector on made sound: a whistle-like tone in noise is found, with its onset and
// pitch; noise, a tone outside the band, a blip too short and a tone too quiet are not.
#include "trot/audio/whistle_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using trot::audio::WhistleDetector;
using trot::audio::WhistleParams;
namespace hal = trot::hal;

namespace {
constexpr double kRate = hal::kAudioSampleRate;

struct Tone {
  double startS = 0.0;
  double durationS = 0.0;
  double hz = 3200.0;
  double amplitude = 0.3;
};

// Feeds `seconds` of noise (rms `noise`) plus the tones; returns the onsets it reports (s).
std::vector<double> listen(WhistleDetector& detector, double seconds, double noise, const std::vector<Tone>& tones,
                           std::vector<double>* pitches = nullptr) {
  std::mt19937 rng(7);
  std::normal_distribution<double> white(0.0, 1.0);
  std::vector<double> onsets;
  const auto blocks = static_cast<std::uint64_t>(seconds * kRate / hal::kAudioBlockFrames);
  hal::AudioBlock block;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    block.timestamp = static_cast<hal::TimeNs>(b * hal::kAudioBlockFrames * 1e9 / kRate);
    block.sequence = b + 1;
    for (std::size_t n = 0; n < hal::kAudioBlockFrames; ++n) {
      const double t = static_cast<double>(b * hal::kAudioBlockFrames + n) / kRate;
      double v = 0.0;
      for (const Tone& tone : tones)
        if (t >= tone.startS && t < tone.startS + tone.durationS)
          v += tone.amplitude * std::sin(2.0 * std::numbers::pi * tone.hz * t);
      for (std::size_t c = 0; c < hal::kAudioChannels; ++c)
        block.samples[n * 2 + c] =
            static_cast<std::int16_t>(std::clamp((v + noise * white(rng)) * 32767.0, -32768.0, 32767.0));
    }
    if (detector.process(block)) {
      onsets.push_back(static_cast<double>(detector.onset()) * 1e-9);
      if (pitches != nullptr) pitches->push_back(detector.pitch());
    }
  }
  return onsets;
}
}  // namespace

TEST(WhistleDetector, FindsAWhistleInNoiseWithItsOnsetAndPitch) {
  WhistleDetector d(WhistleParams{});
  std::vector<double> pitches;
  const auto onsets = listen(d, 4.0, 0.05, {{1.2, 0.8, 3200.0, 0.2}}, &pitches);
  ASSERT_EQ(onsets.size(), 1U);
  EXPECT_NEAR(onsets[0], 1.2, 0.04);
  EXPECT_NEAR(pitches[0], 3200.0, 40.0);
}

TEST(WhistleDetector, NoiseAloneOrAToneOutsideTheBandIsNoWhistle) {
  WhistleDetector d(WhistleParams{});
  EXPECT_TRUE(listen(d, 20.0, 0.1, {}).empty());
  WhistleDetector low(WhistleParams{});
  EXPECT_TRUE(listen(low, 4.0, 0.02, {{1.0, 1.0, 800.0, 0.3}}).empty());  // a hum, well below the band
}

TEST(WhistleDetector, ABlipShorterThanTheMinimumAndAToneTooQuietAreIgnored) {
  WhistleDetector blip(WhistleParams{});
  EXPECT_TRUE(listen(blip, 3.0, 0.02, {{1.0, 0.08, 3000.0, 0.3}}).empty());
  WhistleDetector quiet(WhistleParams{});
  EXPECT_TRUE(listen(quiet, 3.0, 0.002, {{1.0, 0.8, 3000.0, 0.02}}).empty());  // half the minimum level
}

TEST(WhistleDetector, TwoWhistlesAreTwoButAGapInOneIsNotANewOne) {
  WhistleDetector d(WhistleParams{});
  const auto onsets =
      listen(d, 6.0, 0.03, {{1.0, 0.6, 3000.0, 0.2}, {1.62, 0.3, 3000.0, 0.2}, {4.0, 0.6, 3400.0, 0.2}});
  ASSERT_EQ(onsets.size(), 2U);  // the second blast within the refractory time belongs to the first
  EXPECT_NEAR(onsets[0], 1.0, 0.04);
  EXPECT_NEAR(onsets[1], 4.0, 0.04);
}

// The median of a spectrum by quarter-octave buckets is the value std::nth_element gives, on spectra with
// zeros, repeated values, one exponent only and values over a wide range.
TEST(WhistleDetector, KthSmallestByExponentIsNthElement) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> unit(0.0F, 1.0F);
  std::uniform_int_distribution<int> exponent(-40, 10);
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(gen() % 300);
    std::vector<float> values(n);
    for (auto& v : values) {
      switch (trial % 4) {
        case 0:
          v = std::ldexp(unit(gen), exponent(gen));
          break;
        case 1:
          v = gen() % 3 == 0 ? 0.0F : std::ldexp(1.0F, exponent(gen) / 8);
          break;
        case 2:
          v = 1.0F + unit(gen);
          break;
        default:
          v = static_cast<float>(gen() % 5);
          break;
      }
    }
    const std::size_t k = static_cast<std::size_t>(gen() % n);
    std::vector<float> reference = values;
    std::nth_element(reference.begin(), reference.begin() + static_cast<std::ptrdiff_t>(k), reference.end());
    ASSERT_EQ(trot::audio::detail::kthSmallestNonNegative(values.data(), n, k), reference[k])
        << "trial " << trial << ", n " << n << ", k " << k;
  }
}
