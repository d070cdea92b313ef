#include "match_summary.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace trot::tools {
namespace {

const char* teamName(sim::Uniform team) { return team == sim::Uniform::Red ? "red" : "blue"; }

nlohmann::json goalsJson(const sim::Referee& referee) {
  nlohmann::json goals = nlohmann::json::array();
  for (const auto& g : referee.goals())
    goals.push_back({{"team", teamName(g.team)}, {"time_s", g.timeS}, {"player", g.player}, {"own_goal", g.ownGoal}});
  return goals;
}

nlohmann::json penaltiesJson(const sim::Referee& referee) {
  nlohmann::json penalties = nlohmann::json::array();
  for (const auto& p : referee.penalties())
    penalties.push_back({{"team", teamName(p.team)},
                         {"player", p.player},
                         {"penalty", protocol::gc::penaltyName(static_cast<std::uint8_t>(p.penalty))},
                         {"time_s", p.timeS}});
  return penalties;
}

// Self-localisation during play, pooled per team over its in-process robots.
nlohmann::json localizationByTeam(const LocalizationTally& tally, const sim::World& world) {
  std::vector<int> red, blue;
  for (int i = 0; i < world.robotCount(); ++i) (world.robot(i).team == sim::Uniform::Red ? red : blue).push_back(i);
  return {{"red", tally.pooledJson(red)}, {"blue", tally.pooledJson(blue)}};
}

// What the firmware of an in-process robot counted about itself.
void addFirmwareJson(nlohmann::json& robot, firmware::Runtime& runtime, const LocalizationTally& tally, int i) {
  const nlohmann::json stats = runtime.statsJson();
  robot["cognition_cycles"] = runtime.cognitionCycles();
  robot["motion_cycles"] = runtime.motionCycles();
  robot["watchdog_trips"] = runtime.watchdogTrips();
  robot["gamecontroller"] = stats.value("gamecontroller", nlohmann::json::object());
  robot["health"] = stats.value("health", nlohmann::json::object());
  robot["localization"] = tally.robotJson(i);
}

nlohmann::json robotJson(const Match& match, const LocalizationTally& tally, int i) {
  const auto& r = match.world.robot(i);
  const Player& player = match.players[static_cast<std::size_t>(i)];
  int penaltyCount = 0;
  for (const auto& p : match.referee.penalties()) penaltyCount += p.team == r.team && p.player == r.player;
  nlohmann::json robot = {{"team", teamName(r.team)},
                          {"player", r.player},
                          {"external", player.runtime == nullptr},
                          {"distance_m", std::round(r.distanceMm) / 1000.0},
                          {"kicks", r.kicks},
                          {"touches", r.touches},
                          {"penalties", penaltyCount},
                          {"frames_rendered", player.backend->framesRendered()},
                          {"final_pose", {std::round(r.x), std::round(r.y), std::round(r.theta * 1000.0) / 1000.0}}};
  if (player.runtime) addFirmwareJson(robot, *player.runtime, tally, i);
  if (!player.removedReason.empty()) {
    robot["removed"] = {{"team", robot["team"]},
                        {"player", r.player},
                        {"time_s", std::round(player.removedAt * 1000.0) / 1000.0},
                        {"reason", player.removedReason}};
  }
  return robot;
}

// Module durations summed over the robots, as "cognition.<module>" and "motion.<module>".
nlohmann::json moduleStagesJson(const std::vector<Player>& players) {
  nlohmann::json moduleStages = nlohmann::json::object();
  auto addModules = [&](const Pipeline& pipeline, const std::string& loop) {
    for (const auto& s : pipeline.stages()) {
      const std::string key = loop + "." + s.name;
      moduleStages[key] =
          moduleStages.value(key, 0.0) + s.duration.meanUs() * static_cast<double>(s.duration.count()) * 1e-6;
    }
  };
  for (const auto& p : players)
    if (p.runtime) {
      addModules(p.runtime->cognition().pipeline(), "cognition");
      addModules(p.runtime->motionPipeline(), "motion");
    }
  return moduleStages;
}

// The GameController's message budget: what each team sent in ready, set and playing, what was
// left, and whether the team lost its goals for going over.
nlohmann::json messageBudgetJson(const sim::Referee& referee) {
  nlohmann::json out = nlohmann::json::object();
  for (const sim::Uniform team : {sim::Uniform::Red, sim::Uniform::Blue})
    out[teamName(team)] = {{"sent", referee.teamMessages(team)},
                           {"budget_left", referee.messageBudget(team)},
                           {"over_budget", referee.overBudget(team)}};
  return out;
}

}  // namespace

