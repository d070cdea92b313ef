// The trap learner (Jolly Pochie ch. 4.4): the tile coder's hashing, the active tiles of a state
// and the number of tiles; one Sarsa update against a hand-computed one; the weights file's round
// trip and its refusal of bad files.
#include "trot/behaviors/trap_learner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "trot/behaviors/trap_weights.hpp"
#include "trot/framework/parameters.hpp"
#include "trot/util/rng.hpp"

namespace trot::learning {
namespace {

using Tiles = std::vector<std::uint32_t>;

Tiles tilesOf(const TileCoder& coder, TrapState s, TrapAction a) {
  Tiles t(static_cast<std::size_t>(coder.coding().tilings));
  coder.activeTiles(s, a, t);
  return t;
}

int shared(const Tiles& a, const Tiles& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] == b[i] ? 1 : 0;
  return n;
}

TileCoding unhashed() {  // a table so large that collisions are (practically) absent
  TileCoding c;
  c.memory = 1U << 30;
  return c;
}

TEST(TileCoder, PaperCodingHasAbout5000HashedTilesOver909PerTiling) {
  const TileCoder coder{TileCoding{}};
  EXPECT_EQ(coder.coding().tilings, 32);
  EXPECT_EQ(coder.tilesPerTiling(), 101U * 9U);  // 2000/20 + 1 by 400/50 + 1
  EXPECT_EQ(coder.coding().memory, 5000U);
}

TEST(TileCoder, HashingIsDeterministicInRangeAndFillsTheTableLikeRandomBins) {
  const TileCoder coder{TileCoding{}};
  std::set<std::uint32_t> used;
  int visits = 0;
  // One state per tile of the first tiling (tile centres), both actions: 909 x 32 x 2 tiles.
  for (int ix = 0; ix <= 100; ++ix)
    for (int id = 0; id <= 8; ++id)
      for (const TrapAction a : {TrapAction::Ready, TrapAction::Trap}) {
        const TrapState s{ix * 20.0 + 0.3, -200.0 + id * 50.0 + 0.3, 0.0};
        const Tiles t = tilesOf(coder, s, a);
        EXPECT_EQ(t, tilesOf(coder, s, a));
        for (const std::uint32_t i : t) {
          ASSERT_LT(i, 5000U);
          used.insert(i);
          ++visits;
        }
      }
  // n balls into m bins leave m (1 - (1 - 1/m)^n) bins used; the hash must come close to that.
  const double expected = 5000.0 * (1.0 - std::pow(1.0 - 1.0 / 5000.0, visits));
  EXPECT_NEAR(static_cast<double>(used.size()), expected, 0.01 * expected);
}

TEST(TileCoder, TheActionAndTheTilingChangeTheIndex) {
  const TileCoder coder{unhashed()};
  const TrapState s{400.0, -60.0, 0.0};
  const Tiles ready = tilesOf(coder, s, TrapAction::Ready), trap = tilesOf(coder, s, TrapAction::Trap);
  EXPECT_EQ(shared(ready, trap), 0);
  EXPECT_EQ(std::set<std::uint32_t>(ready.begin(), ready.end()).size(), ready.size());
}

TEST(TileCoder, ActiveTilesFollowTheTilingsOffsets) {
  const TileCoder coder{unhashed()};
  const TrapState s{0.02, -199.9, 0.0};  // just past a tile corner of the first tiling
  const Tiles base = tilesOf(coder, s, TrapAction::Trap);
  // Within a tile of every tiling: the same tiles.
  EXPECT_EQ(shared(base, tilesOf(coder, {0.3, -199.5, 0.0}, TrapAction::Trap)), 32);
  // Half a tile on in x: tilings 16-31 (offset >= 1/2 tile) cross into their next tile.
  EXPECT_EQ(shared(base, tilesOf(coder, {10.02, -199.9, 0.0}, TrapAction::Trap)), 16);
  // One whole tile on in x or in dx: no tile in common.
  EXPECT_EQ(shared(base, tilesOf(coder, {20.02, -199.9, 0.0}, TrapAction::Trap)), 0);
  EXPECT_EQ(shared(base, tilesOf(coder, {0.02, -149.9, 0.0}, TrapAction::Trap)), 0);
  // Outside the range a state is clamped to its edge.
  EXPECT_EQ(tilesOf(coder, {2600.0, 900.0, 0.0}, TrapAction::Ready),
            tilesOf(coder, {2000.0, 200.0, 0.0}, TrapAction::Ready));
}

TEST(TileCoder, RefusesABadCoding) {
  TileCoding c;
  c.tilings = 0;
  EXPECT_THROW(TileCoder{c}, std::invalid_argument);
  c = TileCoding{};
  c.width[1] = 0.0;
  EXPECT_THROW(TileCoder{c}, std::invalid_argument);
}

// Two tilings of one dimension, no exploration, alpha 0.5, gamma 1, lambda 0.
struct HandCase {
  TileCoding coding = [] {
    TileCoding c;
    c.tilings = 2;
    c.dims = 1;
    c.memory = 1U << 16;
    return c;
  }();
  SarsaParameters params{0.5, 0.0, 0.0, 1.0};
  TileCoder coder{coding};
  TrapState s0{100.0, 0.0, 0.0}, s1{700.0, 0.0, 0.0};
  Tiles f0r = tilesOf(coder, s0, TrapAction::Ready), f0t = tilesOf(coder, s0, TrapAction::Trap);
  Tiles f1r = tilesOf(coder, s1, TrapAction::Ready), f1t = tilesOf(coder, s1, TrapAction::Trap);

