#pragma once
// Recognises the referee's whistle in the microphones' sound: the mean of both channels in
// windows of 512 samples (32 ms) every 256 samples, a Hann window and a real FFT (FFTW), and in
// each window the strongest bin of the whistle band against the noise floor (the median power of
// the spectrum). A window counts when that peak stands `minTonality` above the floor and its
// amplitude reaches `minLevel`; `minDuration` of counting windows in a row make a whistle, and
// after one, `refractory` must pass before the next. Plans are made at construction; process()
// never allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "trot/framework/parameters.hpp"
#include "trot/hal/types.hpp"

namespace trot::audio {

#define TROT_WHISTLE_PARAMETERS(P)                                                                           \
  P(param::Double, minHz, "whistle.min_hz", 2000.0, (500.0, 7900.0), "Hz", "lower edge of the whistle band") \
  P(param::Double, maxHz, "whistle.max_hz", 5000.0, (500.0, 7900.0), "Hz", "upper edge of the whistle band") \
  P(param::Double, minTonality, "whistle.min_tonality", 20.0, (1.0, 1e6), "",                                \
    "a window counts when the band's strongest bin has this many times the spectrum's median power")         \
  P(param::Double, minLevel, "whistle.min_level", 0.04, (0.0, 1.0), "",                                      \
    "and when that peak's amplitude reaches this share of the microphones' full scale")                      \
  P(param::Double, minDurationS, "whistle.min_duration_s", 0.15, (0.032, 5.0), "s",                          \
    "counting windows in a row for this long make a whistle")                                                \
  P(param::Double, refractoryS, "whistle.refractory_s", 1.0, (0.0, 60.0), "s",                               \
    "after a whistle ends, the next one begins no sooner than this")

struct WhistleParams {
  TROT_PARAMETERS(WhistleParams, TROT_WHISTLE_PARAMETERS)
};

namespace detail {
// The k-th smallest of n >= 1 finite non-negative floats, the value std::nth_element would place
// at k; reorders them. Such floats order as their bit patterns do, so one pass counts them by
// quarter octave (exponent and two mantissa bits) and only those in the k-th one's quarter octave
// (a few of a spectrum) are ordered: about 4 times faster than std::nth_element on 255 powers.
float kthSmallestNonNegative(float* values, std::size_t n, std::size_t k);
}  // namespace detail

struct WhistleWindow {
  double tonality = 0.0;
  double level = 0.0;
  double pitchHz = 0.0;
  bool counts = false;
};

class WhistleDetector {
 public:
  static constexpr std::size_t kWindow = 512;
  static constexpr std::size_t kHop = 256;

  explicit WhistleDetector(const WhistleParams& params);
  ~WhistleDetector();
  WhistleDetector(const WhistleDetector&) = delete;
  WhistleDetector& operator=(const WhistleDetector&) = delete;

  // Feeds one block. Returns true when a whistle was recognised in it; onset() and pitch() then
  // tell when it began and its frequency.
  bool process(const hal::AudioBlock& block);
  // The same for samples already in a representation's layout.
  bool process(const std::int16_t* interleaved, hal::TimeNs timestamp);

  hal::TimeNs onset() const { return onset_; }
  double pitch() const { return pitch_; }
  // The window of the last block that stood out most (for figures and the log).
  const WhistleWindow& bestWindow() const { return best_; }
  void reset();

 private:
  WhistleWindow analyse();
  bool step(const WhistleWindow& window);

  WhistleParams params_;
  struct Fft;
  std::unique_ptr<Fft> fft_;
  std::array<float, kWindow> ring_{};  // the last kWindow mono samples, oldest first after `filled_`
  std::array<float, kWindow> hann_{};
  std::size_t filled_ = 0;  // samples in ring_ since the last window
  std::size_t total_ = 0;
  hal::TimeNs sampleTime_ = 0;  // time of the newest sample
  int run_ = 0;                 // counting windows in a row
  hal::TimeNs runStart_ = 0;
  double runPitch_ = 0.0;
  bool inWhistle_ = false;
  hal::TimeNs lastEnd_ = -1;
  hal::TimeNs onset_ = -1;
  double pitch_ = 0.0;
  WhistleWindow best_{};
};

}  // namespace trot::audio
