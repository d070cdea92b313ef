// trot colortable train: a colour table from labelled images by nearest-neighbour learning,
// scored on held-out images. trot colortable score: a table's accuracy on labelled images.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "colortable_confusion.hpp"
#include "colortable_images.hpp"
#include "command_registry.hpp"
#include "trot/vision/color_learning.hpp"
#include "trot/vision/color_table_file.hpp"

namespace {
using trot::kSymbolicColorCount;
using trot::kSymbolicColorNames;
using trot::SymbolicColor;

nlohmann::json scoreJson(const trot::vision::ColorScore& score) {
  nlohmann::json perColor = nlohmann::json::object();
  for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) {
    if (score.labelled[c] == 0) continue;
    perColor[std::string(kSymbolicColorNames[c])] = {
        {"pixels", score.labelled[c]},
        {"accuracy", score.accuracy(static_cast<SymbolicColor>(c))},
        {"exclusive", static_cast<double>(score.exclusive[c]) / static_cast<double>(score.labelled[c])},
        {"unclassified", static_cast<double>(score.unclassified[c]) / static_cast<double>(score.labelled[c])}};
  }
  return {{"pixels", score.labelledTotal()}, {"accuracy", score.accuracy()}, {"per_color", perColor}};
}

struct TrainOptions {
  std::string images;
  std::string labels;
  std::string output;
  std::string testImages;
  std::string confusionPng;
  bool yuvPng = false;
  bool negatives = false;
  float backgroundRatio = 1.0F;
  int radius = 4;
  float margin = 0.75F;
  unsigned minSamples = 1;
  int holdoutEvery = 5;
  std::vector<float> lightFactors;
  std::vector<std::string> lightColours;
};

int train(const TrainOptions& o) {
  const auto paths = trot::tools::listImages(o.images);
  if (paths.empty()) throw std::runtime_error(o.images + ": no training images (*.png)");
  trot::vision::ColorSamples samples;
  trot::vision::ColorMask lightColours = 0;
  for (const auto& name : o.lightColours) {
    const auto* c = std::find(kSymbolicColorNames.begin() + 1, kSymbolicColorNames.end(), name);
    if (c == kSymbolicColorNames.end()) throw std::runtime_error("--light-colours: no colour named " + name);
    lightColours |= trot::colorBit(static_cast<SymbolicColor>(c - kSymbolicColorNames.begin()));
  }
  samples.setLightFactors(o.lightFactors, lightColours);
  std::vector<std::string> heldOut;
  std::size_t trained = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    // Without a separate test set every Nth image is held out (none when only one image).
    if (o.testImages.empty() && o.holdoutEvery > 0 && paths.size() > 1 &&
        i % static_cast<std::size_t>(o.holdoutEvery) == static_cast<std::size_t>(o.holdoutEvery) - 1) {
      heldOut.push_back(paths[i]);
      continue;
    }
    const auto li = trot::tools::readLabelledImage(paths[i], o.labels, o.yuvPng);
    samples.addImage(li.yuv.data, li.labels.data, li.labels.total(), o.negatives);
    ++trained;
  }
  if (!o.testImages.empty()) heldOut = trot::tools::listImages(o.testImages);
  trot::vision::LearningParameters parameters;
  parameters.radius = o.radius;
  parameters.multiLabelMargin = o.margin;
  parameters.minSamplesPerCell = o.minSamples;
  parameters.backgroundRatio = o.backgroundRatio;
  const trot::vision::ColorTable table = trot::vision::learnColorTable(samples, parameters);
  trot::vision::saveColorTable(o.output, table);

  trot::vision::ColorScore score;
  trot::vision::ColorConfusion confusion;
  for (const auto& path : heldOut) {
    const auto li = trot::tools::readLabelledImage(path, o.testImages.empty() ? o.labels : std::string(), o.yuvPng);
    score.addImage(table, li.yuv.data, li.labels.data, li.labels.total());
    confusion.addImage(table, li.yuv.data, li.labels.data, li.labels.total(), o.negatives);
  }
  if (!heldOut.empty()) std::cerr << trot::tools::confusionText(confusion);
  if (!o.confusionPng.empty()) trot::tools::writeConfusionPng(confusion, o.confusionPng);
  nlohmann::json samplesJson = nlohmann::json::object();
  nlohmann::json cellsJson = nlohmann::json::object();
  for (std::size_t c = 1; c <= kSymbolicColorCount; ++c) {
    samplesJson[std::string(kSymbolicColorNames[c])] = samples.total(static_cast<SymbolicColor>(c));
    std::size_t cells = 0;
    for (std::size_t i = 0; i < trot::vision::ColorTable::kCellCount; ++i)
      if (trot::vision::hasColor(table.cell(i), static_cast<SymbolicColor>(c))) ++cells;
    cellsJson[std::string(kSymbolicColorNames[c])] = cells;
  }
  const nlohmann::json report = {{"table", o.output},
                                 {"training_images", trained},
                                 {"held_out_images", heldOut.size()},
                                 {"radius", o.radius},
                                 {"light_factors", o.lightFactors},
                                 {"light_colours", o.lightColours},
                                 {"multi_label_margin", o.margin},
                                 {"samples", samplesJson},
                                 {"cells", cellsJson},
                                 {"labelled_cells", table.labelledCells()},
                                 {"multi_label_cells", table.multiLabelCells()},
                                 {"negatives", o.negatives},
                                 {"background_ratio", o.backgroundRatio},
                                 {"held_out", scoreJson(score)},
                                 {"confusion", trot::tools::confusionJson(confusion)}};
  std::cout << report.dump() << std::endl;
  return 0;
}

