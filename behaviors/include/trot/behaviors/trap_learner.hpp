#pragma once
// The trap learner of the Jolly Pochie paper, ch. 4.4 and Fig. 4.4: episodic SMDP Sarsa(lambda)
// over a linear tile coding (CMAC) of the ball's state, with two actions, ready and trap.
//
//   TrapLearner learner(TileCoding{}, SarsaParameters{}, seed);  // the paper's settings
//   TrapAction a = learner.start(state);   // the first decision after the kick
//   while (...) a = learner.step(state);   // every 40 ms while the reward is 0
//   learner.finish(+1.0);                  // +1 held, -1 failed trap or collision
//   partner.replay(learner.episode());     // experience sharing (ch. 4.5.3)
//
// The state is (x, dx) in mm and mm per 40 ms step, optionally with the ball's lateral offset y in
// mm (the two-dimensional case of ch. 4.7). Every tiling's tiles are hashed into one table of
// `memory` weights shared by both actions. The step size alpha is for the whole Q value, so each
// of the active tiles moves by alpha / tilings (as in the keepaway learner the paper builds on).
// All storage is allocated in the constructor: start, step, finish, replay and greedy never allocate.
#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "trot/util/rng.hpp"

namespace trot::learning {

inline constexpr int kMaxStateDims = 3;
inline constexpr int kMaxTilings = 64;
inline constexpr int kTrapActionCount = 2;
enum class TrapAction : std::uint8_t { Ready = 0, Trap = 1 };
const char* trapActionName(TrapAction a);

using TrapState = std::array<double, kMaxStateDims>;  // x, dx, y (y only when dims == 3)

// The tile coding (ch. 4.4: 32 tilings, tiles of 20 mm in x and 50 mm in dx, about 5,000 tiles).
struct TileCoding {
  int tilings = 32;
  int dims = 2;
  std::array<double, kMaxStateDims> low{0.0, -200.0, -150.0};
  std::array<double, kMaxStateDims> high{2000.0, 200.0, 150.0};
  std::array<double, kMaxStateDims> width{20.0, 50.0, 30.0};
  std::uint32_t memory = 5000;  // hashed tiles (weights), both actions together
};

// Throws std::invalid_argument naming the field and its allowed range.
void checkTileCoding(const TileCoding& c);

class TileCoder {
 public:
  explicit TileCoder(const TileCoding& coding);
  // The tile of each tiling for (state, action), hashed into [0, memory); out.size() >= tilings.
  // State values outside [low, high] are clamped to the range.
  void activeTiles(const TrapState& s, TrapAction a, std::span<std::uint32_t> out) const;
  const TileCoding& coding() const { return c_; }
  // Tiles of one tiling over the whole range before hashing (per action).
  std::uint64_t tilesPerTiling() const;

 private:
  TileCoding c_;
};

// Fig. 4.4's parameters: epsilon 0.01, lambda 0, alpha 0.5, gamma 1.
struct SarsaParameters {
  double alpha = 0.5;
  double epsilon = 0.01;
  double lambda = 0.0;
  double gamma = 1.0;
};
void checkSarsaParameters(const SarsaParameters& p);

// One decision of an episode: the state, the action taken in it and the reward that followed.
struct TrapExperience {
  std::array<float, kMaxStateDims> state{};
  TrapAction action = TrapAction::Ready;
  std::int8_t reward = 0;
};

// Eligibility traces, sparse: the tiles with a non-zero trace (replacing traces).
class TrapTraces {
 public:
  static constexpr int kCapacity = 1024;
  void clear() { size_ = 0; }
  void decay(double factor);
  void set(std::span<const std::uint32_t> tiles, float value);
  void apply(std::span<float> theta, double step) const;
  int size() const { return size_; }

 private:
  std::array<std::uint32_t, kCapacity> index_{};
  std::array<float, kCapacity> value_{};
  int size_ = 0;
};

class TrapLearner {
 public:
  static constexpr int kMaxEpisodeSteps = 512;  // decisions kept for sharing (25 s of 40 ms steps)

  TrapLearner(const TileCoding& coding, const SarsaParameters& parameters, std::uint64_t seed);

  TrapAction start(const TrapState& s);  // Fig. 4.4 lines 4-11
  TrapAction step(const TrapState& s);   // lines 22-38 with reward 0: the episode goes on
  void finish(double reward);            // lines 40-41: the episode's non-zero reward
  bool inEpisode() const { return inEpisode_; }
  // Learns from another robot's episode (its decisions and actions, ch. 4.5.3); the own episode,
  // if one is running, keeps its traces.
  void replay(std::span<const TrapExperience> episode);

  TrapAction greedy(const TrapState& s) const;
  double q(const TrapState& s, TrapAction a) const;
  // The current episode's decisions (after finish: the finished one, its last reward filled in).
  std::span<const TrapExperience> episode() const { return {log_.data(), static_cast<std::size_t>(logSize_)}; }
  int droppedSteps() const { return dropped_; }  // decisions past kMaxEpisodeSteps, not kept

  std::span<float> weights() { return theta_; }
  std::span<const float> weights() const { return theta_; }
  const TileCoding& coding() const { return coder_.coding(); }
  // Replaces the weights from a file (trap_weights.hpp); on any error throws and keeps the old ones.
  void loadWeights(const std::string& path);
  void saveWeights(const std::string& path) const;

 private:
  using Tiles = std::array<std::uint32_t, kMaxTilings>;
  std::span<const std::uint32_t> tiles(int a) const;
  void observe(const TrapState& s);
  TrapAction choose();
  void begin(TrapAction a, TrapTraces& e);
  void advance(TrapAction a, TrapTraces& e);
  void end(double reward, TrapTraces& e);
  void record(const TrapState& s, TrapAction a);
  double sum(std::span<const std::uint32_t> tiles) const;

  TileCoder coder_;
  SarsaParameters p_;
  Rng rng_;
  std::vector<float> theta_;
  TrapTraces own_, shared_;
  std::array<Tiles, kTrapActionCount> tiles_{};
  std::array<double, kTrapActionCount> q_{};
  TrapAction last_ = TrapAction::Ready;
  double qLast_ = 0.0;
  bool inEpisode_ = false;
  std::array<TrapExperience, kMaxEpisodeSteps> log_{};
  int logSize_ = 0;
  int dropped_ = 0;
};

}  // namespace trot::learning
