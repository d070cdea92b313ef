#pragma once
// A per-pixel reference of the simulator renderer's ray and shading maths, written from the model
// renderer.hpp describes rather than from its per-row code: one ray per pixel in double, the
// carpet (10 mm cells, white on lines, the hall lighting sampled every 50 mm), the ball lit from
// above, and the YUYV shading with the [1 2 1] blur. It draws no goals, beacons or robots and no
// sensor noise; the golden images (tests/data/renderer/) cover those.
// tests/unit/sim/renderer_reference_test.cpp compares the renderer with it pixel by pixel, and
// bench/sim renders the same view with both to measure the per-row renderer's speed-up.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "trot/sim/renderer.hpp"

namespace trot::sim::reference {

using V3 = std::array<double, 3>;

// One frame: YUYV, labels and the objects in view, sized for the camera.
struct Image {
  explicit Image(const CameraView& camera)
      : width(camera.width),
        height(camera.height),
        yuyv(static_cast<std::size_t>(width * height) * 2),
        labels(static_cast<std::size_t>(width * height)) {}
  int width;
  int height;
  std::vector<std::uint8_t> yuyv;
  std::vector<std::uint8_t> labels;
  VisibleObjects visible;
  std::uint8_t label(int u, int v) const { return labels[static_cast<std::size_t>(v * width + u)]; }
  std::uint8_t luma(int u, int v) const { return yuyv[static_cast<std::size_t>(v * width + u) * 2]; }
};

inline void render(Renderer& renderer, const Scene& scene, const CameraView& camera, Image& image) {
  renderer.render(scene, camera, image.yuyv.data(), image.labels.data(), image.visible);
}

// What a pixel shows: its colour class and the quantised light on it (steps of 1/64), and whether a
// float computation of the same ray may fall on the other side of an edge (a cell's border, the
// ball's rim, a step of the light), where either answer is right.
struct Pixel {
  SymbolicColor colour = SymbolicColor::None;
  int light = 64;
  bool ambiguous = false;
};

class PixelReference {
 public:
  static constexpr double kCellMm = 10.0;  // the carpet's colour
  static constexpr int kLightCells = 5;    // the ground's light is sampled once per 5 x 5 cells
  static constexpr double kLightSteps = 64.0;

  PixelReference(const FieldModel& field, double lightingVariation)
      : field_(field),
        lines_(field.lines()),
        variation_(lightingVariation),
        extX_(field.halfLength() + field.fringeEnd),
        extY_(field.halfWidth() + field.fringeSide),
        cellsX_(static_cast<int>(std::ceil(2.0 * extX_ / kCellMm))),
        cellsY_(static_cast<int>(std::ceil(2.0 * extY_ / kCellMm))) {}

  // The ray through the centre of pixel (u, v) (not normalised), in the field frame.
  static V3 ray(const CameraView& camera, int u, int v) {
    const double fx = camera.width / 2.0 / std::tan(camera.fovX / 2.0);
    const double fy = camera.height / 2.0 / std::tan(camera.fovY / 2.0);
    const V3 c{1.0, -(u + 0.5 - camera.width / 2.0) / fx, -(v + 0.5 - camera.height / 2.0) / fy};
    const auto& r = camera.rotation;
    return {r[0] * c[0] + r[1] * c[1] + r[2] * c[2], r[3] * c[0] + r[4] * c[1] + r[5] * c[2],
            r[6] * c[0] + r[7] * c[1] + r[8] * c[2]};
  }

