// trot motions list [--json] | show NAME --png FILE: the keyframe motion library.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "command_registry.hpp"
#include "trot/motion/motion_file.hpp"
#include "trot/motion/walk_engine.hpp"

namespace {
using namespace trot::motion;

struct Options {
  std::string motionDir;
  std::string robotFile;
  bool json = false;
  std::string name;
  std::string png;
};

MotionLibrary load(const Options& o, RobotModel& model) {
  model = loadRobotModel(o.robotFile.empty() ? defaultRobotModelPath() : o.robotFile);
  return loadMotionLibrary(o.motionDir.empty() ? defaultMotionDir() : o.motionDir, model);
}

void list(const Options& o) {
  RobotModel model;
  const MotionLibrary library = load(o, model);
  if (o.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& m : library.motions())
      out.push_back({{"name", m.name},
                     {"steps", m.totalSteps},
                     {"step_ms", kMotionStepMs},
                     {"interruptible", m.interruptible},
                     {"kind", std::string(categoryName(m.category))}});
    std::cout << out.dump() << std::endl;
    return;
  }
  for (const auto& m : library.motions()) {
    std::cout << m.name << "  " << categoryName(m.category) << "  " << m.totalSteps << " steps ("
              << m.totalSteps * kMotionStepMs << " ms)" << (m.interruptible ? "  interruptible" : "");
    if (m.hasContact) std::cout << "  contact " << m.contactFirst << ".." << m.contactLast;
    std::cout << "\n";
  }
}

// One panel per leg and one for the head, angle over steps, contact phase shaded.
void show(const Options& o) {
  RobotModel model;
  const MotionLibrary library = load(o, model);
  const KeyframeMotion* m = library.find(o.name);
  if (m == nullptr) throw std::runtime_error("no motion named '" + o.name + "' (trot motions list)");
  constexpr int kPanelW = 900;
  constexpr int kPanelH = 150;
  constexpr int kLeft = 60;
  constexpr int kTop = 30;
  const int panels = 5;
  cv::Mat image(kTop + panels * kPanelH + 20, kLeft + kPanelW + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(image, m->name + "  (" + std::to_string(m->totalSteps) + " steps x 5 ms)", {kLeft, 20},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  const JointArray start = WalkEngine(model, WalkParameters{}).standPose();  // as if started from standing
  const char* names[] = {"head", "LF", "RF", "LH", "RH"};
  const cv::Scalar colours[] = {{200, 60, 30}, {30, 140, 30}, {30, 30, 200}};
  const double steps = std::max(1, m->totalSteps - 1);
  for (int p = 0; p < panels; ++p) {
    const int y0 = kTop + p * kPanelH;
    cv::rectangle(image, {kLeft, y0 + 5}, {kLeft + kPanelW, y0 + kPanelH - 5}, {180, 180, 180});
    if (m->hasContact) {
      const int x0 = kLeft + static_cast<int>(kPanelW * m->contactFirst / steps);
      const int x1 = kLeft + static_cast<int>(kPanelW * m->contactLast / steps);
      cv::rectangle(image, {x0, y0 + 6}, {x1, y0 + kPanelH - 6}, {210, 235, 255}, cv::FILLED);
    }
    cv::putText(image, names[p], {5, y0 + kPanelH / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    for (int j = 0; j < 3; ++j) {
      const auto joint = static_cast<std::size_t>(p * 3 + j);
      const auto& spec = model.joint(static_cast<trot::hal::Joint>(joint));
      auto toY = [&](double a) {
        return y0 + kPanelH - 8 - static_cast<int>((a - spec.min) / (spec.max - spec.min) * (kPanelH - 16));
      };
      cv::Point previous;
      for (int s = 0; s < m->totalSteps; ++s) {
        const cv::Point pt(kLeft + static_cast<int>(kPanelW * s / steps), toY(m->poseAt(s, start)[joint]));
        if (s > 0) cv::line(image, previous, pt, colours[j], 2, cv::LINE_AA);
        previous = pt;
      }
    }
  }
  cv::putText(image,
              "blue/green/red: 1st/2nd/3rd joint (tilt,pan,nod | rotator,abductor,knee), scaled to limits; "
              "shaded: contact",
              {kLeft, kTop + panels * kPanelH + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {60, 60, 60}, 1, cv::LINE_AA);
  if (!cv::imwrite(o.png, image)) throw std::runtime_error(o.png + ": cannot write the PNG");
  std::cout << o.png << "\n";
}

void setup(CLI::App& root) {
  auto o = std::make_shared<Options>();
  auto& group = trot::tools::subcommandGroup(root, "motions", "the keyframe motion library (data/motions)");
  auto addCommon = [o](CLI::App* cmd) {
    cmd->add_option("--dir", o->motionDir, "folder of *.motion files (default: data/motions)");
    cmd->add_option("--robot", o->robotFile, "robot model (default: data/robots/ers7.yaml)");
  };
  auto* listCmd = group.add_subcommand("list", "list motions with their durations");
  addCommon(listCmd);
  listCmd->add_flag("--json", o->json, "one JSON array of {name, steps, step_ms, interruptible, kind}");
  listCmd->callback(trot::tools::reportingErrors("trot motions", [o] { list(*o); }));
  auto* showCmd = group.add_subcommand("show", "draw a motion's joint trajectories");
  addCommon(showCmd);
  showCmd->add_option("NAME", o->name, "motion name")->required();
  showCmd->add_option("--png", o->png, "output picture")->required();
  showCmd->callback(trot::tools::reportingErrors("trot motions", [o] { show(*o); }));
}
}  // namespace

TROT_COMMAND("motions", setup);