  void preset(TrapLearner& l) const {
    auto w = l.weights();
    for (const auto i : f0r) w[i] = 0.1F;  // Q(s0, ready) = 0.2 > Q(s0, trap) = 0
    for (const auto i : f1r) w[i] = 0.3F;  // Q(s1, ready) = 0.6
    for (const auto i : f1t) w[i] = 0.4F;  // Q(s1, trap) = 0.8: chosen
  }
};

TEST(TrapLearner, OneSarsaStepAndTheTerminalUpdateMatchTheHandComputedOnes) {
  HandCase h;
  std::set<std::uint32_t> all;
  for (const Tiles* t : {&h.f0r, &h.f0t, &h.f1r, &h.f1t}) all.insert(t->begin(), t->end());
  ASSERT_EQ(all.size(), 8U);  // no collisions, so the hand computation holds
  TrapLearner l(h.coding, h.params, 1);
  h.preset(l);
  EXPECT_EQ(l.start(h.s0), TrapAction::Ready);
  EXPECT_EQ(l.step(h.s1), TrapAction::Trap);
  // delta = r + gamma Q(s1, trap) - Q(s0, ready) = 0 + 0.8 - 0.2 = 0.6; each of the 2 tiles moves
  // by alpha / 2 * delta = 0.15.
  for (const auto i : h.f0r) EXPECT_NEAR(l.weights()[i], 0.25F, 1e-6);
  for (const auto i : h.f1t) EXPECT_NEAR(l.weights()[i], 0.4F, 1e-6);
  EXPECT_NEAR(l.q(h.s0, TrapAction::Ready), 0.5, 1e-6);
  l.finish(1.0);
  // delta = 1 - Q(s1, trap) = 0.2: 0.05 per tile; lambda 0 left no trace on s0's tiles.
  for (const auto i : h.f1t) EXPECT_NEAR(l.weights()[i], 0.45F, 1e-6);
  for (const auto i : h.f0r) EXPECT_NEAR(l.weights()[i], 0.25F, 1e-6);
  for (const auto i : h.f1r) EXPECT_NEAR(l.weights()[i], 0.3F, 1e-6);
  for (const auto i : h.f0t) EXPECT_EQ(l.weights()[i], 0.0F);
  ASSERT_EQ(l.episode().size(), 2U);
  EXPECT_EQ(l.episode()[1].action, TrapAction::Trap);
  EXPECT_EQ(l.episode()[1].reward, 1);
}

TEST(TrapLearner, LambdaKeepsADecayedTraceOnEarlierTiles) {
  HandCase h;
  h.params.lambda = 0.5;
  TrapLearner l(h.coding, h.params, 1);
  h.preset(l);
  l.start(h.s0);
  l.step(h.s1);
  l.finish(1.0);
  // The terminal delta 0.2 also reaches s0's tiles with trace gamma lambda = 0.5: 0.025 more.
  for (const auto i : h.f0r) EXPECT_NEAR(l.weights()[i], 0.275F, 1e-6);
}

TEST(TrapLearner, ReplayingAPartnersEpisodeLearnsWhatThePartnerLearned) {
  HandCase h;
  TrapLearner own(h.coding, h.params, 1), partner(h.coding, h.params, 2);
  h.preset(own);
  h.preset(partner);
  own.start(h.s0);
  own.step(h.s1);
  own.finish(1.0);
  partner.replay(own.episode());
  for (std::size_t i = 0; i < own.weights().size(); ++i) ASSERT_EQ(own.weights()[i], partner.weights()[i]) << i;
}

TEST(TrapLearner, LearnsToTrapOnlyNearTheRobotOnAToyRail) {
  // Reward +1 for a trap with the ball within 150-300 mm, -1 for any other trap or for a ball that
  // reaches 100 mm; balls come in at 40-120 mm per step from 1500 mm.
  TrapLearner l(TileCoding{}, SarsaParameters{}, 7);
  Rng rng(3);
  int late = 0;
  for (int episode = 0; episode < 1500; ++episode) {
    const double dx = -rng.uniform(40.0, 120.0);
    double x = 1500.0;
    TrapAction a = l.start({x, dx, 0.0});
    while (true) {
      if (a == TrapAction::Trap) {
        const bool held = x >= 150.0 && x <= 300.0;
        if (episode >= 1300) late += held ? 1 : 0;
        l.finish(held ? 1.0 : -1.0);
        break;
      }
      x += dx;
      if (x < 100.0) {
        l.finish(-1.0);
        break;
      }
      a = l.step({x, dx, 0.0});
    }
  }
  EXPECT_GT(late, 170);  // of the last 200 episodes
}

class WeightsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("trap_weights_" + std::to_string(::getpid()) + ".txt")).string();
    Rng rng(11);
    for (auto& w : learner_.weights()) w = static_cast<float>(rng.normal(0.0, 0.3));
    learner_.weights()[7] = 1e-44F;  // a subnormal weight must come back exactly too
    learner_.saveWeights(path_);
  }
  void TearDown() override { std::filesystem::remove(path_); }

  std::vector<std::string> lines() const {
    std::ifstream in(path_);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  void write(const std::vector<std::string>& ls) const {
    std::ofstream out(path_);
    for (const auto& l : ls) out << l << '\n';
  }
  // Loading must fail with a message naming `where`, and leave the weights as they were.
  void expectRefused(const std::string& where) {
    TrapLearner other(TileCoding{}, SarsaParameters{}, 2);
    other.weights()[3] = 0.5F;
    try {
      other.loadWeights(path_);
      FAIL() << "loaded a bad file";
    } catch (const WeightsError& e) {
      EXPECT_NE(std::string(e.what()).find(path_ + where), std::string::npos) << e.what();
    }
    EXPECT_EQ(other.weights()[3], 0.5F);
    EXPECT_EQ(other.weights()[4], 0.0F);
  }

  std::string path_;
  TrapLearner learner_{TileCoding{}, SarsaParameters{}, 1};
};