  // The pixel whose ray is `d`: the ball (centre `ball`, when there is one) if it is hit before
  // the ground, else the carpet, the floor beyond it, or above the horizon the hall's wall.
  Pixel trace(const CameraView& camera, const V3& d, const std::optional<V3>& ball) const {
    const V3& o = camera.position;
    Pixel ground = carpet(o, d);
    const double groundT = d[2] < 0.0 ? -o[2] / d[2] : HUGE_VAL;
    if (!ball) return ground;
    const double r = field_.ballDiameter / 2.0;
    const V3 e{o[0] - (*ball)[0], o[1] - (*ball)[1], o[2] - (*ball)[2]};
    const double b = e[0] * d[0] + e[1] * d[1] + e[2] * d[2];
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double disc = b * b - dd * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2] - r * r);
    const bool nearRim = std::abs(disc) < 1e-6 * b * b;
    if (disc < 0.0) {
      ground.ambiguous = ground.ambiguous || nearRim;
      return ground;
    }
    const double t = (-b - std::sqrt(disc)) / dd;
    if (t <= 0.0 || t >= groundT) {
      ground.ambiguous = ground.ambiguous || nearRim || std::abs(t - groundT) < 1e-4 * groundT;
      return ground;
    }
    // Light from above and a little behind the camera: the ball's top is bright, its base dark.
    const double nx = (e[0] + t * d[0]) / r, ny = (e[1] + t * d[1]) / r, nz = (e[2] + t * d[2]) / r;
    const double lambert = std::max(0.0, 0.25 * nx + 0.15 * ny + 0.95 * nz);
    Pixel hit{SymbolicColor::Orange, 0, nearRim || std::abs(t - groundT) < 1e-4 * groundT};
    quantise((0.55 + 0.5 * lambert) * lightUnder((*ball)[0], (*ball)[1]), hit);
    return hit;
  }

  // The hall's lighting at the centre of carpet cell (i, j): brightest over the field's centre,
  // dimmer by `variation` towards the corners and the goals.
  double cellLight(int i, int j) const {
    const double x = -extX_ + (i + 0.5) * kCellMm, y = -extY_ + (j + 0.5) * kCellMm;
    return 1.0 - variation_ * (0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(x / extX_, -1.0, 1.0)) *
                                         std::cos(0.5 * std::numbers::pi * std::clamp(y / extY_, -1.0, 1.0)));
  }

 private:
  Pixel carpet(const V3& o, const V3& d) const {
    Pixel p;
    if (!(d[2] < 0.0)) {  // the hall's wall, at full light
      p.ambiguous = d[2] < 1e-6;
      quantise(1.0, p);
      return p;
    }
    const double t = -o[2] / d[2];
    const double ci = (o[0] + t * d[0] + extX_) / kCellMm, cj = (o[1] + t * d[1] + extY_) / kCellMm;
    // Where float and double rounding may disagree: near a cell's border, by float's precision
    // on the ground point's distance (in cells), which grows as the ray flattens.
    const double flat = std::hypot(d[0], d[1], d[2]) / -d[2];
    const double slack = 1e-4 + 3e-7 * (t * std::hypot(d[0], d[1]) / kCellMm) * (1.0 + flat);
    const auto onBorder = [slack](double c) { return std::abs(c - std::round(c)) < slack; };
    p.ambiguous = d[2] > -1e-6 || onBorder(ci) || onBorder(cj);
    if (!(ci >= 0.0 && cj >= 0.0 && ci < cellsX_ && cj < cellsY_)) {  // the floor beyond the carpet
      quantise(1.0 - variation_, p);
      return p;
    }
    const int i = static_cast<int>(ci), j = static_cast<int>(cj);
    p.colour = carpetColour(field_, lines_, -extX_ + (i + 0.5) * kCellMm, -extY_ + (j + 0.5) * kCellMm);
    const auto sample = [](int cell, int cells) {
      return std::min(cell / kLightCells * kLightCells + kLightCells / 2, cells - 1);
    };
    quantise(cellLight(sample(i, cellsX_), sample(j, cellsY_)), p);
    return p;
  }

  // The light under a solid: that of the carpet cell below its centre (the carpet's edge beyond it).
  double lightUnder(double x, double y) const {
    const auto cell = [](double at, double ext, int cells) {
      return static_cast<int>(std::clamp((at + ext) / kCellMm, 0.0, static_cast<double>(cells - 1)));
    };
    return cellLight(cell(x, extX_, cellsX_), cell(y, extY_, cellsY_));
  }

  // Light in steps of 1/64, rounded to the nearest; a value within float rounding of half a
  // step is ambiguous.
  static void quantise(double light, Pixel& p) {
    const double steps = std::clamp(light * kLightSteps + 0.5, 0.0, 255.0);
    p.light = static_cast<int>(steps);
    p.ambiguous = p.ambiguous || std::abs(steps - std::round(steps)) < 1e-4;
  }

  FieldModel field_;
  std::vector<LineSegment> lines_;
  double variation_;
  double extX_, extY_;
  int cellsX_, cellsY_;
};

