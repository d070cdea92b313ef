#pragma once
// Simulator frames with their ground truth, for learning and scoring colour tables (`trot
// colortable auto`, `trot venue render`): a random scene seen by a camera somewhere on the
// field, under a light factor, and what of it the vision should find.
#include <array>
#include <cstdint>
#include <vector>

#include "trot/framework/field_model.hpp"
#include "trot/sim/renderer.hpp"
#include "trot/util/rng.hpp"

namespace trot::tools {

struct SimFrame {
  std::vector<std::uint8_t> yuyv;
  std::vector<std::uint8_t> labels;
  trot::sim::VisibleObjects visible;
  trot::sim::CameraView view;
  double yaw = 0.0;
  double pitch = 0.0;
  double light = 1.0;
  trot::sim::Scene scene;
};

// A random scene seen by a robot somewhere on the field; most of the time the ball lies in
// front of it, so that near and far, whole and cut balls all occur. Less light (`light` < 1)
// scales luma and chroma alike.
void randomFrame(Rng& rng, const FieldModel& field, trot::sim::Renderer& renderer, double light, SimFrame& f);

// Y, U, V per pixel from YUYV (a pair's pixels share U and V).
std::vector<std::uint8_t> toYuv(const SimFrame& f);

// What the vision should find in a frame, and where.
struct FrameTruth {
  const trot::sim::VisibleObject* ball = nullptr;  // the ball's visible object, when any of it is in view
  double ballDistanceMm = 0.0;                     // on the ground, from below the camera
  double ballRadiusPx = 0.0;                       // the ball's apparent radius at its distance, on the axis
  // The ball's diameter in the image: the mean of its silhouette's horizontal and vertical chords
  // through the projected centre (off the optical axis the silhouette is stretched); 0 when its
  // centre is not in front of the camera.
  double ballImageDiameterPx = 0.0;
  bool ballEligible = false;             // at least half in view, within 3 m
  std::array<bool, 8> beaconEligible{};  // bands and base in view, not mostly hidden
  std::array<bool, 8> beaconAnywhere{};  // any of it in view
  std::array<bool, 2> goalEligible{};    // at least 150 px in view
  std::array<bool, 2> goalAnywhere{};
};
FrameTruth frameTruth(const SimFrame& f, const FieldModel& field);

// Whether a ball found at pixel (u, v) (pixel-centre coordinates) is the true ball.
bool ballMatches(const FrameTruth& t, double u, double v);

}  // namespace trot::tools
