// trot venue score: a colour table and the whole vision on a venue's held-out test images (from
// `trot venue render`), against their ground truth: ball recall, false balls in ball-free frames,
// ball diameter and distance errors, beacon and goal recall, the per-colour confusion table; a
// gallery of the detections drawn on the images. With a dim table the vision switches tables per
// image by its mean luma (ImageStatistics, LightTableSwitch), in the images' order; test images
// rendered in light phases (`venue render --test-phases`) get their figures per phase.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "colortable_confusion.hpp"
#include "colortable_images.hpp"
#include "command_registry.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/framework/module.hpp"
#include "trot/representations/frame.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_table_file.hpp"
#include "trot/vision/image_statistics.hpp"
#include "trot/vision/recognition.hpp"
#include "trot/vision/table_switch.hpp"

namespace {
using nlohmann::json;

struct ScoreVenueOptions {
  std::string table;
  std::string images;
  std::string field;
  std::string gallery;
  std::string confusionPng;
  int galleryTiles = 24;
  std::string dumpDir;
  std::string dimTable;
  float dimLumaBelow = 0.0F;
  float normalLumaAbove = 0.0F;
  int switchFrames = 3;
};

// The firmware's ImageStatistics module on one image: its mean luma, as the Vision module reads it.
class MeanLuma {
 public:
  MeanLuma() : module_(trot::vision::makeImageStatistics()) {
    module_->declare(declarations_);
    declarations_.createAll(blackboard_);
  }
  float operator()(const std::vector<std::uint8_t>& yuyv, int w, int h) {
    auto& image = blackboard_.get<trot::CameraImage>();
    image.yuyv = yuyv.data();
    image.width = w;
    image.height = h;
    module_->run(trot::ModuleContext(blackboard_, declarations_, module_->name()));
    return static_cast<float>(blackboard_.get<trot::ImageSummary>().meanY);
  }

