#include "trot/experiments/ball_experiment.hpp"

#include <cmath>
#include <sstream>

#include "trot/util/rng.hpp"

namespace trot::worldmodel {
namespace {
double distance(Vec2 a, Vec2 b) {
  return std::hypot(static_cast<double>(a.x) - static_cast<double>(b.x), static_cast<double>(a.y) - static_cast<double>(b.y));
}

Vec2 noisy(Rng& rng, Vec2 p, const BallScenarioSpec& spec) {
  return {p.x + rng.normalf(0.0F, spec.noiseX), p.y + rng.normalf(0.0F, spec.noiseY)};
}
}  // namespace

BallScenario makeRollingBallScenario(const BallScenarioSpec& spec, std::uint64_t seed) {
  Rng rng(seed);
  BallScenario s;
  s.seenFrames = spec.seenFrames;
  const float step = 1600.0F / static_cast<float>(std::max(1, spec.seenFrames - 1));
  for (int f = 0; f < spec.seenFrames + spec.unseenFrames; ++f) {
    const Vec2 truth{800.0F - step * static_cast<float>(f), 1300.0F};
    s.truth.push_back(truth);
    const bool hidden = f >= spec.seenFrames || (spec.obstacle && std::fabs(truth.x) < spec.obstacleHalfWidth);
    const Vec2 observation = noisy(rng, truth, spec);  // drawn always, so both situations share noise
    s.observations.push_back(hidden ? std::nullopt : std::optional<Vec2>(observation));
  }
  return s;
}

BallScenario makeReboundScenario(const BallScenarioSpec& spec, std::uint64_t seed, std::vector<int>* reboundFrames) {
  Rng rng(seed);
  BallScenario s;
  const Vec2 corners[] = {{400.0F, 900.0F}, {-220.0F, 1400.0F}, {-50.0F, 500.0F}, {900.0F, 900.0F}};
  const float speed = 60.0F;  // mm per frame, 1.5 m/s
  if (reboundFrames != nullptr) reboundFrames->clear();
  for (int leg = 0; leg < 3; ++leg) {
    const Vec2 a = corners[leg];
    const Vec2 b = corners[leg + 1];
    const int frames = static_cast<int>(std::ceil(distance(a, b) / speed));
    if (leg > 0 && reboundFrames != nullptr) reboundFrames->push_back(static_cast<int>(s.truth.size()));
    for (int f = 0; f < frames; ++f) {
      const float k = static_cast<float>(f) / static_cast<float>(frames);
      const Vec2 truth{a.x + k * (b.x - a.x), a.y + k * (b.y - a.y)};
      s.truth.push_back(truth);
      s.observations.emplace_back(noisy(rng, truth, spec));
    }
  }
  s.seenFrames = static_cast<int>(s.truth.size());
  return s;
}

BallRunErrors runBallScenario(BallTracker& tracker, const BallScenario& scenario) {
  BallRunErrors e;
  tracker.reset();
  Vec2 answer{};
  Vec2 lastObservation{};
  int tracked = 0, predicted = 0, observed = 0;
  for (std::size_t f = 0; f < scenario.truth.size(); ++f) {
    const auto& observation = scenario.observations[f];
    const BallEstimate& estimate = tracker.update(observation ? &*observation : nullptr, static_cast<std::int64_t>(f));
    if (estimate.valid)
      answer = estimate.position;
    else if (observation)
      answer = *observation;
    const double error = distance(answer, scenario.truth[f]);
    e.perFrame.push_back(error);
    if (observation) {
      e.raw += distance(*observation, scenario.truth[f]);
      lastObservation = *observation;
      ++observed;
    }
    if (static_cast<int>(f) < scenario.seenFrames) {
      e.tracking += error;
      ++tracked;
    } else {
      e.prediction += error;
      e.holdLast += distance(lastObservation, scenario.truth[f]);
      ++predicted;
    }
  }
  if (tracked > 0) e.tracking /= tracked;
  if (predicted > 0) {
    e.prediction /= predicted;
    e.holdLast /= predicted;
  }
  if (observed > 0) e.raw /= observed;
  return e;
}

std::vector<BallExperimentRow> runBallExperiment(const BallExperimentSpec& spec) {
  std::vector<BallExperimentRow> rows;
  for (const bool obstacle : {false, true}) {
    BallScenarioSpec scenarioSpec = spec.scenario;
    scenarioSpec.obstacle = obstacle;
    std::vector<BallScenario> scenarios;
    for (int trial = 0; trial < spec.trials; ++trial)
      scenarios.push_back(makeRollingBallScenario(scenarioSpec, Rng::stream(spec.seed, static_cast<std::uint64_t>(trial)).next()));
    for (const BallMethod method : spec.methods) {
      for (const int samples : spec.sampleCounts) {
        BallTrackerParams params = spec.params;
        params.samples = samples;
        BallExperimentRow row{obstacle, method, samples, 0.0, 0.0, 0.0, 0.0};
        for (int trial = 0; trial < spec.trials; ++trial) {
          const std::uint64_t trackerSeed = Rng::stream(spec.seed, 1000 + static_cast<std::uint64_t>(trial)).next();
          auto tracker = makeBallTracker(method, params, trackerSeed);
          const BallRunErrors e = runBallScenario(*tracker, scenarios[static_cast<std::size_t>(trial)]);
          row.tracking += e.tracking / spec.trials;
          row.prediction += e.prediction / spec.trials;
          row.raw += e.raw / spec.trials;
          row.holdLast += e.holdLast / spec.trials;
        }
        rows.push_back(row);
        // The Kalman filter has no samples: one row says it all.
        if (method == BallMethod::Kalman) break;
      }
    }
  }
  return rows;
}

std::string ballExperimentCsv(const std::vector<BallExperimentRow>& rows) {
  std::ostringstream out;
  out << "situation,method,samples,tracking_error_mm,prediction_error_mm,raw_error_mm,hold_last_error_mm\n";
  for (const auto& r : rows)
    out << (r.obstacle ? "obstacle" : "clear") << ',' << ballMethodName(r.method) << ',' << r.samples << ',' << r.tracking << ','
        << r.prediction << ',' << r.raw << ',' << r.holdLast << '\n';
  return out.str();
}

}  // namespace trot::worldmodel
