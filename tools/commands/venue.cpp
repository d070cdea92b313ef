// trot venue render: the labelled training images and the held-out test images of a venue (a
// venue file: materials, light, camera noise), with the simulator's ground truth, so that a
// colour table can be learnt and checked on a venue nobody tuned the vision on.
//   DIR/train/frameNNNN.png + .labels.png   training images (YUV PNG) and their label masks
//   DIR/test/frameNNNN.png + .labels.png    test images, from another seed stream
//   DIR/test/truth.json                     per test image: camera, light, ball, beacons, goals
// `--light MIN,MAX` replaces the venue's match range (a table for a deep cloud is learnt on
// images under it); `--test-phases F,F,...` renders the test images as a sequence in equal
// consecutive parts, each under one light factor (the light dropping mid-way and coming back).
#include "trot/sim/venue.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "command_registry.hpp"
#include "sim_frames.hpp"
#include "trot/framework/field_model.hpp"

namespace {

struct RenderVenueOptions {
  std::string venue;
  std::string field;
  std::string out;
  std::uint64_t seed = 1;
  int trainFrames = 24;
  int testFrames = 200;
  std::vector<double> light;       // empty: the venue's match range
  std::vector<double> testPhases;  // empty: test lights drawn from the range
};

void writeImage(const std::filesystem::path& base, const trot::tools::SimFrame& f) {
  const auto yuv = trot::tools::toYuv(f);
  const cv::Mat yuvMat(f.view.height, f.view.width, CV_8UC3, const_cast<std::uint8_t*>(yuv.data()));
  const cv::Mat labelMat(f.view.height, f.view.width, CV_8UC1, const_cast<std::uint8_t*>(f.labels.data()));
  if (!cv::imwrite(base.string() + ".png", yuvMat) || !cv::imwrite(base.string() + ".labels.png", labelMat))
    throw std::runtime_error(base.string() + ".png: cannot write");
}

nlohmann::json truthJson(const std::string& image, const trot::tools::SimFrame& f, const trot::FieldModel& field) {
  const trot::tools::FrameTruth t = trot::tools::frameTruth(f, field);
  nlohmann::json beacons = nlohmann::json::array(), beaconsInView = nlohmann::json::array();
  for (std::size_t b = 0; b < t.beaconEligible.size(); ++b) {
    if (t.beaconEligible[b]) beacons.push_back(b);
    if (t.beaconAnywhere[b]) beaconsInView.push_back(b);
  }
  nlohmann::json goals = nlohmann::json::array(), goalsInView = nlohmann::json::array();
  for (std::size_t g = 0; g < t.goalEligible.size(); ++g) {
    if (t.goalEligible[g]) goals.push_back(g);
    if (t.goalAnywhere[g]) goalsInView.push_back(g);
  }
  nlohmann::json ball = {{"pixels", t.ball != nullptr ? t.ball->pixels : 0},
                         {"distance_mm", t.ballDistanceMm},
                         {"diameter_px", t.ballImageDiameterPx},
                         {"eligible", t.ballEligible}};
  if (t.ball != nullptr) {
    ball["u"] = t.ball->u;
    ball["v"] = t.ball->v;
  }
  return {{"image", image},
          {"camera",
           {{"x_mm", f.view.position[0]},
            {"y_mm", f.view.position[1]},
            {"height_mm", f.view.position[2]},
            {"yaw_rad", f.yaw},
            {"pitch_rad", f.pitch}}},
          {"light", f.light},
          {"ball", ball},
          {"beacons_eligible", beacons},
          {"beacons_in_view", beaconsInView},
          {"goals_eligible", goals},
          {"goals_in_view", goalsInView}};
}

// `count` frames of one seed stream into DIR/name; the truth of each when `truth` is given.
void renderSet(const RenderVenueOptions& o, const trot::sim::Venue& venue, const trot::FieldModel& field,
               const std::string& name, int count, std::uint64_t stream, nlohmann::json* truth) {
  const double lightMin = o.light.empty() ? venue.matchLightMin : o.light[0];
  const double lightMax = o.light.empty() ? venue.matchLightMax : o.light[1];
  const auto phases = truth != nullptr ? o.testPhases : std::vector<double>{};
  const auto dir = std::filesystem::path(o.out) / name;
  std::filesystem::create_directories(dir);
  trot::Rng rng = trot::Rng::stream(o.seed, stream);
  trot::sim::Renderer renderer(field, venue.render, o.seed ^ stream);
  trot::tools::SimFrame f;
  for (int i = 0; i < count; ++i) {
    // The draw happens with phases too, so that a sequence shows the same scenes as without.
    double light = rng.uniform(lightMin, lightMax);
    const std::size_t phase = phases.empty() ? 0 : static_cast<std::size_t>(i) * phases.size() / count;
    if (!phases.empty()) light = phases[phase];
    trot::tools::randomFrame(rng, field, renderer, light, f);
    char file[32];
    std::snprintf(file, sizeof file, "frame%04d", i);
    writeImage(dir / file, f);
    if (truth != nullptr) {
      truth->push_back(truthJson(std::string(file) + ".png", f, field));
      truth->back()["phase"] = phase;
    }
  }
}

int renderVenue(const RenderVenueOptions& o) {
  const trot::sim::Venue venue = trot::sim::loadVenue(o.venue);
  if (!o.light.empty() && o.light[0] > o.light[1])
    throw std::runtime_error("--light: MIN (" + std::to_string(o.light[0]) + ") is above MAX (" +
                             std::to_string(o.light[1]) + ")");
  const trot::FieldModel field = trot::loadField(o.field.empty() ? trot::defaultFieldPath() : o.field);
  renderSet(o, venue, field, "train", o.trainFrames, 11, nullptr);
  nlohmann::json frames = nlohmann::json::array();
  renderSet(o, venue, field, "test", o.testFrames, 12, &frames);
  const nlohmann::json truth = {{"venue", venue.name}, {"seed", o.seed}, {"field", field.name}, {"frames", frames}};
  const auto truthPath = std::filesystem::path(o.out) / "test" / "truth.json";
  std::ofstream(truthPath) << truth.dump(1) << "\n";
  int eligible = 0, ballFree = 0;
  for (const auto& f : frames) {
    eligible += f["ball"]["eligible"].get<bool>() ? 1 : 0;
    ballFree += f["ball"]["pixels"].get<int>() == 0 ? 1 : 0;
  }
  std::cout << nlohmann::json{{"venue", venue.name},
                              {"out", o.out},
                              {"training_images", o.trainFrames},
                              {"test_images", o.testFrames},
                              {"test_ball_eligible", eligible},
                              {"test_ball_free", ballFree},
                              {"light", o.light.empty() ? std::vector<double>{venue.matchLightMin, venue.matchLightMax}
                                                        : o.light},
                              {"test_phases", o.testPhases}}
                   .dump()
            << std::endl;
  return 0;
}

void setupRender(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "venue", "venues: render images of one, score a table on them");
  auto* cmd = group.add_subcommand("render", "render a venue's training and test images with ground truth");
  auto o = std::make_shared<RenderVenueOptions>();
  cmd->add_option("--venue", o->venue, "venue file (data/venues/*.yaml)")->required();
  cmd->add_option("--out", o->out, "output folder (train/ and test/ below it)")->required();
  cmd->add_option("--field", o->field, "field file (default data/fields/fll2006.yaml)");
  cmd->add_option("--seed", o->seed, "seed (training and test images come from different streams)");
  cmd->add_option("--train", o->trainFrames, "training images")->check(CLI::Range(1, 10000));
  cmd->add_option("--test", o->testFrames, "test images")->check(CLI::Range(1, 100000));
  cmd->add_option("--light", o->light, "MIN,MAX: light factors drawn per frame instead of the venue's match range")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(0.05, 2.0));
  cmd->add_option("--test-phases", o->testPhases,
                  "F,F,...: test images as a sequence in equal parts, each under one light factor")
      ->delimiter(',')
      ->check(CLI::Range(0.05, 2.0));
  cmd->callback(trot::tools::reportingErrors("trot venue render", [o] { trot::tools::exitCode() = renderVenue(*o); }));
}
}  // namespace

TROT_COMMAND("venue render", setupRender);
