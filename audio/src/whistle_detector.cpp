#include "trot/audio/whistle_detector.hpp"

#include <fftw3.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>

namespace trot::audio {

namespace detail {
float kthSmallestNonNegative(float* values, std::size_t n, std::size_t k) {
  // The key: the exponent and the two highest mantissa bits, a quarter octave.
  constexpr int kShift = 21;
  const auto key = [](float v) { return std::bit_cast<std::uint32_t>(v) >> kShift; };
  std::array<std::uint32_t, (1U << (32 - kShift - 1))> counts{};
  for (std::size_t i = 0; i < n; ++i) ++counts[key(values[i])];
  std::uint32_t bucket = 0;
  std::size_t below = 0;
  while (below + counts[bucket] <= k) below += counts[bucket++];
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {  // without a branch: which values are kept is not predictable
    values[m] = values[i];
    m += static_cast<std::size_t>(key(values[i]) == bucket);
  }
  std::nth_element(values, values + (k - below), values + m);
  return values[k - below];
}

}  // namespace detail

namespace {
constexpr double kBinHz = static_cast<double>(hal::kAudioSampleRate) / WhistleDetector::kWindow;
constexpr std::size_t kBins = WhistleDetector::kWindow / 2 + 1;
constexpr hal::TimeNs kSampleNs = 1'000'000'000 / hal::kAudioSampleRate;

// FFTW's planner is not thread-safe, and the robots of a match start on several threads.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

struct WhistleDetector::Fft {
  float* in = nullptr;
  fftwf_complex* out = nullptr;
  fftwf_plan plan = nullptr;
  std::array<float, kBins> power{};
  std::array<float, kBins> scratch{};
  Fft() {
    std::lock_guard lock(plannerMutex());
    in = fftwf_alloc_real(kWindow);
    out = fftwf_alloc_complex(kBins);
    plan = fftwf_plan_dft_r2c_1d(static_cast<int>(kWindow), in, out, FFTW_ESTIMATE);
  }
  ~Fft() {
    std::lock_guard lock(plannerMutex());
    fftwf_destroy_plan(plan);
    fftwf_free(out);
    fftwf_free(in);
  }
  Fft(const Fft&) = delete;
  Fft& operator=(const Fft&) = delete;
};

WhistleDetector::WhistleDetector(const WhistleParams& params) : params_(params), fft_(std::make_unique<Fft>()) {
  for (std::size_t i = 0; i < kWindow; ++i)
    hann_[i] =
        static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / (kWindow - 1)));
}

WhistleDetector::~WhistleDetector() = default;

void WhistleDetector::reset() {
  ring_.fill(0.0F);
  filled_ = total_ = 0;
  run_ = 0;
  inWhistle_ = false;
  lastEnd_ = onset_ = -1;
  best_ = {};
}

bool WhistleDetector::process(const hal::AudioBlock& block) { return process(block.samples.data(), block.timestamp); }

bool WhistleDetector::process(const std::int16_t* interleaved, hal::TimeNs timestamp) {
  bool recognised = false;
  best_ = {};
  for (std::size_t n = 0; n < hal::kAudioBlockFrames; ++n) {
    // The newest samples go to the end of the window; every hop the window moves on by a hop.
    const float mono = (static_cast<float>(interleaved[2 * n]) + static_cast<float>(interleaved[2 * n + 1])) / 65536.0F;
    ring_[kWindow - kHop + filled_] = mono;
    ++filled_;
    ++total_;
    sampleTime_ = timestamp + static_cast<hal::TimeNs>(n) * kSampleNs;
    if (filled_ < kHop) continue;
    filled_ = 0;
    if (total_ >= kWindow) {
      const WhistleWindow w = analyse();
      if (w.tonality > best_.tonality) best_ = w;
      recognised = step(w) || recognised;
    }
    std::memmove(ring_.data(), ring_.data() + kHop, (kWindow - kHop) * sizeof(float));
  }
  return recognised;
}

bool WhistleDetector::step(const WhistleWindow& w) {
  const hal::TimeNs windowStart = sampleTime_ - static_cast<hal::TimeNs>(kWindow - 1) * kSampleNs;
  if (!w.counts) {
    if (inWhistle_) lastEnd_ = sampleTime_;
    inWhistle_ = false;
    run_ = 0;
    return false;
  }
  if (run_ == 0) {
    runStart_ = windowStart;
    runPitch_ = 0.0;
  }
  ++run_;
  runPitch_ = std::max(runPitch_, w.pitchHz);
  const double duration = static_cast<double>(sampleTime_ - runStart_) * 1e-9;
  const bool rested = lastEnd_ < 0 || static_cast<double>(runStart_ - lastEnd_) * 1e-9 >= params_.refractoryS;
  if (inWhistle_ || duration < params_.minDurationS || !rested) return false;
  inWhistle_ = true;
  onset_ = runStart_;
  pitch_ = w.pitchHz;
  return true;
}

WhistleWindow WhistleDetector::analyse() {
  Fft& f = *fft_;
  for (std::size_t i = 0; i < kWindow; ++i) f.in[i] = ring_[i] * hann_[i];
  fftwf_execute(f.plan);
  for (std::size_t k = 0; k < kBins; ++k) f.power[k] = f.out[k][0] * f.out[k][0] + f.out[k][1] * f.out[k][1];
  // The floor: the median power over the spectrum without DC and Nyquist.
  std::copy(f.power.begin() + 1, f.power.end() - 1, f.scratch.begin());
  const std::size_t middle = (kBins - 2) / 2;
  const double floor =
      std::max(1e-12, static_cast<double>(detail::kthSmallestNonNegative(f.scratch.data(), kBins - 2, middle)));
  const auto first = static_cast<std::size_t>(std::ceil(params_.minHz / kBinHz));
  const auto last = std::min(kBins - 2, static_cast<std::size_t>(std::floor(params_.maxHz / kBinHz)));
  std::size_t peak = first;
  for (std::size_t k = first; k <= last; ++k)
    if (f.power[k] > f.power[peak]) peak = k;
  // A tone of amplitude A gives |X| = A N / 4 under a Hann window, spread over about three bins.
  const double energy = static_cast<double>(f.power[peak - 1]) + f.power[peak] + f.power[peak + 1];
  WhistleWindow w;
  w.tonality = static_cast<double>(f.power[peak]) / floor;
  w.level = std::sqrt(energy) * 4.0 / static_cast<double>(kWindow);
  w.pitchHz = static_cast<double>(peak) * kBinHz;
  w.counts = w.tonality >= params_.minTonality && w.level >= params_.minLevel;
  return w;
}

}  // namespace trot::audio
