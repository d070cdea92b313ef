// trot experiment whistle: the whistle detector on the simulator's sound at three noise levels.
// For each level, `--minutes` of sound at one robot that moves about the field and walks half of
// the time (its servos' noise), with the referee's whistle every `--every` seconds (from the
// middle of the side line, so its loudness varies with the robot's place) and the neighbouring
// field's whistles at their default rate. A detection whose onset lies within 0.5 s of a
// referee's whistle is a hit; any other is a false alarm, counted apart when it falls on a
// neighbour's whistle. Prints and writes (--out DIR) the table: detection rate, false alarms per
// 10 minutes, and the delay from the whistle's start to its recognition.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "trot/audio/whistle_detector.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/sim/sound.hpp"
#include "trot/util/rng.hpp"

namespace {
namespace sim = trot::sim;
namespace hal = trot::hal;

struct Options {
  double minutes = 10.0;
  double every = 30.0;
  std::uint64_t seed = 1;
  std::string out;
};

struct Level {
  std::string name;
  double crowdRms;
  double motorRms;
};
// "match" is the simulator's default sound; quiet a third of it, loud five times.
const std::vector<Level> kLevels = {{"quiet", sim::SoundOptions{}.crowdRms / 3.0, sim::SoundOptions{}.motorRms / 3.0},
                                    {"match", sim::SoundOptions{}.crowdRms, sim::SoundOptions{}.motorRms},
                                    {"loud", sim::SoundOptions{}.crowdRms * 5.0, sim::SoundOptions{}.motorRms * 5.0}};

struct Result {
  std::string level;
  int whistles = 0, hits = 0, neighbourWhistles = 0, neighbourAlarms = 0, noiseAlarms = 0;
  std::vector<double> delays;  // s, recognition after the whistle's start
  double minutes = 0.0;
  double rate() const { return whistles == 0 ? 0.0 : static_cast<double>(hits) / whistles; }
  double alarmsPer10Min() const { return (neighbourAlarms + noiseAlarms) * 10.0 / minutes; }
  double medianDelay() const {
    if (delays.empty()) return 0.0;
    std::vector<double> d = delays;
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    return d[d.size() / 2];
  }
};

// Which whistle a detection at `onset` belongs to, or nullptr.
const sim::Whistle* whistleAt(const std::vector<sim::Whistle>& whistles, double onset, sim::WhistleSource source) {
  for (const auto& w : whistles)
    if (w.source == source && onset >= w.start - 0.1 && onset <= w.start + std::min(0.5, w.duration)) return &w;
  return nullptr;
}

Result listen(const Level& level, const Options& o, const trot::FieldModel& field) {
  sim::SoundOptions sound;
  sound.crowdRms = level.crowdRms;
  sound.motorRms = level.motorRms;
  sim::Soundscape scape(field, sound, o.seed);
  trot::Rng rng = trot::Rng::stream(o.seed, 0xA0D10);
  trot::Rng noise = trot::Rng::stream(o.seed, 0xA0D11);
  trot::audio::WhistleDetector detector{trot::audio::WhistleParams{}};
  const double blockS = static_cast<double>(hal::kAudioBlockFrames) / hal::kAudioSampleRate;
  const double seconds = o.minutes * 60.0;
  double nextWhistle = o.every * rng.uniform(0.3, 1.0);
  double nextMove = 0.0;
  double x = 0.0, y = 0.0, activity = 0.0;
  Result r;
  r.level = level.name;
  r.minutes = o.minutes;
  std::vector<std::pair<double, double>> detections;  // onset, recognised at
  hal::AudioBlock block;
  for (std::uint64_t b = 0; static_cast<double>(b) * blockS < seconds; ++b) {
    const double t = static_cast<double>(b) * blockS;
    if (t >= nextMove) {  // a new place on the field every 20 s; walking or standing
      x = rng.uniform(-field.halfLength(), field.halfLength());
      y = rng.uniform(-field.halfWidth(), field.halfWidth());
      activity = rng.chance(0.5) ? 1.0 : 0.0;
      nextMove += 20.0;
    }
    if (t >= nextWhistle) {
      scape.refereeWhistle(t);
      nextWhistle += o.every * rng.uniform(0.8, 1.2);
    }
    scape.advance(t + blockS);
    scape.render(t, x, y, activity, noise, block);
    block.timestamp = static_cast<hal::TimeNs>(t * 1e9);
    block.sequence = b + 1;
    if (detector.process(block)) detections.emplace_back(static_cast<double>(detector.onset()) * 1e-9, t + blockS);
  }
  for (const auto& w : scape.whistles()) (w.source == sim::WhistleSource::Referee ? r.whistles : r.neighbourWhistles)++;
  std::vector<const sim::Whistle*> matched;
  for (const auto& [onset, at] : detections) {
    const sim::Whistle* referee = whistleAt(scape.whistles(), onset, sim::WhistleSource::Referee);
    if (referee != nullptr && std::find(matched.begin(), matched.end(), referee) == matched.end()) {
      matched.push_back(referee);
      ++r.hits;
      r.delays.push_back(at - referee->start);
    } else if (referee == nullptr &&
               whistleAt(scape.whistles(), onset, sim::WhistleSource::NeighbourField) != nullptr) {
      ++r.neighbourAlarms;
    } else if (referee == nullptr) {
      ++r.noiseAlarms;
    }
  }
  return r;
}

void run(const Options& o) {
  const trot::FieldModel field = trot::loadField(trot::defaultFieldPath());
  nlohmann::json rows = nlohmann::json::array();
  std::string table =
      "| noise | crowd rms | motor rms | referee whistles | detected | rate | false alarms / 10 min (next field, "
      "noise) | "
      "median delay to recognition |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Level& level : kLevels) {
    const Result r = listen(level, o, field);
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %.3f | %.3f | %d | %d | %.3f | %.1f (%d, %d) | %.2f s |\n",
                  level.name.c_str(), level.crowdRms, level.motorRms, r.whistles, r.hits, r.rate(), r.alarmsPer10Min(),
                  r.neighbourAlarms, r.noiseAlarms, r.medianDelay());
    table += line;
    rows.push_back({{"noise", level.name},
                    {"crowd_rms", level.crowdRms},
                    {"motor_rms", level.motorRms},
                    {"referee_whistles", r.whistles},
                    {"detected", r.hits},
                    {"detection_rate", r.rate()},
                    {"neighbour_whistles", r.neighbourWhistles},
                    {"false_alarms_neighbour", r.neighbourAlarms},
                    {"false_alarms_noise", r.noiseAlarms},
                    {"false_alarms_per_10_min", r.alarmsPer10Min()},
                    {"median_delay_s", r.medianDelay()},
                    {"minutes", o.minutes}});
  }
  std::cout << table;
  if (o.out.empty()) return;
  std::filesystem::create_directories(o.out);
  std::ofstream(o.out + "/whistle.md") << "# Whistle detection\n\n"
                                       << table << "\n`trot experiment whistle --minutes " << o.minutes << " --every "
                                       << o.every << " --seed " << o.seed << "`\n";
  std::ofstream(o.out + "/whistle.json") << nlohmann::json{{"levels", rows}, {"seed", o.seed}}.dump(1) << "\n";
}

void setup(CLI::App& root) {
  auto o = std::make_shared<Options>();
  auto& group = trot::tools::subcommandGroup(root, "experiment", "experiments that produce the READMEs' figures");
  auto* cmd = group.add_subcommand("whistle", "the whistle detector on the simulator's sound at three noise levels");
  cmd->add_option("--minutes", o->minutes, "minutes of sound per noise level")->check(CLI::Range(0.1, 600.0));
  cmd->add_option("--every", o->every, "s between the referee's whistles (+-20 %)")->check(CLI::Range(2.0, 600.0));
  cmd->add_option("--seed", o->seed, "random seed");
  cmd->add_option("--out", o->out, "folder for whistle.md and whistle.json");
  cmd->callback(trot::tools::reportingErrors("trot experiment whistle", [o] { run(*o); }));
}
}  // namespace

TROT_COMMAND("experiment-whistle", setup);
