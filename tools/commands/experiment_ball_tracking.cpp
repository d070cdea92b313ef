// trot experiment ball-tracking: the simulation behind Fig. 3.7 of Jolly Pochie's report (mean
// error against the number of samples, with and without an obstacle), as CSV and a PNG plot.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "command_registry.hpp"
#include "trot/experiments/ball_experiment.hpp"

namespace {
using trot::worldmodel::BallExperimentRow;
using trot::worldmodel::BallMethod;

cv::Scalar colourOf(BallMethod m) {
  switch (m) {
    case BallMethod::TwoSets:
      return {40, 40, 220};
    case BallMethod::TwoSetsLiteral:
      return {40, 160, 240};
    case BallMethod::PositionOnly:
      return {200, 120, 30};
    case BallMethod::PositionVelocity:
      return {40, 160, 40};
    case BallMethod::Kalman:
      return {90, 90, 90};
  }
  return {0, 0, 0};
}

// One panel: error (mm) against samples on a log axis.
void drawPanel(cv::Mat& image, cv::Rect area, const std::vector<BallExperimentRow>& rows, bool obstacle,
               bool prediction, const std::vector<BallMethod>& methods, int minSamples, int maxSamples) {
  double top = 0.0;
  double reference = 0.0;
  for (const auto& r : rows) {
    if (r.obstacle != obstacle) continue;
    top = std::max(top, prediction ? r.prediction : r.tracking);
    reference = prediction ? r.holdLast : r.raw;
  }
  top = std::max(top, reference) * 1.1 + 1.0;
  const cv::Rect plot(area.x + 60, area.y + 30, area.width - 80, area.height - 70);
  cv::rectangle(image, plot, {0, 0, 0}, 1);
  const double lx0 = std::log10(minSamples), lx1 = std::log10(maxSamples);
  auto px = [&](double samples) {
    return plot.x + static_cast<int>((std::log10(samples) - lx0) / (lx1 - lx0) * plot.width);
  };
  auto py = [&](double error) { return plot.y + plot.height - static_cast<int>(error / top * plot.height); };
  for (const int s : {10, 20, 50, 100, 150, 200, 500, 1000}) {
    if (s < minSamples || s > maxSamples) continue;
    cv::line(image, {px(s), plot.y + plot.height}, {px(s), plot.y + plot.height + 5}, {0, 0, 0});
    cv::putText(image, std::to_string(s), {px(s) - 10, plot.y + plot.height + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                {0, 0, 0});
  }
  for (int k = 0; k <= 4; ++k) {
    const double e = top * k / 4.0;
    cv::putText(image, std::to_string(static_cast<int>(e)), {plot.x - 45, py(e) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                {0, 0, 0});
  }
  for (int x = plot.x; x < plot.x + plot.width; x += 12)
    cv::line(image, {x, py(reference)}, {std::min(x + 6, plot.x + plot.width), py(reference)}, {0, 0, 0}, 1);
  const std::string title = std::string(obstacle ? "with obstacle" : "without obstacle") +
                            (prediction ? ": unseen frames (prediction)" : ": seen stretch (tracking)");
  cv::putText(image, title, {plot.x, area.y + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0});
  cv::putText(image, prediction ? "- - hold last observation" : "- - raw observations",
              {plot.x + plot.width - 190, plot.y + 15}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0});
  int legend = 0;
  for (const BallMethod m : methods) {
    std::vector<cv::Point> points;
    for (const auto& r : rows)
      if (r.obstacle == obstacle && r.method == m)
        points.emplace_back(px(r.samples), py(prediction ? r.prediction : r.tracking));
    if (m == BallMethod::Kalman && points.size() == 1) {
      const int y = points.front().y;
      cv::line(image, {plot.x, y}, {plot.x + plot.width, y}, colourOf(m), 1);
    } else {
      for (std::size_t i = 1; i < points.size(); ++i) cv::line(image, points[i - 1], points[i], colourOf(m), 2);
      for (const auto& p : points) cv::circle(image, p, 3, colourOf(m), cv::FILLED);
    }
    cv::putText(image, std::string(trot::worldmodel::ballMethodName(m)), {plot.x + 10, plot.y + 15 + 15 * legend++},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, colourOf(m));
  }
}

void setup(CLI::App& root) {
  CLI::App& group = trot::tools::subcommandGroup(root, "experiment", "reproduce the papers' experiments");
  auto* cmd = group.add_subcommand("ball-tracking",
                                   "Fig. 3.7 of Jolly Pochie: ball tracking error against the number of samples");
  auto spec = std::make_shared<trot::worldmodel::BallExperimentSpec>();
  auto outDir = std::make_shared<std::string>("results/ball-tracking");
  cmd->add_option("--trials", spec->trials, "trials per point (report: 5)")->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", spec->seed, "random seed");
  cmd->add_option("--samples", spec->sampleCounts, "sample counts to try")->check(CLI::Range(1, 100000));
  cmd->add_option("--out", *outDir, "folder for ball_tracking.csv and ball_tracking.png");
  cmd->callback(trot::tools::reportingErrors("trot experiment ball-tracking", [spec, outDir] {
    std::sort(spec->sampleCounts.begin(), spec->sampleCounts.end());
    const auto rows = trot::worldmodel::runBallExperiment(*spec);
    const std::string csv = trot::worldmodel::ballExperimentCsv(rows);
    std::filesystem::create_directories(*outDir);
    const std::string csvPath = *outDir + "/ball_tracking.csv";
    const std::string pngPath = *outDir + "/ball_tracking.png";
    std::ofstream(csvPath) << csv;
    cv::Mat image(760, 1200, CV_8UC3, cv::Scalar(255, 255, 255));
    const int lo = spec->sampleCounts.front(), hi = std::max(spec->sampleCounts.back(), lo + 1);
    for (int column = 0; column < 2; ++column)
      for (int row = 0; row < 2; ++row)
        drawPanel(image, cv::Rect(column * 600, row * 380, 600, 380), rows, column == 1, row == 1, spec->methods, lo,
                  hi);
    if (!cv::imwrite(pngPath, image)) throw std::runtime_error(pngPath + ": cannot write");
    std::cout << csv << "wrote " << csvPath << " and " << pngPath << "\n";
    trot::tools::exitCode() = 0;
  }));
}
}  // namespace

TROT_COMMAND("experiment-ball-tracking", setup);
