#pragma once
// What the robots' microphones hear: the hall's crowd noise, each robot's own servos, the
// referee's whistle at every kick-off (from the side line), and whistles from a neighbouring
// field at random times, which a robot must not take for its own referee's. The whistle is a
// pea-less referee whistle: a strong tone between 2.8 and 3.6 kHz warbled by +-80 Hz at 25 Hz,
// with its second harmonic, for 0.5 to 1 s. Levels are shares of the microphones' full scale.
// Every draw comes from seeded generators, so a match sounds the same for the same seed.
#include <cstdint>
#include <vector>

#include "trot/framework/field_model.hpp"
#include "trot/hal/types.hpp"
#include "trot/util/rng.hpp"

namespace trot::sim {

struct SoundOptions {
  double crowdRms = 0.03;               // hall and crowd noise at every robot (rms); 0: silent hall
  double motorRms = 0.015;              // a robot's own servos while its legs move at full speed (rms)
  double whistleAmplitude = 0.3;        // the referee's whistle heard from 1 m (peak)
  double neighbourWhistlesPerMinute = 2.0;  // whistles from the next field, at random
  double neighbourAmplitude = 0.03;     // a neighbouring field's whistle as heard on this one (peak, median;
                                        // each whistle between 0.3 and 2 times it)
};

enum class WhistleSource : std::uint8_t { Referee, NeighbourField };

struct Whistle {
  WhistleSource source = WhistleSource::Referee;
  double start = 0.0;     // s of world time
  double duration = 0.8;  // s
  double pitchHz = 3200.0;
  double x = 0.0, y = 0.0;  // mm: where the referee stood (neighbour whistles: unused)
  double amplitude = 0.0;   // neighbour whistles: as heard here (peak)
};

class Soundscape {
 public:
  Soundscape(const FieldModel& field, SoundOptions options, std::uint64_t seed);

  // The referee blows the whistle at `time`, standing at the middle of the side line.
  void refereeWhistle(double time);
  // Schedules the neighbouring field's whistles up to `time` (call as world time advances).
  void advance(double time);
  // One block of sound for a robot at (x, y) whose servos work at `motorActivity` (0..1),
  // starting at `time`. Reads the whistles only; safe from several threads at once.
  void render(double time, double x, double y, double motorActivity, Rng& rng, hal::AudioBlock& block) const;

  // Every whistle so far, in order (for match figures and the whistle experiment).
  const std::vector<Whistle>& whistles() const { return whistles_; }
  const SoundOptions& options() const { return options_; }

 private:
  double whistleSample(const Whistle& whistle, double t, double amplitude) const;

  SoundOptions options_;
  double refereeY_;
  Rng rng_;
  double nextNeighbour_ = 0.0;
  std::vector<Whistle> whistles_;
  std::size_t firstActive_ = 0;  // whistles before this one have ended
};

}  // namespace trot::sim
