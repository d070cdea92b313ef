#include "trot/behaviors/trap_learner.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "trot/behaviors/trap_weights.hpp"

namespace trot::learning {
namespace {
constexpr std::uint64_t kLearnerStream = 0x54524150;  // "TRAP"

std::array<float, kMaxStateDims> toFloat(const TrapState& s) {
  return {static_cast<float>(s[0]), static_cast<float>(s[1]), static_cast<float>(s[2])};
}
TrapState toState(const std::array<float, kMaxStateDims>& s) { return {s[0], s[1], s[2]}; }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("sarsa parameters: " + what);
}
}  // namespace

const char* trapActionName(TrapAction a) { return a == TrapAction::Trap ? "trap" : "ready"; }

void checkSarsaParameters(const SarsaParameters& p) {
  require(p.alpha > 0.0 && p.alpha <= 1.0, "alpha " + std::to_string(p.alpha) + " is not in (0, 1]");
  require(p.epsilon >= 0.0 && p.epsilon <= 1.0, "epsilon " + std::to_string(p.epsilon) + " is not in [0, 1]");
  require(p.lambda >= 0.0 && p.lambda <= 1.0, "lambda " + std::to_string(p.lambda) + " is not in [0, 1]");
  require(p.gamma >= 0.0 && p.gamma <= 1.0, "gamma " + std::to_string(p.gamma) + " is not in [0, 1]");
}

TrapLearner::TrapLearner(const TileCoding& coding, const SarsaParameters& parameters, std::uint64_t seed)
    : coder_(coding), p_(parameters), rng_(Rng::stream(seed, kLearnerStream)), theta_(coding.memory, 0.0F) {
  checkSarsaParameters(p_);
}

std::span<const std::uint32_t> TrapLearner::tiles(int a) const {
  return {tiles_[static_cast<std::size_t>(a)].data(), static_cast<std::size_t>(coder_.coding().tilings)};
}

double TrapLearner::sum(std::span<const std::uint32_t> tiles) const {
  double q = 0.0;
  for (const std::uint32_t i : tiles) q += theta_[i];
  return q;
}

// F_a and Q_a for every action (lines 5-8 and 24-27).
void TrapLearner::observe(const TrapState& s) {
  for (int a = 0; a < kTrapActionCount; ++a) {
    coder_.activeTiles(s, static_cast<TrapAction>(a), tiles_[static_cast<std::size_t>(a)]);
    q_[static_cast<std::size_t>(a)] = sum(tiles(a));
  }
}

// Epsilon-greedy; a tie goes to ready, so an untrained robot waits rather than traps.
TrapAction TrapLearner::choose() {
  if (p_.epsilon > 0.0 && rng_.chance(p_.epsilon)) return static_cast<TrapAction>(rng_.below(kTrapActionCount));
  return q_[1] > q_[0] ? TrapAction::Trap : TrapAction::Ready;
}

void TrapLearner::begin(TrapAction a, TrapTraces& e) {
  last_ = a;
  qLast_ = q_[static_cast<std::size_t>(a)];
  e.clear();
  e.set(tiles(static_cast<int>(a)), 1.0F);  // lines 10-11
}

// Lines 22-38 for reward 0: delta = gamma Q(s', a') - Q(s, a), the weights, the traces.
void TrapLearner::advance(TrapAction a, TrapTraces& e) {
  const double delta = p_.gamma * q_[static_cast<std::size_t>(a)] - qLast_;
  e.apply(theta_, p_.alpha / coder_.coding().tilings * delta);
  last_ = a;
  qLast_ = sum(tiles(static_cast<int>(a)));
  e.decay(p_.gamma * p_.lambda);
  for (int other = 0; other < kTrapActionCount; ++other)
    if (other != static_cast<int>(a)) e.set(tiles(other), 0.0F);
  e.set(tiles(static_cast<int>(a)), 1.0F);
}

// Lines 40-41.
void TrapLearner::end(double reward, TrapTraces& e) {
  e.apply(theta_, p_.alpha / coder_.coding().tilings * (reward - qLast_));
  e.clear();
}

void TrapLearner::record(const TrapState& s, TrapAction a) {
  if (logSize_ == kMaxEpisodeSteps) {
    ++dropped_;
    return;
  }
  log_[static_cast<std::size_t>(logSize_++)] = TrapExperience{toFloat(s), a, 0};
}

TrapAction TrapLearner::start(const TrapState& s) {
  observe(s);
  const TrapAction a = choose();
  begin(a, own_);
  inEpisode_ = true;
  logSize_ = 0;
  dropped_ = 0;
  record(s, a);
  return a;
}

TrapAction TrapLearner::step(const TrapState& s) {
  if (!inEpisode_) return start(s);
  observe(s);
  const TrapAction a = choose();
  advance(a, own_);
  record(s, a);
  return a;
}

void TrapLearner::finish(double reward) {
  if (!inEpisode_) return;
  end(reward, own_);
  inEpisode_ = false;
  if (logSize_ > 0)
    log_[static_cast<std::size_t>(logSize_ - 1)].reward = static_cast<std::int8_t>(std::clamp(reward, -1.0, 1.0));
}

void TrapLearner::replay(std::span<const TrapExperience> episode) {
  if (episode.empty()) return;
  // The own episode's Q(s, a) and F_a survive the replay: it may be in the middle of one.
  const auto savedTiles = tiles_;
  const auto savedQ = q_;
  const TrapAction savedLast = last_;
  const double savedQLast = qLast_;
  observe(toState(episode.front().state));
  begin(episode.front().action, shared_);
  for (std::size_t i = 1; i < episode.size(); ++i) {
    observe(toState(episode[i].state));
    advance(episode[i].action, shared_);
  }
  end(episode.back().reward, shared_);
  tiles_ = savedTiles;
  last_ = savedLast;
  q_ = savedQ;
  qLast_ = inEpisode_ ? sum(tiles(static_cast<int>(last_))) : savedQLast;
}

TrapAction TrapLearner::greedy(const TrapState& s) const {
  return q(s, TrapAction::Trap) > q(s, TrapAction::Ready) ? TrapAction::Trap : TrapAction::Ready;
}

double TrapLearner::q(const TrapState& s, TrapAction a) const {
  Tiles t{};
  coder_.activeTiles(s, a, t);
  return sum({t.data(), static_cast<std::size_t>(coder_.coding().tilings)});
}

void TrapLearner::loadWeights(const std::string& path) { loadTrapWeights(path, coder_.coding(), theta_); }
void TrapLearner::saveWeights(const std::string& path) const { saveTrapWeights(path, coder_.coding(), theta_); }

}  // namespace trot::learning
