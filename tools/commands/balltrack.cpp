// trot balltrack: runs one of the ball trackers of Jolly Pochie's section 3.3 over an observation
// file (frame,x,y; empty x,y = not seen) and writes frame,x,y,vx,vy.
#include <fstream>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "trot/experiments/ball_csv.hpp"
#include "trot/worldmodel/ball_tracker.hpp"

namespace {
struct Options {
  std::string method = "two-sets";
  int samples = 500;
  std::uint64_t seed = 1;
  std::string input;
  std::string output;
};

void setup(CLI::App& root) {
  auto options = std::make_shared<Options>();
  auto* cmd =
      root.add_subcommand("balltrack", "track a ball from observations (CSV frame,x,y) and write frame,x,y,vx,vy");
  cmd->add_option("--method", options->method, "two-sets|two-sets-literal|pos|pos-vel|kalman")
      ->check(CLI::IsMember({"two-sets", "two-sets-literal", "pos", "pos-vel", "kalman"}));
  cmd->add_option("--samples", options->samples, "samples per set (Monte-Carlo methods)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", options->seed, "random seed");
  cmd->add_option("-o,--output", options->output, "output CSV (default: standard output)");
  cmd->add_option("IN.csv", options->input, "observations, frame,x,y in mm in the robot frame")->required();
  cmd->callback(trot::tools::reportingErrors("trot balltrack", [options] {
    const auto rows = trot::worldmodel::readBallCsv(options->input);
    trot::worldmodel::BallTrackerParams params;
    params.samples = options->samples;
    auto tracker =
        trot::worldmodel::makeBallTracker(*trot::worldmodel::parseBallMethod(options->method), params, options->seed);
    std::ofstream file;
    if (!options->output.empty()) {
      file.open(options->output);
      if (!file) throw std::runtime_error(options->output + ": cannot write");
    }
    std::ostream& out = options->output.empty() ? std::cout : file;
    trot::worldmodel::writeBallEstimateHeader(out);
    for (const auto& row : rows) {
      const auto& estimate = tracker->update(row.position ? &*row.position : nullptr, row.frame);
      trot::worldmodel::writeBallEstimate(out, row.frame, estimate);
    }
    trot::tools::exitCode() = 0;
  }));
}
}  // namespace

TROT_COMMAND("balltrack", setup);