// The colour each class is painted in (RGB at full light), as YUV.
inline std::array<double, 3> paintYuv(SymbolicColor c) {
  std::array<double, 3> rgb{150, 150, 155};  // the hall beyond the carpet
  switch (c) {
    case SymbolicColor::White:
      rgb = {235, 235, 235};
      break;
    case SymbolicColor::Green:
      rgb = {40, 140, 60};
      break;
    case SymbolicColor::Orange:
      rgb = {255, 120, 10};
      break;
    default:
      break;
  }
  const auto [r, g, b] = rgb;
  return {0.299 * r + 0.587 * g + 0.114 * b, 128.0 - 0.169 * r - 0.331 * g + 0.5 * b,
          128.0 + 0.5 * r - 0.419 * g - 0.081 * b};
}

// One row of YUYV without noise: Y = Y(colour) x light, U and V (centred on 128) x min(light, 1)
// averaged over the pixel pair, each rounded down; then, with `blur`, Y of all but the row's two
// end pixels becomes (left + 2 centre + right + 2) / 4.
inline void shadeRow(const Pixel* pixels, int width, bool blur, std::uint8_t* yuyv) {
  std::vector<int> y(static_cast<std::size_t>(width));
  const auto level = [](double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); };
  for (int u = 0; u < width; u += 2) {
    double chroma[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      const Pixel& p = pixels[u + k];
      const auto yuv = paintYuv(p.colour);
      const double light = p.light / PixelReference::kLightSteps;
      y[static_cast<std::size_t>(u + k)] = static_cast<int>(std::floor(yuv[0] * light));
      chroma[0] += std::floor((yuv[1] - 128.0) * std::min(light, 1.0));
      chroma[1] += std::floor((yuv[2] - 128.0) * std::min(light, 1.0));
    }
    yuyv[2 * u + 1] = level(128.0 + std::floor(chroma[0] / 2.0));
    yuyv[2 * u + 3] = level(128.0 + std::floor(chroma[1] / 2.0));
  }
  for (int u = 0; u < width; ++u) {
    const auto at = [&](int k) { return static_cast<int>(level(y[static_cast<std::size_t>(k)])); };
    const bool inside = blur && width >= 4 && u > 0 && u + 1 < width;
    yuyv[2 * u] = static_cast<std::uint8_t>(inside ? (at(u - 1) + 2 * at(u) + at(u + 1) + 2) / 4 : at(u));
  }
}

// A view of the carpet and the ball (centre `ball`) alone, no noise: labels and YUYV into
// `image`, and per pixel whether it is ambiguous (Pixel::ambiguous) into `ambiguous`.
inline void renderCarpetAndBall(const PixelReference& reference, const CameraView& camera,
                                const std::optional<V3>& ball, bool blur, Image& image,
                                std::vector<std::uint8_t>& ambiguous) {
  std::vector<Pixel> row(static_cast<std::size_t>(image.width));
  ambiguous.assign(image.labels.size(), 0);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const Pixel p = reference.trace(camera, PixelReference::ray(camera, u, v), ball);
      const auto at = static_cast<std::size_t>(v * image.width + u);
      row[static_cast<std::size_t>(u)] = p;
      image.labels[at] = static_cast<std::uint8_t>(p.colour);
      ambiguous[at] = p.ambiguous ? 1 : 0;
    }
    shadeRow(row.data(), image.width, blur, image.yuyv.data() + static_cast<std::size_t>(v * image.width) * 2);
  }
}

}  // namespace trot::sim::reference
