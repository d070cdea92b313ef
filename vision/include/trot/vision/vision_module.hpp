#pragma once
// The cognition module "Vision": CameraImage (+ CameraPose) in, the four percepts out.
#include <memory>
#include <string>

#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"
#include "trot/vision/recognition.hpp"

namespace trot::vision {

inline constexpr char kDefaultColorTable[] = "colortables/default.ctab";

// The module's configurable parameters (docs/parameters.md#vision). Without a valid CameraPose
// (or with use_camera_pose false) the fixed pose is used. With a dim table the module also reads
// ImageSummary and picks the table per frame (LightTableSwitch).
#define TROT_VISION_PARAMETERS(P)                                                                                   \
  P(param::DataFile<kDefaultColorTable>, colorTablePath, "vision.color_table", "", (), "",                          \
    "colour-table file, as `trot colortable train` writes it (empty: colortables/default.ctab in the data folder)") \
  P(param::Bool, allowNoColorTable, "vision.allow_no_color_table", false, (), "",                                   \
    "start without a colour table (degraded: no percepts, `--stats` vision.table_loaded false); else a missing or " \
    "broken table stops the start")                                                                                 \
  P(param::Bool, useCameraPose, "vision.use_camera_pose", true, (), "",                                             \
    "take the camera pose from CameraPose (motion's camera-pose provider); false: the fixed pose")                  \
  P(param::Float, fixedCameraHeightMm, "vision.fixed_camera_height_mm", 250.0, (50.0, 1000.0), "mm",                \
    "camera height above the ground in the fixed pose")                                                             \
  P(param::Float, fixedCameraTiltDownDeg, "vision.fixed_camera_tilt_down_deg", 0.0, (-90.0, 90.0), "deg",           \
    "camera pitch below level in the fixed pose")                                                                   \
  P(param::Text, dimColorTablePath, "vision.dim_color_table", "", (), "",                                           \
    "a second colour table, learnt under dim light, taken while the image's mean luma is low (empty: one table)")   \
  P(param::Float, dimLumaBelow, "vision.dim_luma_below", 0.0, (0.0, 255.0), "",                                     \
    "mean luma (ImageSummary.meanY) under which frames count towards the dim table")                                \
  P(param::Float, normalLumaAbove, "vision.normal_luma_above", 0.0, (0.0, 255.0), "",                               \
    "mean luma over which frames count back towards vision.color_table; above vision.dim_luma_below (hysteresis)")  \
  P(param::Int, lightSwitchFrames, "vision.light_switch_frames", 3, (1, 1000), "frames",                            \
    "consecutive frames beyond a luma threshold before the table changes")

struct VisionParameters {
  TROT_PARAMETERS(VisionParameters, TROT_VISION_PARAMETERS)
  RecognitionParameters recognition;
};

// Declares the vision.* keys.
void declareVisionConfig(ConfigSchema& schema);
VisionParameters visionParametersFrom(const Config& config);

std::unique_ptr<Module> makeVision(const VisionParameters& parameters);

}  // namespace trot::vision