TEST_F(WeightsFile, RoundTripIsExact) {
  TrapLearner other(TileCoding{}, SarsaParameters{}, 2);
  other.loadWeights(path_);
  for (std::size_t i = 0; i < other.weights().size(); ++i) ASSERT_EQ(other.weights()[i], learner_.weights()[i]) << i;
}

TEST_F(WeightsFile, RefusesAnotherVersion) {
  auto ls = lines();
  ls[0] = "trot-trap-weights 2";
  write(ls);
  expectRefused(":1: version 2");
}

TEST_F(WeightsFile, RefusesAnotherTileCoding) {
  auto ls = lines();
  ls[1] = "tilings 16";
  write(ls);
  expectRefused(":2: tilings is 16");
  ls = lines();
  ls[1] = "tilings 32";
  ls[5] = "width 20 40";
  write(ls);
  expectRefused(":6: width[1] is 40");
}

TEST_F(WeightsFile, RefusesAnEditedWeightByItsChecksum) {
  auto ls = lines();
  ls[9 + 100] = "0.125";
  write(ls);
  expectRefused(":" + std::to_string(ls.size()) + ": checksum");
}

TEST_F(WeightsFile, RefusesATruncatedFileAndAGarbledWeight) {
  auto ls = lines();
  ls.resize(ls.size() - 10);
  write(ls);
  expectRefused(":" + std::to_string(ls.size()) + ": the file ends where weight 4990 of 5000");
  ls = lines();
  ls[9 + 20] = "nan";
  write(ls);
  expectRefused(":30: weight 20: not a finite number");
}