nlohmann::json summaryJson(const Match& match, const MatchLoop& loop, const MatchOptions& o) {
  const sim::Referee& referee = match.referee;
  nlohmann::json robots = nlohmann::json::array();
  nlohmann::json removed = nlohmann::json::array();
  for (int i = 0; i < match.world.robotCount(); ++i) {
    robots.push_back(robotJson(match, loop.localization(), i));
    robots.back()["receptions"] = loop.receptions().robotJson(i);
    if (robots.back().contains("removed")) removed.push_back(robots.back()["removed"]);
  }
  const double simTime = loop.simTime();
  nlohmann::json s = {
      {"seed", o.seed},
      {"minutes", o.minutes},
      {"strategies", {{"red", o.redStrategy}, {"blue", o.blueStrategy}}},
      {"teams",
       {{"red", {{"behaviors", o.redBehaviors}, {"stationary_keeper", o.redStationaryKeeper}}},
        {"blue", {{"behaviors", o.blueBehaviors}, {"stationary_keeper", o.blueStationaryKeeper}}}}},
      {"metrics", loop.metrics()},
      {"score", {{"red", referee.score(sim::Uniform::Red)}, {"blue", referee.score(sim::Uniform::Blue)}}},
      {"goals", goalsJson(referee)},
      {"penalties", penaltiesJson(referee)},
      {"ball_outs", referee.ballOuts()},
      {"sim_time_s", std::round(simTime * 1000.0) / 1000.0},
      {"team_messages_lost", match.network.lost()},
      {"team_messages_delivered", match.network.delivered()},
      {"message_budget", messageBudgetJson(referee)},
      {"whistle", loop.whistleReaction().summary()},
      {"external_robots", o.external},
      {"removed", removed},
      {"failures", o.failures},
      {"gamecontroller_returns", referee.returnsAccepted()},
      {"robots", robots},
      {"localization", localizationByTeam(loop.localization(), match.world)},
      {"receptions",
       {{"red", loop.receptions().teamJson(match.world, sim::Uniform::Red)},
        {"blue", loop.receptions().teamJson(match.world, sim::Uniform::Blue)}}},
      // Wall-clock: the one field that differs between runs of the same seed.
      {"realtime_factor", std::round(simTime / loop.wallS() * 100.0) / 100.0}};
  if (loop.trapAttempts())
    s["trap_attempts"] = {{"red", loop.trapAttempts()->teamJson(match.world, sim::Uniform::Red)},
                          {"blue", loop.trapAttempts()->teamJson(match.world, sim::Uniform::Blue)}};
  return s;
}

// Robot stages in thread-seconds summed over the robots (with --threads > 1 their sum exceeds
// robots_wall, the wall-clock time of the per-robot phase); cognition and motion per module
// from the firmware's own stage timers.
namespace {
// Wall time of the robots' parts over all steps, and on the frame steps sampled with the
// thread CPU clock their wall and CPU time: where the two differ, a thread waited for a core.
nlohmann::json robotPartsJson(const RobotStepper& stepper) {
  using P = RobotStepper::Part;
  std::array<double, P::kParts> wall{}, sampledWall{}, sampledCpu{};
  for (const auto& t : stepper.times())
    for (std::size_t p = 0; p < P::kParts; ++p) {
      wall[p] += t.wallS[p];
      sampledWall[p] += t.sampledWallS[p];
      sampledCpu[p] += t.sampledCpuS[p];
    }
  const std::array<const char*, P::kParts> names{"sim_step_and_render", "firmware_motion", "firmware_cognition"};
  nlohmann::json sampled = {{"frame_steps", stepper.sampledSteps()}, {"of_frame_steps", stepper.frameSteps()}};
  for (std::size_t p = 0; p < P::kParts; ++p)
    sampled[names[p]] = {{"wall_s", sampledWall[p]}, {"thread_cpu_s", sampledCpu[p]}};
  return {{"wall", {{names[0], wall[0]}, {names[1], wall[1]}, {names[2], wall[2]}}}, {"cpu_sampled", sampled}};
}
}  // namespace

nlohmann::json timingJson(const Match& match, const MatchLoop& loop) {
  double renderS = 0.0;
  std::uint64_t frames = 0, reuses = 0;
  for (const auto& p : match.players) {
    renderS += static_cast<double>(p.backend->renderCostNs()) * 1e-9;
    frames += p.backend->framesRendered();
    reuses += p.backend->groundReuses();
  }
  const nlohmann::json parts = robotPartsJson(loop.stepper());
  const StageClock& stages = loop.stages();
  const double wall = loop.wallS();
  const double simTime = loop.simTime();
  return {{"wall_s", wall},
          {"sim_s", simTime},
          {"realtime_factor", simTime / wall},
          {"threads", loop.stepper().threads()},
          {"robots_wall_s", loop.stepper().wallS()},
          {"robots_frame_steps_wall_s", loop.stepper().frameWallS()},
          {"between_frames",
           {{"steps", loop.stepper().betweenSteps()},
            {"on_the_pool", loop.stepper().sharedBetweenSteps()},
            {"probes", loop.stepper().betweenFrames().probes()},
            {"pool_faster", loop.stepper().betweenFrames().sharedWins()}}},
          {"frames_rendered", frames},
          {"frames_reusing_still_ground", reuses},
          {"module_stages_s", moduleStagesJson(match.players)},
          {"robot_parts_sampled_s", parts["cpu_sampled"]},
          {"stages_s",
           {{"sim_step_and_render", parts["wall"]["sim_step_and_render"]},
            {"of_which_render", renderS},
            {"firmware_motion", parts["wall"]["firmware_motion"]},
            {"firmware_cognition", parts["wall"]["firmware_cognition"]},
            {"physics", stages.physicsS},
            {"bridge_wait", stages.bridgeS},
            {"referee", stages.refereeS}}}};
}

}  // namespace trot::tools
