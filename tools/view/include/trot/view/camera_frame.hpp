#pragma once
// A robot's camera frame for the page: the picture, the colour class of every pixel and the
// percepts where they lie in the image. Layout (little-endian): u32 n, n bytes of JSON (the
// percept marks), u16 width, u16 height, width*height RGBA, width*height colour classes
// (SymbolicColor codes, 0: none).
#include <memory>
#include <string>

#include "trot/firmware/view_probe.hpp"
#include "trot/framework/config.hpp"
#include "trot/vision/color_table.hpp"

namespace trot::view {

// `table` may be null or empty: every class is then 0.
std::string cameraFrame(const firmware::CameraShot& shot, const vision::ColorTable* table,
                        const firmware::RobotSnapshot& snapshot);

// The colour table a robot with `config` classifies with, for the camera's classes; an empty
// table, and `error` set, when it cannot be read (the view then draws no classes).
std::shared_ptr<const vision::ColorTable> robotColorTable(const Config& config, std::string& error);

}  // namespace trot::view