TEST_F(WeightsFile, RefusesAMissingFile) {
  std::filesystem::remove(path_);
  expectRefused(": cannot open");
}

TEST(ShippedTrapWeights, LoadAndTrapOnlyAnApproachingBallNearTheChest) {
  TrapLearner l(TileCoding{}, SarsaParameters{}, 1);
  ASSERT_NO_THROW(l.loadWeights(defaultTrapWeightsPath()));
  EXPECT_EQ(l.greedy({80.0, -50.0, 0.0}), TrapAction::Trap);
  EXPECT_EQ(l.greedy({1200.0, -45.0, 0.0}), TrapAction::Ready);  // far away
  EXPECT_EQ(l.greedy({75.0, 50.0, 0.0}), TrapAction::Ready);     // rolling away (just kicked)
}

// data/trap/match.weights, trained on the passing drill's episodes in the match simulator: for a
// ball rolling at 0.5-1.5 m/s (20-60 mm a step) it traps one due at the trap's reach (x 80 mm)
// in about 0.1-0.2 s, and traps a ball still more than 0.6 s away in fewer states than the
// rail's weights (trained at 300-800 mm only), which is what lost it the balls in matches.
struct PolicyCounts {
  int early = 0, states = 0, due = 0, dueTrapped = 0;
};

PolicyCounts policyCounts(const std::string& weights) {
  TrapLearner l(TileCoding{}, SarsaParameters{}, 1);
  l.loadWeights(weights);
  PolicyCounts c;
  for (double dx = -60.0; dx <= -20.0; dx += 5.0) {
    const double perS = -dx / 0.04;
    for (double x = 80.0 + 0.6 * perS; x <= 2000.0; x += 20.0, ++c.states)
      c.early += l.greedy({x, dx, 0.0}) == TrapAction::Trap ? 1 : 0;
    for (double x = 80.0 + 0.1 * perS; x <= 80.0 + 0.2 * perS; x += 5.0, ++c.due)
      c.dueTrapped += l.greedy({x, dx, 0.0}) == TrapAction::Trap ? 1 : 0;
  }
  return c;
}

TEST(MatchTrapWeights, LoadTrapABallDueSoonAndFewerFarOnesThanTheRails) {
  PolicyCounts match, rail;
  ASSERT_NO_THROW(match = policyCounts(param::dataFileOr("", "trap/match.weights")));
  ASSERT_NO_THROW(rail = policyCounts(defaultTrapWeightsPath()));
  std::printf("far states trapped: match %d, rail %d of %d; due: match %d, rail %d of %d\n", match.early, rail.early,
              match.states, match.dueTrapped, rail.dueTrapped, match.due);
  EXPECT_GT(match.dueTrapped, match.due / 2);
  EXPECT_LT(match.early, rail.early);
  EXPECT_LT(match.early, match.states / 10);
}

}  // namespace
}  // namespace trot::learning
