// trot colortable auto: the fully automatic pipeline. Renders simulator frames under varied
// light, learns a table from their ground-truth labels, then scores the table and the whole
// vision on other frames (another seed stream, so training never saw them) under the default
// and a darker light: colour accuracy, ball recall and false balls, ball distance error, beacon
// and goal recall. Training frames can be kept as a PNG + labels folder for `train`/`label`.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "colortable_images.hpp"
#include "command_registry.hpp"
#include "sim_frames.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/util/rng.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_learning.hpp"
#include "trot/vision/color_table_file.hpp"
#include "trot/vision/recognition.hpp"

namespace {
constexpr double kPi = std::numbers::pi;

struct AutoOptions {
  std::string output;
  std::string field;
  std::string keepDir;
  std::string dumpDir;
  std::string ballCsv;
  std::string scoreTable;
  int trainFrames = 200;
  int testFrames = 500;
  std::uint64_t seed = 1;
  double darkLight = 0.65;
  int radius = 4;
  float margin = 0.75F;
};

using Frame = trot::tools::SimFrame;
using trot::tools::randomFrame;
using trot::tools::toYuv;

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

std::vector<double> absolute(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  return v;
}

using trot::tools::displayColor;
using trot::tools::displayMask;

// Camera picture | table classification | simulator labels, 3x, with the true ball (green
// circle), the ball found (red circle) and every orange blob's box (cyan), plus the reasons.
void dumpFrame(const std::string& dir, const std::string& name, const Frame& f, const trot::vision::ColorTable& table,
               const trot::vision::Segmenter& segmenter, const trot::vision::VisionResult& result,
               const trot::sim::VisibleObject* ball, double radiusPx, const std::string& note) {
  const int w = f.view.width, h = f.view.height;
  constexpr int kScale = 3;
  cv::Mat row = trot::tools::classificationStrip(f.yuyv.data(), f.labels.data(), w, h, table, kScale);
  for (int panel = 0; panel < 3; ++panel) {
    const int ox = panel * w * kScale;
    for (std::size_t r = 0; r < segmenter.colorBlobCount(trot::SymbolicColor::Orange) && r < 6; ++r) {
      const auto& b = segmenter.colorBlob(trot::SymbolicColor::Orange, r);
      cv::rectangle(row, {ox + b.x0 * kScale, b.y0 * kScale}, {ox + (b.x1 + 1) * kScale - 1, (b.y1 + 1) * kScale - 1},
                    {255, 255, 0}, 1);
    }
    if (ball != nullptr)
      cv::circle(row, {ox + static_cast<int>(ball->u * kScale), static_cast<int>(ball->v * kScale)},
                 std::max(2, static_cast<int>(radiusPx * kScale)), {0, 255, 0}, 1);
    if (result.ball.seen)
      cv::circle(row,
                 {ox + static_cast<int>((result.ball.centerPx.x + 0.5F) * kScale),
                  static_cast<int>((result.ball.centerPx.y + 0.5F) * kScale)},
                 std::max(2, static_cast<int>(result.ball.diameterPx / 2.0F * kScale)), {0, 0, 255}, 1);
  }
  std::string text = note;
  for (const auto r : result.ballRejections) text += std::string(" ") + trot::vision::ballRejectionName(r);
  cv::putText(row, text, {4, h * kScale - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {255, 255, 255}, 1);
  cv::imwrite((std::filesystem::path(dir) / (name + ".png")).string(), row);
}

nlohmann::json evaluate(const AutoOptions& o, const trot::FieldModel& field, const trot::vision::ColorTable& table,
                        double light, std::uint64_t stream) {
  trot::Rng rng = trot::Rng::stream(o.seed, stream);
  trot::sim::Renderer renderer(field, trot::sim::RenderOptions{}, o.seed ^ stream);
  trot::vision::RecognitionParameters parameters;
  trot::vision::applyField(field, parameters);
  trot::vision::Segmenter segmenter;
  trot::vision::Recognizer recognizer(parameters);
  trot::vision::VisionResult result;
  trot::vision::ColorScore colors;
  int ballEligible = 0, ballFound = 0, falseBallFrames = 0;
  int beaconEligible = 0, beaconFound = 0, falseBeacons = 0;
  int goalEligible = 0, goalFound = 0, falseGoals = 0;
  std::vector<double> distanceErrors;
  std::vector<double> beaconDistanceErrors;  // signed, relative to the distance to the beacon's axis
  int postEligible = 0, postFound = 0, falsePosts = 0, postsReported = 0, postsOffBy3 = 0;
  std::vector<double> postBearingErrors, postDistanceErrors;
  std::uint64_t backgroundPixels = 0, backgroundColoured = 0;  // unlabelled (hall, sky) pixels given a colour
  std::FILE* csv = nullptr;
  if (!o.ballCsv.empty()) {
    const std::string path = o.ballCsv + "." + std::to_string(static_cast<int>(std::lround(light * 100))) + ".csv";
    csv = std::fopen(path.c_str(), "w");
    if (csv == nullptr) throw std::runtime_error(path + ": cannot write");
    std::fprintf(csv, "frame,true_mm,seen_mm,true_diameter_px,diameter_px,w,h,three_point,fill,row\n");
  }
  std::map<std::string, int> missReasons;  // eligible balls not found: why (first candidate's verdict)
  if (!o.dumpDir.empty()) std::filesystem::create_directories(o.dumpDir);
  Frame f;
  for (int i = 0; i < o.testFrames; ++i) {
    randomFrame(rng, field, renderer, light, f);
    const auto yuv = toYuv(f);
    colors.addImage(table, yuv.data(), f.labels.data(), f.labels.size());
    for (std::size_t p = 0; p < f.labels.size(); ++p)
      if (f.labels[p] == 0) {
        ++backgroundPixels;
        if (table.lookup(yuv[p * 3], yuv[p * 3 + 1], yuv[p * 3 + 2]) != 0) ++backgroundColoured;
      }
    const float height = static_cast<float>(f.view.position[2]);
    trot::vision::CameraModel camera(trot::vision::CameraIntrinsics{f.view.width, f.view.height},
                                     trot::vision::cameraPoseFromAngles(height, static_cast<float>(f.pitch), 0.0F));
    segmenter.segment(f.yuyv.data(), f.view.width, f.view.height, table, trot::vision::skyLineRow(camera, parameters));
    recognizer.recognize(segmenter, f.yuyv.data(), table, camera, result);
    const trot::tools::FrameTruth truth = trot::tools::frameTruth(f, field);
    const double trueDistance = truth.ballDistanceMm;
    const trot::sim::VisibleObject* ball = truth.ball;
    const double radiusPx = truth.ballRadiusPx;
    const bool eligible = truth.ballEligible;
    const bool matches =
        result.ball.seen && trot::tools::ballMatches(truth, result.ball.centerPx.x + 0.5, result.ball.centerPx.y + 0.5);
    if (eligible) {
      ++ballEligible;
      if (matches) ++ballFound;
    }
    if ((eligible && !matches) || (result.ball.seen && !matches)) {
      std::string why;
      if (result.ball.seen)
        why = eligible ? "off_target" : "false_ball";
      else if (result.ballRejections.empty())
        why = "no_orange_blob";
      else
        why = trot::vision::ballRejectionName(result.ballRejections[0]);
      ++missReasons[why];
      if (!o.dumpDir.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "light%03d_frame%04d_%s", static_cast<int>(std::lround(light * 100)), i,
                      why.c_str());
        char note[96];
        std::snprintf(note, sizeof note, "d=%.0fmm r=%.1fpx px=%d", trueDistance, radiusPx,
                      ball != nullptr ? ball->pixels : 0);
        dumpFrame(o.dumpDir, name, f, table, segmenter, result, ball, radiusPx, note);
      }
    }
    if (matches) distanceErrors.push_back(std::abs(result.ball.distanceMm - trueDistance) / trueDistance);
    if (matches && csv != nullptr && !result.objects.empty()) {
      const auto& b = result.objects[0];
      std::fprintf(csv, "%d,%.1f,%.1f,%.2f,%.2f,%d,%d,%d,%.3f,%.1f\n", i, trueDistance,
                   static_cast<double>(result.ball.distanceMm), 2.0 * radiusPx,
                   static_cast<double>(result.ball.diameterPx), b.w, b.h, b.threePointCircle ? 1 : 0,
                   static_cast<double>(b.confidence), static_cast<double>(result.ball.centerPx.y));
    }
    if (result.ball.seen && !matches) ++falseBallFrames;
    for (const auto& l : result.landmarks.landmarks) {
      // Seen while only partly in view is no false positive.
      if (l.type == trot::LandmarkType::Beacon && !truth.beaconAnywhere[static_cast<std::size_t>(l.id)]) ++falseBeacons;
      if (l.type == trot::LandmarkType::GoalCenter && !truth.goalAnywhere[static_cast<std::size_t>(l.id)]) ++falseGoals;
    }
    // Goal posts: eligible when the goal is in view and the post from its foot to its top lies
    // inside the image; found when a post landmark of that goal and side is reported.
    const auto toRobot = [&](double x, double y, double& rx, double& ry) {
      const double ex = x - f.view.position[0], ey = y - f.view.position[1];
      rx = std::cos(-f.yaw) * ex - std::sin(-f.yaw) * ey;
      ry = std::sin(-f.yaw) * ex + std::cos(-f.yaw) * ey;
    };
    for (int g = 0; g < 2; ++g) {
      const auto& goal = field.goals[static_cast<std::size_t>(g)];
      for (int side = 0; side < 2; ++side) {
        const trot::Vec2 post = side == 0 ? goal.leftPost() : goal.rightPost();
        const auto type = side == 0 ? trot::LandmarkType::GoalPostLeft : trot::LandmarkType::GoalPostRight;
        double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
        const bool postEligibleHere = truth.goalEligible[static_cast<std::size_t>(g)] &&
                                      trot::sim::project(f.view, {post.x, post.y, 0.0}, u0, v0) &&
                                      trot::sim::project(f.view, {post.x, post.y, goal.height}, u1, v1) && u0 >= 3 &&
                                      u0 <= f.view.width - 3 && v0 < f.view.height - 2 && v1 >= 0;
        const trot::Landmark* seen = nullptr;
        for (const auto& l : result.landmarks.landmarks)
          if (l.type == type && l.id == g) seen = &l;
        if (postEligibleHere) ++postEligible;
        if (seen == nullptr) continue;
        ++postsReported;
        double rx = 0, ry = 0;
        toRobot(post.x, post.y, rx, ry);
        const double bearingError = std::abs(std::remainder(seen->bearing - std::atan2(ry, rx), 2.0 * kPi));
        if (postEligibleHere && bearingError <= 10.0 * kPi / 180.0) ++postFound;  // found: within 10 degrees
        if (bearingError > 10.0 * kPi / 180.0 && std::getenv("TROT_AUTO_DEBUG_POSTS") != nullptr)
          std::fprintf(stderr,
                       "post frame %d goal %d side %d eligible %d seen %.1f deg %.0f mm truth %.1f deg %.0f mm u0 %.1f "
                       "v0 %.1f\n",
                       i, g, side, postEligibleHere ? 1 : 0, seen->bearing * 180.0 / kPi,
                       static_cast<double>(seen->distanceMm), std::atan2(ry, rx) * 180.0 / kPi, std::hypot(rx, ry), u0,
                       v0);
        if (bearingError > 10.0 * kPi / 180.0 && !o.dumpDir.empty()) {
          char name[64];
          std::snprintf(name, sizeof name, "light%03d_frame%04d_post%d%s", static_cast<int>(std::lround(light * 100)),
                        i, g, side == 0 ? "left" : "right");
          char note[96];
          std::snprintf(note, sizeof note, "post seen %.1f deg, truth %.1f deg", seen->bearing * 180.0 / kPi,
                        std::atan2(ry, rx) * 180.0 / kPi);
          dumpFrame(o.dumpDir, name, f, table, segmenter, result, ball, radiusPx, note);
        }
        // Over 3 degrees but within 10 is mostly a back corner or the other post taken for it: a
        // post's own bearing error is a fraction of a degree.
        if (bearingError > 3.0 * kPi / 180.0) ++postsOffBy3;
        if (bearingError > 10.0 * kPi / 180.0)
          ++falsePosts;  // off by more than 10 degrees: the wrong thing
        else {
          postBearingErrors.push_back(bearingError * 180.0 / kPi);
          postDistanceErrors.push_back(std::abs(seen->distanceMm - std::hypot(rx, ry)) / std::hypot(rx, ry));
        }
      }
    }
    for (int b = 0; b < 8; ++b) {
      if (!truth.beaconEligible[static_cast<std::size_t>(b)]) continue;
      ++beaconEligible;
      for (const auto& l : result.landmarks.landmarks) {
        if (l.type != trot::LandmarkType::Beacon || l.id != b) continue;
        ++beaconFound;
        const trot::Vec2 axis = field.beacons[static_cast<std::size_t>(b)].position;
        double rx = 0, ry = 0;
        toRobot(axis.x, axis.y, rx, ry);
        beaconDistanceErrors.push_back((static_cast<double>(l.distanceMm) - std::hypot(rx, ry)) / std::hypot(rx, ry));
      }
    }
    for (int g = 0; g < 2; ++g) {
      if (!truth.goalEligible[static_cast<std::size_t>(g)]) continue;
      ++goalEligible;
      for (const auto& l : result.landmarks.landmarks)
        if (l.type == trot::LandmarkType::GoalCenter && l.id == g) ++goalFound;
    }
  }
  if (csv != nullptr) std::fclose(csv);
  const auto ratio = [](int a, int b) { return b == 0 ? std::nan("") : static_cast<double>(a) / b; };
  return {
      {"light", light},
      {"frames", o.testFrames},
      {"color_accuracy", colors.accuracy()},
      {"background_coloured",
       backgroundPixels == 0 ? 0.0 : static_cast<double>(backgroundColoured) / static_cast<double>(backgroundPixels)},
      {"ball_eligible_frames", ballEligible},
      {"ball_recall", ratio(ballFound, ballEligible)},
      {"false_ball_frame_rate", ratio(falseBallFrames, o.testFrames)},
      {"ball_distance_error_median", median(distanceErrors)},
      {"beacon_eligible", beaconEligible},
      {"beacon_recall", ratio(beaconFound, beaconEligible)},
      {"beacon_distance_error_median", median(absolute(beaconDistanceErrors))},
      {"beacon_distance_bias_median", median(beaconDistanceErrors)},
      {"false_beacons", falseBeacons},
      {"goal_eligible", goalEligible},
      {"goal_recall", ratio(goalFound, goalEligible)},
      {"false_goals", falseGoals},
      {"post_eligible", postEligible},
      {"post_recall", ratio(postFound, postEligible)},
      {"posts_reported", postsReported},
      {"posts_off_by_over_10deg", falsePosts},
      {"posts_off_by_over_3deg", postsOffBy3},
      {"post_bearing_error_median_deg", median(postBearingErrors)},
      {"post_distance_error_median", median(postDistanceErrors)},
      {"ball_misses", missReasons}};
}

int runAuto(const AutoOptions& o) {
  const trot::FieldModel field = trot::loadField(o.field.empty() ? trot::defaultFieldPath() : o.field);
  trot::Rng rng = trot::Rng::stream(o.seed, 1);
  trot::sim::Renderer renderer(field, trot::sim::RenderOptions{}, o.seed);
  trot::vision::ColorSamples samples;
  if (!o.keepDir.empty()) std::filesystem::create_directories(o.keepDir);
  Frame f;
  for (int i = 0; i < o.trainFrames; ++i) {
    const double light = rng.uniform(std::min(o.darkLight, 1.0), 1.0);
    randomFrame(rng, field, renderer, light, f);
    const auto yuv = toYuv(f);
    samples.addImage(yuv.data(), f.labels.data(), f.labels.size(), true);
    if (!o.keepDir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame%04d", i);
      const cv::Mat yuvMat(f.view.height, f.view.width, CV_8UC3, const_cast<std::uint8_t*>(yuv.data()));
      const cv::Mat labelMat(f.view.height, f.view.width, CV_8UC1, f.labels.data());
      const auto base = std::filesystem::path(o.keepDir) / name;
      cv::imwrite(base.string() + ".png", yuvMat);
      cv::imwrite(base.string() + ".labels.png", labelMat);
    }
  }
  trot::vision::LearningParameters parameters;
  parameters.radius = o.radius;
  parameters.multiLabelMargin = o.margin;
  const trot::vision::ColorTable table = trot::vision::learnColorTable(samples, parameters);
  trot::vision::ColorTable scored = table;
  if (!o.scoreTable.empty())
    trot::vision::loadColorTable(o.scoreTable, scored);  // score this one instead
  else
    trot::vision::saveColorTable(o.output, table);
  const nlohmann::json report = {{"table", o.output},
                                 {"seed", o.seed},
                                 {"training_frames", o.trainFrames},
                                 {"labelled_cells", table.labelledCells()},
                                 {"multi_label_cells", table.multiLabelCells()},
                                 {"scored_table", o.scoreTable.empty() ? o.output : o.scoreTable},
                                 {"default_light", evaluate(o, field, scored, 1.0, 2)},
                                 {"dark_light", evaluate(o, field, scored, o.darkLight, 3)}};
  std::cout << report.dump() << std::endl;
  return 0;
}

void setup(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "colortable", "colour tables: train, score, label, auto");
  auto* cmd = group.add_subcommand("auto", "train on simulator frames and score the vision on unseen ones");
  auto o = std::make_shared<AutoOptions>();
  cmd->add_option("-o,--output", o->output, "colour-table file to write")->required();
  cmd->add_option("--field", o->field, "field file (default data/fields/fll2006.yaml)");
  cmd->add_option("--keep", o->keepDir,
                  "also write the training frames here as NAME.png (--yuv-png) + NAME.labels.png");
  cmd->add_option("--score-table", o->scoreTable,
                  "score this table instead of the one learnt (which is then not written)");
  cmd->add_option("--dump", o->dumpDir,
                  "write an overlay PNG (camera | table | labels) of every missed or false ball here");
  cmd->add_option("--ball-csv", o->ballCsv, "write every ball found to PREFIX.<light%>.csv (truth and estimate)");
  cmd->add_option("--train-frames", o->trainFrames, "frames to learn from")->check(CLI::Range(1, 100000));
  cmd->add_option("--test-frames", o->testFrames, "frames to score under each light")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "run seed (training and test frames come from different streams)");
  cmd->add_option("--dark", o->darkLight, "light factor of the darker test and the darkest training frames")
      ->check(CLI::Range(0.1, 1.0));
  cmd->add_option("--radius", o->radius, "learning radius in cells")->check(CLI::Range(0, 15));
  cmd->add_option("--margin", o->margin, "multi-label margin in cells")->check(CLI::Range(0.0, 15.0));
  cmd->callback(trot::tools::reportingErrors("trot colortable auto", [o] { trot::tools::exitCode() = runAuto(*o); }));
}
}  // namespace

TROT_COMMAND("colortable auto", setup);
