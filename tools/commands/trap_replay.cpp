#include "trap_replay.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "csv_table.hpp"

namespace trot::tools::trap {
namespace {

// The reward of an attempt by its cause (0: no reward, not an episode).
int rewardOf(const std::string& cause, bool trapped) {
  if (cause == "caught") return 1;
  if (trapped || cause == "too_late") return -1;
  return 0;
}

}  // namespace

std::vector<Episode> replayEpisodes(const std::string& folder, bool counterfactual) {
  const std::filesystem::path dir(folder);
  const CsvTable a = readCsvTable((dir / "trap_attempts.csv").string());
  const CsvTable d = readCsvTable((dir / "trap_decisions.csv").string());
  const int cause = a.column("cause"), trapS = a.column("trap_s"), reachS = a.column("reach_s");
  const int attempt = d.column("attempt"), x = d.column("x_mm"), dx = d.column("dx_mm"), seen = d.column("seen"),
            trap = d.column("trap"), timeS = d.column("time_s");
  std::vector<Episode> byAttempt(a.rows.size());
  std::vector<Episode> out;
  for (std::size_t r = 0; r < d.rows.size(); ++r) {
    const double i = d.number(r, attempt);
    if (i < 0 || i >= static_cast<double>(byAttempt.size()))
      throw std::runtime_error(d.path + ":" + std::to_string(r + 2) + ": attempt " + d.text(r, attempt) +
                               " is not in trap_attempts.csv");
    Episode& e = byAttempt[static_cast<std::size_t>(i)];
    if (d.text(r, seen) != "1" || (!e.empty() && e.back().action == learning::TrapAction::Trap)) continue;
    learning::TrapExperience step;
    step.state[0] = static_cast<float>(std::clamp(d.number(r, x), 0.0, 2000.0));
    step.state[1] = static_cast<float>(std::clamp(d.number(r, dx), -200.0, 200.0));
    step.action = d.text(r, trap) == "1" ? learning::TrapAction::Trap : learning::TrapAction::Ready;
    e.push_back(step);
    if (!counterfactual || step.action == learning::TrapAction::Trap) continue;
    const double reach = a.number(static_cast<std::size_t>(i), reachS), at = d.number(r, timeS);
    learning::TrapExperience alt = step;
    alt.action = learning::TrapAction::Trap;
    const bool held = reach >= at + kCounterfactualEarlyS && reach <= at + evaluation::TrapAttemptLog::kContactEndS;
    alt.reward = static_cast<std::int8_t>(held ? 1 : -1);
    out.push_back({alt});
  }
  for (std::size_t i = 0; i < byAttempt.size(); ++i) {
    Episode& e = byAttempt[i];
    const int reward = rewardOf(a.text(i, cause), a.number(i, trapS) >= 0.0);
    if (e.empty() || reward == 0) continue;
    e.back().reward = static_cast<std::int8_t>(reward);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace trot::tools::trap
