#include "trot/view/replay_source.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "trot/protocol/gamecontroller.hpp"
#include "trot/view/camera_frame.hpp"
#include "trot/view/view_json.hpp"

namespace trot::view {
namespace {
using nlohmann::json;

constexpr double kFastestReplay = 16.0;  // "as fast as possible" when there is nothing to compute
constexpr int kPlaying = static_cast<int>(protocol::gc::State::Playing);
constexpr double kCameraMaxAgeS = 2.0;  // matches log an image every 25th cycle (1 s)

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

double number(const std::string& cell, const std::string& where) {
  try {
    std::size_t used = 0;
    const double v = std::stod(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(where + ": '" + cell + "' is not a number");
}

std::ifstream openOrThrow(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + " (is it a `trot match` output folder?)");
  return in;
}

// The column of `name` in a CSV header, or throws.
std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::string& path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error(path + ":1: no column " + name);
  return static_cast<std::size_t>(it - header.begin());
}

}  // namespace

ReplaySource::ReplaySource(const std::string& folder, const FieldModel& field) {
  readSummary(folder + "/summary.json");
  readTrack(folder + "/track.csv");
  readBeliefs(folder + "/localization.csv");
  countPlayingTime();
  readLogs(folder);
  info_["mode"] = "replay";
  info_["field"] = fieldJson(field);
  info_["duration_s"] = duration();
  info_["folder"] = folder;
}

void ReplaySource::readSummary(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  json summary;
  try {
    summary = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  for (const json& r : summary.value("robots", json::array()))
    robots_.emplace_back(r.value("team", "red") == "red", r.value("player", 0));
  for (const json& g : summary.value("goals", json::array()))
    goals_.emplace_back(g.value("time_s", 0.0), g.value("team", "red") == "red");
  const json strategies = summary.value("strategies", json::object());
  std::ostringstream title;
  title << "replay: red " << strategies.value("red", "?") << " " << summary["score"].value("red", 0) << " : "
        << summary["score"].value("blue", 0) << " blue " << strategies.value("blue", "?") << "  |  seed "
        << summary.value("seed", 0) << "  |  " << summary.value("minutes", 0.0) << " min";
  info_["title"] = title.str();
  info_["seed"] = summary.value("seed", 0);
  info_["minutes"] = summary.value("minutes", 0.0);
  info_["score"] = summary.value("score", json::object());
}

void ReplaySource::readTrack(const std::string& path) {
  std::ifstream in = openOrThrow(path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty");
  const std::vector<std::string> header = splitCsv(line);
  const std::size_t robots = robots_.size();
  if (robots == 0) throw std::runtime_error(path + ": summary.json names no robots");
  if (header.size() < 3 + 3 * robots || header[0] != "t_s" ||
      header[3 * robots] != "r" + std::to_string(robots - 1) + "_x")
    throw std::runtime_error(path + ":1: expected t_s,ball_x,ball_y and x, y, theta of the " + std::to_string(robots) +
                             " robots summary.json names");
  trackHasClock_ = std::find(header.begin(), header.end(), "match_time_s") != header.end();
  const std::size_t clock = trackHasClock_ ? column(header, "match_time_s", path) : 0;
  const std::size_t red = trackHasClock_ ? column(header, "red_score", path) : 0;
  const std::size_t blue = trackHasClock_ ? column(header, "blue_score", path) : 0;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    const std::vector<std::string> cells = splitCsv(line);
    const std::string where = path + ":" + std::to_string(lineNo);
    if (cells.size() != header.size())
      throw std::runtime_error(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    ReplaySample s;
    s.t = number(cells[0], where);
    s.ballX = number(cells[1], where);
    s.ballY = number(cells[2], where);
    for (std::size_t i = 0; i < robots; ++i)
      s.robots.push_back(
          {number(cells[3 + 3 * i], where), number(cells[4 + 3 * i], where), number(cells[5 + 3 * i], where), {}});
    if (trackHasClock_) {
      s.matchTime = number(cells[clock], where);
      s.redScore = static_cast<int>(number(cells[red], where));
      s.blueScore = static_cast<int>(number(cells[blue], where));
    }
    if (!samples_.empty() && s.t <= samples_.back().t) throw std::runtime_error(where + ": time goes backwards");
    samples_.push_back(std::move(s));
  }
  if (samples_.empty()) throw std::runtime_error(path + ": no samples");
}

// Beliefs are written at the track's times; each row goes to the sample nearest its time.
void ReplaySource::readBeliefs(const std::string& path) {
  std::ifstream in(path);
  if (!in) return;  // every robot external: nothing was believed here
  std::string line;
  if (!std::getline(in, line)) return;
  const std::vector<std::string> h = splitCsv(line);
  const std::size_t robot = column(h, "robot", path), t = column(h, "t_s", path),
                    state = column(h, "referee_state", path), x = column(h, "est_x", path),
                    y = column(h, "est_y", path), theta = column(h, "est_theta", path),
                    confidence = column(h, "confidence", path), removed = column(h, "removed", path),
                    penalised = column(h, "penalised", path), fallen = column(h, "fallen", path);
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    const std::vector<std::string> c = splitCsv(line);
    const std::string where = path + ":" + std::to_string(lineNo);
    if (c.size() != h.size()) throw std::runtime_error(where + ": " + std::to_string(c.size()) + " cells");
    const double time = number(c[t], where);
    const auto i = static_cast<std::size_t>(number(c[robot], where));
    const auto at = std::lower_bound(samples_.begin(), samples_.end(), time - 1e-6,
                                     [](const ReplaySample& s, double v) { return s.t < v; });
    if (at == samples_.end() || i >= at->robots.size()) continue;
    at->refereeState = static_cast<int>(number(c[state], where));
    at->robots[i].belief = {true,
                            number(c[x], where),
                            number(c[y], where),
                            number(c[theta], where),
                            number(c[confidence], where),
                            at->refereeState,
                            c[removed] == "1",
                            c[penalised] == "1",
                            c[fallen] == "1"};
  }
}

void ReplaySource::readLogs(const std::string& folder) {
  snapshot_ = std::make_unique<firmware::RobotSnapshot>();
  shot_ = std::make_unique<firmware::CameraShot>();
  json logs = json::array();
  for (const auto& [red, player] : robots_) {
    const std::string name = robotName(red, player);
    const std::string path = folder + "/" + name + ".log";
    logs_.push_back(std::filesystem::exists(path) ? std::make_unique<RobotLogReplay>(path) : nullptr);
    if (logs_.back() != nullptr)
      logs.push_back({{"robot", name},
                      {"cycles", logs_.back()->cycles()},
                      {"images", logs_.back()->images()},
                      {"complete", logs_.back()->complete()}});
  }
  info_["logs"] = logs;
}

void ReplaySource::countPlayingTime() {
  if (trackHasClock_) return;
  double played = 0.0;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (i > 0 && samples_[i - 1].refereeState == kPlaying) played += samples_[i].t - samples_[i - 1].t;
    samples_[i].matchTime = played;
  }
}

double ReplaySource::playhead() {
  const Clock::time_point now = Clock::now();
  const bool paused = controls_.paused();
  const double speed = controls_.speed() <= 0.0 ? kFastestReplay : controls_.speed();
  if (!wasPaused_) base_ += std::chrono::duration<double>(now - anchor_).count() * speed_;
  anchor_ = now;
  wasPaused_ = paused;
  speed_ = speed;
  // A step moves one sample on.
  for (int steps = controls_.takeSteps(); steps > 0; --steps) {
    const auto next = std::upper_bound(samples_.begin(), samples_.end(), base_,
                                       [](double v, const ReplaySample& s) { return v < s.t; });
    if (next != samples_.end()) base_ = next->t;
  }
  base_ = std::clamp(base_, 0.0, duration());
  return base_;
}

bool ReplaySource::seek(double t) {
  const std::lock_guard lock(mutex_);
  playhead();
  base_ = std::clamp(t, 0.0, duration());
  return true;
}

json ReplaySource::robotJson(const ReplaySample& s, std::size_t i) {
  const auto [red, player] = robots_[i];
  const ReplayRobot& r = s.robots[i];
  const ReplayBelief& b = r.belief;
  json truth = {{"x", r.x},
                {"y", r.y},
                {"theta", r.theta},
                {"fallen", b.fallen},
                {"removed", b.removed},
                {"external", !b.present},
                {"penalty", b.penalised ? "penalised" : "none"},
                {"penalty_s", 0}};
  json robot = {{"name", robotName(red, player)}, {"team", red ? "red" : "blue"}, {"player", player}, {"truth", truth}};
  if (b.present)
    robot["believed"] = {{"pose", {{"x", b.x}, {"y", b.y}, {"theta", b.theta}, {"confidence", b.confidence}}}};
  // The robot's own log says more, in the live view's words.
  if (logs_[i] != nullptr && logs_[i]->snapshotAt(s.t, *snapshot_)) robot.update(view::robotJson(*snapshot_));
  return robot;
}

json ReplaySource::state() {
  const std::lock_guard lock(mutex_);
  const double t = playhead();
  const auto at =
      std::upper_bound(samples_.begin(), samples_.end(), t, [](double v, const ReplaySample& s) { return v < s.t; });
  const ReplaySample& s = at == samples_.begin() ? samples_.front() : *(at - 1);
  int red = s.redScore;
  int blue = s.blueScore;
  if (red < 0) {
    red = blue = 0;
    for (const auto& [time, redScored] : goals_)
      if (time <= s.matchTime) (redScored ? red : blue) += 1;
  }
  json robots = json::array();
  for (std::size_t i = 0; i < s.robots.size(); ++i) robots.push_back(robotJson(s, i));
  const double halfS = info_.value("minutes", 0.0) * 30.0;
  const int half = s.matchTime < halfS ? 1 : 2;
  return {{"truth", true},
          {"time_s", s.t},
          {"match_time_s", s.matchTime},
          {"secs_remaining", std::max(0.0, half * halfS - s.matchTime)},
          {"state", protocol::gc::stateName(static_cast<protocol::gc::State>(s.refereeState))},
          {"half", half},
          {"score", {{"red", red}, {"blue", blue}}},
          {"ball", {{"x", s.ballX}, {"y", s.ballY}}},
          {"robots", robots},
          {"controls", controls_.json()}};
}

json ReplaySource::info() { return info_; }

bool ReplaySource::camera(int robot, std::string& out) {
  const std::lock_guard lock(mutex_);
  if (robot < 0 || robot >= static_cast<int>(logs_.size())) return false;
  RobotLogReplay* log = logs_[static_cast<std::size_t>(robot)].get();
  if (log == nullptr || !log->cameraAt(playhead(), kCameraMaxAgeS, *shot_, *snapshot_)) return false;
  out = cameraFrame(*shot_, log->colorTable(), *snapshot_);
  return true;
}

}  // namespace trot::view
