#pragma once
// The cognition module "Vision": CameraImage (+ CameraPose) in, the four percepts out.
#include <memory>
#include <string>

#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/vision/recognition.hpp"

namespace trot::vision {

struct VisionParameters {
  std::string colorTablePath = "data/colortables/default.ctab";
  // Read CameraPose from the blackboard (its writer is motion's camera-pose module); when false
  // or when the pose is not valid, the fixed pose below is used.
  bool useCameraPose = true;
  float fixedCameraHeightMm = 250.0F;
  float fixedCameraTiltDownDeg = 0.0F;
  RecognitionParameters recognition;
};

// vision.* keys and the stage budget of the module.
void declareVisionConfig(ConfigSchema& schema);
VisionParameters visionParametersFrom(const Config& config);

std::unique_ptr<Module> makeVision(const VisionParameters& parameters);

}  // namespace trot::vision
