#pragma once
// Running series of matches, shared by `trot series` and the experiments: the engine the matches
// run on (a process pool here, or one Slurm job array), a series planned as one `trot match` task
// per match, several series run as one batch, and the outputs of a series (series.json,
// series.md, the plots, the command).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "trot/evaluation/series_summary.hpp"
#include "trot/series/engine.hpp"

namespace trot::tools {

struct EngineChoice {
  std::string engine = "local";  // local | slurm
  int jobs = 1;                  // local: matches at a time
  std::string partition;         // slurm: empty for the cluster's default (or TROT_SLURM_PARTITION)
  std::string account;
  std::string shared;  // slurm: a folder every node mounts; empty: OUT/slurm
  std::vector<std::string> slurmArgs;
};

// --engine, --jobs, --partition, --account, --shared, --slurm-arg on `cmd`.
void addEngineOptions(CLI::App& cmd, EngineChoice& choice);
std::unique_ptr<series::Engine> makeEngine(const EngineChoice& choice, const std::filesystem::path& out);

struct SeriesPlan {
  evaluation::SeriesSetup setup;
  std::filesystem::path out;
  std::vector<series::Task> tasks;  // match i in out/matches/NNN
};

// Resolves the teams (a revision is extracted once, into out/teams) and lays out the matches.
// `threads`: each match's --threads.
SeriesPlan planSeries(evaluation::SeriesSetup setup, const std::filesystem::path& out, int threads);

// Runs every plan's matches as one batch on `engine`, with a progress bar on stderr. Returns the
// results in the plans' order, each plan's in its matches' order.
std::vector<std::vector<series::TaskResult>> runPlans(const std::vector<const SeriesPlan*>& plans,
                                                      series::Engine& engine);

// Reads the matches' summaries and writes series.json, series.md, ball_position.png, goals.png
// and command.txt into plan.out; returns the series.json content.
nlohmann::json finishSeries(const SeriesPlan& plan, const std::vector<series::TaskResult>& results,
                            const std::string& command);

// Writes run.json (engine, wall time, attempts: what differs from run to run) into `dir`.
void writeRunJson(const std::filesystem::path& dir, const EngineChoice& choice, double wallSeconds,
                  const std::vector<std::vector<series::TaskResult>>& results);

// Words as one shell command line, quoted where needed.
std::string commandLine(const std::vector<std::string>& words);
// This program, for the tasks to run.
std::string selfPath();

}  // namespace trot::tools