void setupTrain(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "colortable", "colour tables: train, score, label, auto");
  auto* cmd = group.add_subcommand("train", "learn a colour table from labelled images (nearest neighbour)");
  auto o = std::make_shared<TrainOptions>();
  cmd->add_option("--images", o->images, "folder of NAME.png with NAME.labels.png masks")->required();
  cmd->add_option("--labels", o->labels, "folder of the masks (default: the images folder)");
  cmd->add_option("-o,--output", o->output, "colour-table file to write")->required();
  cmd->add_option("--test", o->testImages, "folder of held-out labelled images (default: every Nth image)");
  cmd->add_option("--holdout-every", o->holdoutEvery, "hold out every Nth image when there is no --test (0: none)")
      ->check(CLI::Range(0, 1000));
  cmd->add_flag("--yuv-png", o->yuvPng, "the PNG channels already hold Y, U, V");
  cmd->add_option("--radius", o->radius, "cells (4 levels each) a sample influences")->check(CLI::Range(0, 15));
  cmd->add_option("--margin", o->margin, "cells: colours this much further than the nearest also label a cell")
      ->check(CLI::Range(0.0, 15.0));
  cmd->add_flag("--negatives", o->negatives,
                "unlabelled pixels are background (negative samples), as when every object was painted");
  cmd->add_option("--light-factors", o->lightFactors,
                  "F,F,...: also count each colour sample as under F times the light (Y, U-128, V-128 scaled)")
      ->delimiter(',')
      ->check(CLI::Range(0.05, 4.0));
  cmd->add_option("--light-colours", o->lightColours, "NAME,...: the colours --light-factors scales (default all)")
      ->delimiter(',');
  cmd->add_option("--background-ratio", o->backgroundRatio,
                  "a cell sampled as background too takes a colour only when its samples outnumber the "
                  "background's this many times")
      ->check(CLI::Range(1.0, 100.0));
  cmd->add_option("--confusion", o->confusionPng, "write the held-out confusion table as a PNG here");
  cmd->add_option("--min-samples", o->minSamples, "samples a cell needs before it counts")
      ->check(CLI::Range(1, 1000000));
  cmd->callback(trot::tools::reportingErrors("trot colortable train", [o] { trot::tools::exitCode() = train(*o); }));
}

void setupScore(CLI::App& root) {
  auto& group = trot::tools::subcommandGroup(root, "colortable", "colour tables: train, score, label, auto");
  auto* cmd = group.add_subcommand("score", "accuracy of a colour table on labelled images");
  auto table = std::make_shared<std::string>();
  auto images = std::make_shared<std::string>();
  auto labels = std::make_shared<std::string>();
  auto yuvPng = std::make_shared<bool>(false);
  cmd->add_option("--table", *table, "colour-table file")->required();
  cmd->add_option("--images", *images, "folder of NAME.png with NAME.labels.png masks")->required();
  cmd->add_option("--labels", *labels, "folder of the masks (default: the images folder)");
  cmd->add_flag("--yuv-png", *yuvPng, "the PNG channels already hold Y, U, V");
  cmd->callback(trot::tools::reportingErrors("trot colortable score", [=] {
    trot::vision::ColorTable t;
    trot::vision::loadColorTable(*table, t);
    trot::vision::ColorScore score;
    const auto paths = trot::tools::listImages(*images);
    for (const auto& path : paths) {
      const auto li = trot::tools::readLabelledImage(path, *labels, *yuvPng);
      score.addImage(t, li.yuv.data, li.labels.data, li.labels.total());
    }
    nlohmann::json j = scoreJson(score);
    j["table"] = *table;
    j["images"] = paths.size();
    std::cout << j.dump() << std::endl;
    trot::tools::exitCode() = 0;
  }));
}
}  // namespace

TROT_COMMAND("colortable train", setupTrain);
TROT_COMMAND("colortable score", setupScore);