 private:
  trot::Blackboard blackboard_;
  trot::Declarations declarations_;
  std::unique_ptr<trot::Module> module_;
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

bool contains(const json& list, int id) {
  return std::any_of(list.begin(), list.end(), [&](const json& v) { return v.get<int>() == id; });
}

// One test image's outcome, for the figures and the gallery.
struct Outcome {
  bool ballEligible = false;
  bool ballFound = false;
  bool falseBall = false;
  bool ballFree = false;
  int beaconsMissed = 0;
  int goalsMissed = 0;
};

struct Tally {
  int frames = 0, ballEligible = 0, ballFound = 0, ballFree = 0, falseInBallFree = 0, falseBalls = 0;
  int beaconEligible = 0, beaconFound = 0, falseBeacons = 0, goalEligible = 0, goalFound = 0, falseGoals = 0;
  std::vector<double> diameterErrors, diameterBias, distanceErrors, farDiameterErrors;
  trot::vision::ColorConfusion confusion;
  std::vector<double> meanLuma, light;
  int dimFrames = 0;
};

// A picture of the image at 2x with what the vision found: the true ball (green circle), the ball
// found (red), beacons (magenta box), goals (yellow box), and a line saying what went wrong.
cv::Mat galleryTile(const std::vector<std::uint8_t>& yuyv, int w, int h, const trot::vision::VisionResult& r,
                    const json& truth, const Outcome& o, const std::string& name) {
  constexpr int kScale = 2;
  cv::Mat tile;
  cv::resize(trot::tools::yuyvToBgr(yuyv.data(), w, h), tile, {}, kScale, kScale, cv::INTER_NEAREST);
  const json& ball = truth["ball"];
  if (ball["pixels"].get<int>() > 0)
    cv::circle(tile,
               {static_cast<int>(ball["u"].get<double>() * kScale), static_cast<int>(ball["v"].get<double>() * kScale)},
               std::max(2, static_cast<int>(ball["diameter_px"].get<double>() / 2.0 * kScale)), {0, 255, 0}, 1);
  for (const auto& obj : r.objects) {
    const cv::Rect box(obj.x * kScale, obj.y * kScale, obj.w * kScale, obj.h * kScale);
    if (obj.kind == trot::vision::ObjectKind::Beacon) cv::rectangle(tile, box, {255, 0, 255}, 1);
    if (obj.kind == trot::vision::ObjectKind::Goal) cv::rectangle(tile, box, {0, 255, 255}, 1);
  }
  if (r.ball.seen)
    cv::circle(
        tile,
        {static_cast<int>((r.ball.centerPx.x + 0.5F) * kScale), static_cast<int>((r.ball.centerPx.y + 0.5F) * kScale)},
        std::max(2, static_cast<int>(r.ball.diameterPx / 2.0F * kScale)), {0, 0, 255}, 1);
  std::string note = name;
  if (o.ballEligible && !o.ballFound) {
    note += " ball missed:";
    for (const auto why : r.ballRejections) note += std::string(" ") + trot::vision::ballRejectionName(why);
  }
  if (o.falseBall) note += " false ball";
  if (o.beaconsMissed > 0) note += " beacon missed";
  if (o.goalsMissed > 0) note += " goal missed";
  cv::rectangle(tile, {0, h * kScale - 16}, {w * kScale, h * kScale}, {0, 0, 0}, cv::FILLED);
  cv::putText(tile, note, {3, h * kScale - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {255, 255, 255}, 1, cv::LINE_AA);
  return tile;
}

Outcome scoreFrame(const trot::vision::VisionResult& r, const json& t, Tally& tally) {
  Outcome o;
  const json& ball = t["ball"];
  const bool inView = ball["pixels"].get<int>() > 0;
  o.ballEligible = ball["eligible"].get<bool>();
  o.ballFree = !inView;
  const double trueDiameter = ball["diameter_px"].get<double>();
  const bool matches =
      r.ball.seen && inView &&
      std::hypot(r.ball.centerPx.x + 0.5 - ball["u"].get<double>(),
                 r.ball.centerPx.y + 0.5 - ball["v"].get<double>()) <= std::max(3.0, 0.75 * trueDiameter);
  o.ballFound = o.ballEligible && matches;
  o.falseBall = r.ball.seen && !matches;
  ++tally.frames;
  tally.ballEligible += o.ballEligible ? 1 : 0;
  tally.ballFound += o.ballFound ? 1 : 0;
  tally.ballFree += o.ballFree ? 1 : 0;
  tally.falseInBallFree += o.ballFree && o.falseBall ? 1 : 0;
  tally.falseBalls += o.falseBall ? 1 : 0;
  if (o.ballFound) {
    const double e = (r.ball.diameterPx - trueDiameter) / trueDiameter;
    tally.diameterErrors.push_back(std::abs(e));
    tally.diameterBias.push_back(e);
    if (ball["distance_mm"].get<double>() > 1500.0) tally.farDiameterErrors.push_back(std::abs(e));
    const double d = ball["distance_mm"].get<double>();
    tally.distanceErrors.push_back(std::abs(r.ball.distanceMm - d) / d);
  }
  for (const auto& l : r.landmarks.landmarks) {
    if (l.type == trot::LandmarkType::Beacon && !contains(t["beacons_in_view"], l.id)) ++tally.falseBeacons;
    if (l.type == trot::LandmarkType::GoalCenter && !contains(t["goals_in_view"], l.id)) ++tally.falseGoals;
  }
  const auto seen = [&](trot::LandmarkType type, int id) {
    return std::any_of(r.landmarks.landmarks.begin(), r.landmarks.landmarks.end(),
                       [&](const trot::Landmark& l) { return l.type == type && l.id == id; });
  };
  for (const auto& b : t["beacons_eligible"]) {
    ++tally.beaconEligible;
    if (seen(trot::LandmarkType::Beacon, b.get<int>()))
      ++tally.beaconFound;
    else
      ++o.beaconsMissed;
  }
  for (const auto& g : t["goals_eligible"]) {
    ++tally.goalEligible;
    if (seen(trot::LandmarkType::GoalCenter, g.get<int>()))
      ++tally.goalFound;
    else
      ++o.goalsMissed;
  }
  return o;
}

// Tiles in a grid, six across: the frames with a mistake first, then the others in order.
void writeGallery(const std::string& path, std::vector<std::pair<bool, cv::Mat>>& tiles, int maxTiles) {
  std::stable_partition(tiles.begin(), tiles.end(), [](const auto& t) { return t.first; });
  if (tiles.size() > static_cast<std::size_t>(maxTiles)) tiles.resize(static_cast<std::size_t>(maxTiles));
  if (tiles.empty()) return;
  constexpr int kColumns = 6;
  const int rows = (static_cast<int>(tiles.size()) + kColumns - 1) / kColumns;
  const cv::Size size = tiles[0].second.size();
  cv::Mat grid(rows * size.height, kColumns * size.width, CV_8UC3, cv::Scalar(40, 40, 40));
  for (std::size_t i = 0; i < tiles.size(); ++i)
    tiles[i].second.copyTo(grid(cv::Rect(static_cast<int>(i % kColumns) * size.width,
                                         static_cast<int>(i / kColumns) * size.height, size.width, size.height)));
  if (!cv::imwrite(path, grid)) throw std::runtime_error(path + ": cannot write the gallery");
}

json figuresJson(const Tally& tally) {
  const auto ratio = [](int a, int b) { return b == 0 ? std::nan("") : static_cast<double>(a) / b; };
  const auto range = [](const std::vector<double>& v) {
    return v.empty() ? json::array()
                     : json{*std::min_element(v.begin(), v.end()), median(v), *std::max_element(v.begin(), v.end())};
  };
  return {{"frames", tally.frames},
          {"ball_eligible", tally.ballEligible},
          {"ball_recall", ratio(tally.ballFound, tally.ballEligible)},
          {"ball_free_frames", tally.ballFree},
          {"false_balls_in_ball_free_frames", tally.falseInBallFree},
          {"false_ball_rate_ball_free", ratio(tally.falseInBallFree, tally.ballFree)},
          {"frames_with_a_false_ball", tally.falseBalls},
          {"diameter_error_median", median(tally.diameterErrors)},
          {"diameter_error_median_beyond_1500mm", median(tally.farDiameterErrors)},
          {"diameter_bias_median", median(tally.diameterBias)},
          {"distance_error_median", median(tally.distanceErrors)},
          {"beacon_eligible", tally.beaconEligible},
          {"beacon_recall", ratio(tally.beaconFound, tally.beaconEligible)},
          {"false_beacons", tally.falseBeacons},
          {"goal_eligible", tally.goalEligible},
          {"goal_recall", ratio(tally.goalFound, tally.goalEligible)},
          {"false_goals", tally.falseGoals},
          {"light_min_median_max", range(tally.light)},
          {"mean_luma_min_median_max", range(tally.meanLuma)},
          {"dim_table_frames", tally.dimFrames}};
}

int scoreVenue(const ScoreVenueOptions& o) {
  trot::vision::ColorTable table;
  trot::vision::loadColorTable(o.table, table);
  trot::vision::ColorTable dimTable;
  std::optional<trot::vision::LightTableSwitch> lightSwitch;
  if (!o.dimTable.empty()) {
    trot::vision::loadColorTable(o.dimTable, dimTable);
    lightSwitch.emplace(trot::vision::LightSwitchSettings{o.dimLumaBelow, o.normalLumaAbove, o.switchFrames});
  }
  MeanLuma meanLuma;
  const trot::FieldModel field = trot::loadField(o.field.empty() ? trot::defaultFieldPath() : o.field);
  const auto truthPath = std::filesystem::path(o.images) / "truth.json";
  std::ifstream in(truthPath);
  if (!in) throw std::runtime_error(truthPath.string() + ": cannot open (render the venue with `trot venue render`)");
  json truth;
  try {
    truth = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(truthPath.string() + ": not JSON: " + e.what());
  }
  trot::vision::RecognitionParameters parameters;
  trot::vision::applyField(field, parameters);
  trot::vision::Segmenter segmenter;
  trot::vision::Recognizer recognizer(parameters);
  trot::vision::VisionResult result;
  Tally tally;
  std::vector<Tally> phases;
  std::vector<std::pair<bool, cv::Mat>> tiles;
  for (const auto& t : truth.at("frames")) {
    const std::string name = t.at("image").get<std::string>();
    const auto li = trot::tools::readLabelledImage((std::filesystem::path(o.images) / name).string(), "", true);
    const auto yuyv = trot::tools::toYuyv(li.yuv);
    const int w = li.yuv.cols & ~1, h = li.yuv.rows;
    tally.confusion.addImage(table, li.yuv.data, li.labels.data, li.labels.total(), true);
    const trot::vision::CameraModel camera(
        trot::vision::CameraIntrinsics{w, h},
        trot::vision::cameraPoseFromAngles(t.at("camera").at("height_mm").get<float>(),
                                           t.at("camera").at("pitch_rad").get<float>(), 0.0F));
    const float luma = meanLuma(yuyv, w, h);
    const bool dim = lightSwitch && lightSwitch->update(luma);
    const trot::vision::ColorTable& frameTable = dim ? dimTable : table;
    segmenter.segment(yuyv.data(), w, h, frameTable, trot::vision::skyLineRow(camera, parameters));
    recognizer.recognize(segmenter, yuyv.data(), frameTable, camera, result);
    const auto phase = t.value("phase", std::size_t{0});
    if (phases.size() <= phase) phases.resize(phase + 1);
    for (Tally* each : {&tally, &phases[phase]}) {
      each->meanLuma.push_back(luma);
      each->light.push_back(t.at("light").get<double>());
      each->dimFrames += dim ? 1 : 0;
    }
    scoreFrame(result, t, phases[phase]);
    const Outcome outcome = scoreFrame(result, t, tally);
    const bool mistake = (outcome.ballEligible && !outcome.ballFound) || outcome.falseBall ||
                         outcome.beaconsMissed > 0 || outcome.goalsMissed > 0;
    if (!o.dumpDir.empty() && mistake) {
      std::filesystem::create_directories(o.dumpDir);
      const auto path = (std::filesystem::path(o.dumpDir) / name).string();
      if (!cv::imwrite(path, trot::tools::classificationStrip(yuyv.data(), li.labels.data, w, h, frameTable, 3)))
        throw std::runtime_error(path + ": cannot write");
    }
    if (!o.gallery.empty() && (mistake || static_cast<int>(tiles.size()) < o.galleryTiles))
      tiles.emplace_back(mistake, galleryTile(yuyv, w, h, result, t, outcome, name));
  }
  if (!o.gallery.empty()) writeGallery(o.gallery, tiles, o.galleryTiles);
  if (!o.confusionPng.empty()) trot::tools::writeConfusionPng(tally.confusion, o.confusionPng);
  std::cerr << trot::tools::confusionText(tally.confusion);
  json report = figuresJson(tally);
  report["table"] = o.table;
  report["images"] = o.images;
  if (!o.dimTable.empty()) {
    report["dim_table"] = o.dimTable;
    report["table_switches"] = lightSwitch->switches();
  }
  report["confusion"] = trot::tools::confusionJson(tally.confusion);
  if (phases.size() > 1) {
    report["phases"] = json::array();
    for (const auto& p : phases) report["phases"].push_back(figuresJson(p));
  }
  std::cout << report.dump() << std::endl;
  return 0;
}

void setupScore(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "venue", "venues: render images of one, score a table on them");
  auto* cmd = group.add_subcommand("score", "score a colour table and the vision on a venue's test images");
  auto o = std::make_shared<ScoreVenueOptions>();
  cmd->add_option("--table", o->table, "colour-table file")->required();
  cmd->add_option("--images", o->images, "test folder of `trot venue render` (with truth.json)")->required();
  cmd->add_option("--field", o->field, "field file (default data/fields/fll2006.yaml)");
  cmd->add_option("--gallery", o->gallery, "write a PNG of detections drawn on the images, mistakes first");
  cmd->add_option("--gallery-tiles", o->galleryTiles, "images in the gallery")->check(CLI::Range(1, 600));
  cmd->add_option("--confusion", o->confusionPng, "write the confusion table on the test images as a PNG");
  cmd->add_option("--dump", o->dumpDir,
                  "write, per image with a mistake, camera | classification | labels (3x) into this folder");
  cmd->add_option("--dim-table", o->dimTable, "a second colour table for dim light, chosen per image by its mean luma");
  cmd->add_option("--dim-luma-below", o->dimLumaBelow, "mean luma under which images count towards the dim table")
      ->check(CLI::Range(0.0, 255.0));
  cmd->add_option("--normal-luma-above", o->normalLumaAbove, "mean luma over which images count back to --table")
      ->check(CLI::Range(0.0, 255.0));
  cmd->add_option("--switch-frames", o->switchFrames, "consecutive images beyond a threshold before a change")
      ->check(CLI::Range(1, 1000));
  cmd->callback(trot::tools::reportingErrors("trot venue score", [o] { trot::tools::exitCode() = scoreVenue(*o); }));
}
}  // namespace

TROT_COMMAND("venue score", setupScore);
