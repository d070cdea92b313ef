// `trot experiment trap-replay`: trains the trap learner on the receive skill's episodes in the
// match world (trap_replay.hpp; from `trot drill pass` or `trot match`), replaying them as the
// paper's shared experience (ch. 4.5.3) for some epochs, and saves the weights file the firmware
// loads through behavior.trap.weights.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "trap_replay.hpp"
#include "trot/util/rng.hpp"

namespace {
using namespace trot;

struct Options {
  std::vector<std::string> folders;
  std::string loadWeights, saveWeights;
  learning::SarsaParameters sarsa;
  learning::TileCoding coding;
  int epochs = 5;
  bool counterfactual = false;
  std::uint64_t seed = 1;
};

void run(const Options& o) {
  std::vector<tools::trap::Episode> episodes;
  for (const auto& f : o.folders) {
    auto e = tools::trap::replayEpisodes(f, o.counterfactual);
    episodes.insert(episodes.end(), std::make_move_iterator(e.begin()), std::make_move_iterator(e.end()));
  }
  if (episodes.empty()) throw std::runtime_error("no episode with a reward in the folders given");
  learning::TrapLearner learner(o.coding, o.sarsa, o.seed);
  if (!o.loadWeights.empty()) learner.loadWeights(o.loadWeights);
  Rng rng(o.seed);
  std::vector<std::size_t> order(episodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
    for (std::size_t i : order) learner.replay(episodes[i]);
  }
  learner.saveWeights(o.saveWeights);
  int held = 0;
  for (const auto& e : episodes) held += e.back().reward > 0 ? 1 : 0;
  std::cout << nlohmann::json{{"episodes", episodes.size()},
                              {"held", held},
                              {"epochs", o.epochs},
                              {"weights", o.saveWeights}}
                   .dump()
            << "\n";
}

void setup(CLI::App& root) {
  auto o = std::make_shared<Options>();
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd = group.add_subcommand("trap-replay",
                                   "train the trap learner on the receive skill's episodes of drills "
                                   "or matches and save its weights");
  cmd->add_option("--attempts", o->folders, "a folder with trap_attempts.csv and trap_decisions.csv (repeatable)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--load-weights", o->loadWeights, "start from this weights file (default: zero weights)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--save-weights", o->saveWeights, "the weights file to write")->required();
  cmd->add_option("--epochs", o->epochs, "passes over the episodes")->check(CLI::Range(1, 1000));
  cmd->add_option("--memory", o->coding.memory,
                  "hashed tiles (weights); the firmware loads the file with the same behavior.trap.memory")
      ->check(CLI::Range(16, 1 << 24));
  cmd->add_option("--alpha", o->sarsa.alpha, "Sarsa step size")->check(CLI::Range(0.001, 1.0));
  cmd->add_flag("--counterfactual", o->counterfactual,
                "also a trap in every state before the real one, its outcome from the simulator's hold window");
  cmd->add_option("--seed", o->seed, "seed of the episodes' order");
  cmd->callback(trot::tools::reportingErrors("trot experiment trap-replay", [o] { run(*o); }));
}

}  // namespace

TROT_COMMAND("experiment-trap-replay", setup);
