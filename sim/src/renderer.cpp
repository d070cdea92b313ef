#include "trot/sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>
#include <utility>

// The ground and shading passes are long vector loops: compiled for AVX2 as well and chosen at
// load time where the CPU has it. Without FMA, so every operation rounds as in the baseline build.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define TROT_RENDER_WIDE __attribute__((target_clones("avx2", "default")))
#else
#define TROT_RENDER_WIDE
#endif

namespace trot::sim {
namespace {
using V3 = std::array<double, 3>;

V3 rotateBack(const std::array<double, 9>& r, const V3& v) {
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}
double focal(int pixels, double fov) { return static_cast<double>(pixels) / 2.0 / std::tan(fov / 2.0); }

std::array<double, 3> yuvFromRgb(double r, double g, double b) {
  return {0.299 * r + 0.587 * g + 0.114 * b, 128.0 - 0.169 * r - 0.331 * g + 0.5 * b,
          128.0 + 0.5 * r - 0.419 * g - 0.081 * b};
}

// `take ? value : old` for a byte, as a mask: GCC does not vectorise a select between bytes, and
// the box loop stores three of them per pixel.
template <class Byte>
Byte blendByte(bool take, Byte value, Byte old) {
  const auto mask = static_cast<Byte>(-static_cast<int>(take));
  return static_cast<Byte>((old & ~mask) | (value & mask));
}

// std::min, std::max (the same comparison, so the same result for NaN) and truncation for the
// loops compiled for AVX2 as well: a plain inline function of the default target is not inlined
// into them, and a call in the loop stops it vectorising.
[[gnu::always_inline]] inline float minF(float a, float b) { return b < a ? b : a; }
[[gnu::always_inline]] inline float maxF(float a, float b) { return a < b ? b : a; }
[[gnu::always_inline]] inline float wholeF(float x) { return static_cast<float>(static_cast<std::int32_t>(x)); }

constexpr double kNearMm = 1.0;  // the near plane, in front of the camera
// At or above the horizon a ray is taken to meet the ground 1 / kHorizon ray lengths away.
constexpr float kHorizon = 1e-20F;

}  // namespace

SymbolicColor carpetColour(const FieldModel& field, const std::vector<LineSegment>& lines, double x, double y) {
  if (std::abs(x) > field.halfLength() + field.fringeEnd || std::abs(y) > field.halfWidth() + field.fringeSide)
    return SymbolicColor::None;
  const double halfLine = field.lineWidth / 2.0;
  const double r = std::hypot(x, y);
  if (std::abs(r - field.centerCircleDiameter / 2.0) <= halfLine) return SymbolicColor::White;
  for (const auto& line : lines) {
    const double ax = line.from.x, ay = line.from.y, bx = line.to.x, by = line.to.y;
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    const double s = len2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = ax + s * dx - x, ey = ay + s * dy - y;
    if (ex * ex + ey * ey <= halfLine * halfLine) return SymbolicColor::White;
  }
  return SymbolicColor::Green;
}

CameraView cameraLookingAt(double x, double y, double z, double yaw, double pitch) {
  CameraView c;
  c.position = {x, y, z};
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  // Rz(yaw) * Ry(pitch): pitch positive turns the optical axis down.
  c.rotation = {cy * cp, -sy, cy * sp, sy * cp, cy, sy * sp, -sp, 0.0, cp};
  return c;
}

bool project(const CameraView& camera, const std::array<double, 3>& point, double& u, double& v) {
  const V3 rel{point[0] - camera.position[0], point[1] - camera.position[1], point[2] - camera.position[2]};
  const V3 pc = rotateBack(camera.rotation, rel);
  if (pc[0] <= 1e-6) return false;
  u = camera.width / 2.0 - focal(camera.width, camera.fovX) * pc[1] / pc[0];
  v = camera.height / 2.0 - focal(camera.height, camera.fovY) * pc[2] / pc[0];
  return true;
}

struct Renderer::GroundMap {
  static constexpr double kCellMm = 10.0;
  double extX = 0.0;  // half extent of the carpet (field plus fringe), mm
  double extY = 0.0;
  int cellsX = 0;
  int cellsY = 0;
  int wordsPerRow = 0;
  std::vector<std::uint64_t> white;  // bit i % 64 of word (j, i / 64): cell (i, j) is a line
  // Hall lighting, brightest over the centre, dimmer towards the corners and the goals:
  // 1 - var * (0.5 - 0.5 * cos(pi x / extX) * cos(pi/2 y / extY)) = base + lightX[i] * lightY[j].
  float lightBase = 1.0F;
  float hallLight = 1.0F;  // beyond the carpet
  std::vector<float> lightX;
  std::vector<float> lightY;
  // The same lighting quantised (see kLightSteps) on a coarser grid, for the ground pixels: over
  // kLightCells cells it changes by less than one step.
  static constexpr int kLightCells = 5;
  int lightCellsX = 0;
  std::vector<std::uint8_t> lightQ;

  GroundMap(const FieldModel& field, double variation) {
    const std::vector<LineSegment> lines = field.lines();
    extX = field.halfLength() + field.fringeEnd;
    extY = field.halfWidth() + field.fringeSide;
    cellsX = static_cast<int>(std::ceil(2.0 * extX / kCellMm));
    cellsY = static_cast<int>(std::ceil(2.0 * extY / kCellMm));
    wordsPerRow = (cellsX + 63) / 64;
    white.assign(static_cast<std::size_t>(wordsPerRow) * static_cast<std::size_t>(cellsY), 0);
    for (int j = 0; j < cellsY; ++j)
      for (int i = 0; i < cellsX; ++i) {
        const double x = -extX + (i + 0.5) * kCellMm, y = -extY + (j + 0.5) * kCellMm;
        if (carpetColour(field, lines, x, y) == SymbolicColor::White)
          white[static_cast<std::size_t>(j * wordsPerRow + i / 64)] |= std::uint64_t{1} << (i % 64);
      }
    lightBase = static_cast<float>(1.0 - 0.5 * variation);
    hallLight = static_cast<float>(1.0 - variation);
    lightX.resize(static_cast<std::size_t>(cellsX));
    lightY.resize(static_cast<std::size_t>(cellsY));
    for (int i = 0; i < cellsX; ++i) {
      const double x = -extX + (i + 0.5) * kCellMm;
      lightX[static_cast<std::size_t>(i)] =
          static_cast<float>(0.5 * variation * std::cos(std::numbers::pi * std::clamp(x / extX, -1.0, 1.0)));
    }
    for (int j = 0; j < cellsY; ++j) {
      const double y = -extY + (j + 0.5) * kCellMm;
      lightY[static_cast<std::size_t>(j)] =
          static_cast<float>(std::cos(0.5 * std::numbers::pi * std::clamp(y / extY, -1.0, 1.0)));
    }
    lightCellsX = (cellsX + kLightCells - 1) / kLightCells;
    const int lightCellsY = (cellsY + kLightCells - 1) / kLightCells;
    lightQ.resize(static_cast<std::size_t>(lightCellsX) * static_cast<std::size_t>(lightCellsY));
    for (int j = 0; j < lightCellsY; ++j)
      for (int i = 0; i < lightCellsX; ++i) {
        const auto ci = static_cast<std::size_t>(std::min(i * kLightCells + kLightCells / 2, cellsX - 1));
        const auto cj = static_cast<std::size_t>(std::min(j * kLightCells + kLightCells / 2, cellsY - 1));
        lightQ[static_cast<std::size_t>(j * lightCellsX + i)] = quantiseLight(lightBase + lightX[ci] * lightY[cj]);
      }
  }
};

std::shared_ptr<const Renderer::GroundMap> Renderer::sharedGround(const FieldModel& field, double variation) {
  // Keyed by everything the map is built from; held weakly, so a map lives as long as some
  // renderer uses it. Called at construction only, never in the render loop.
  std::vector<double> key{field.length,     field.width,     field.lineWidth, field.centerCircleDiameter,
                          field.fringeSide, field.fringeEnd, variation};
  for (const auto& line : field.lines()) key.insert(key.end(), {line.from.x, line.from.y, line.to.x, line.to.y});
  static std::mutex mutex;
  static std::vector<std::pair<std::vector<double>, std::weak_ptr<const GroundMap>>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto& [k, map] : cache)
    if (k == key)
      if (auto alive = map.lock()) return alive;
  std::erase_if(cache, [](const auto& entry) { return entry.second.expired(); });
  auto map = std::make_shared<const GroundMap>(field, variation);
  cache.emplace_back(std::move(key), map);
  return map;
}

std::uint8_t Renderer::quantiseLight(float light) {
  return static_cast<std::uint8_t>(std::clamp(light * kLightSteps + 0.5F, 0.0F, 255.0F));
}

Palette defaultPalette() {
  Palette p{};
  const auto set = [&](std::size_t code, double r, double g, double b) { p[code] = Rgb{r, g, b}; };
  set(static_cast<std::size_t>(SymbolicColor::None), 150, 150, 155);  // the hall beyond the carpet
  set(static_cast<std::size_t>(SymbolicColor::White), 235, 235, 235);
  set(static_cast<std::size_t>(SymbolicColor::Green), 40, 140, 60);
  set(static_cast<std::size_t>(SymbolicColor::DarkBlue), 25, 40, 150);
  set(static_cast<std::size_t>(SymbolicColor::LightBlue), 80, 170, 230);
  set(static_cast<std::size_t>(SymbolicColor::Orange), 255, 120, 10);
  set(static_cast<std::size_t>(SymbolicColor::Yellow), 230, 210, 40);
  set(static_cast<std::size_t>(SymbolicColor::Red), 205, 30, 40);
  set(static_cast<std::size_t>(SymbolicColor::Pink), 240, 100, 175);
  set(static_cast<std::size_t>(SymbolicColor::Black), 25, 25, 25);
  set(kRobotBodyMaterial, 120, 120, 125);  // grey plastic
  return p;
}

Renderer::Renderer(const FieldModel& field, RenderOptions options, std::uint64_t seed)
    : ground_(sharedGround(field, options.lightingVariation)),
      field_(field),
      options_(options),
      rng_(Rng::stream(seed, 0x52454E44)) {
  // A material's shade at each quantised light: the light's colour and level scale its RGB.
  const auto& tint = options_.lightColour;
  for (std::size_t code = 0; code < kMaterialCount; ++code) {
    const Rgb& c = options_.palette[code];
    const auto yuv = yuvFromRgb(c.r * tint[0], c.g * tint[1], c.b * tint[2]);
    for (int q = 0; q < 256; ++q) {
      const double light = static_cast<double>(q) / kLightSteps * options_.lightLevel, chroma = std::min(light, 1.0);
      shade_[code][static_cast<std::size_t>(q)] =
          Shade{static_cast<std::int16_t>(std::floor(yuv[0] * light)),
                static_cast<std::int16_t>(std::floor((yuv[1] - 128.0) * chroma)),
                static_cast<std::int16_t>(std::floor((yuv[2] - 128.0) * chroma)), 0};
    }
  }
  // Uniform integer noise in [-a, a], 16 random bits per value.
  auto uniform = [](std::uint64_t bits, double amplitude) {
    return static_cast<std::int16_t>(std::lround((static_cast<double>(bits & 0xFFFF) / 32767.5 - 1.0) * amplitude));
  };
  // kNoisePairs start offsets, plus a tail so that a row read from any of them never wraps.
  const std::size_t entries = kNoisePairs + hal::kMaxCameraWidth / 2;
  noiseY_.resize(2 * entries);
  noiseU_.resize(entries);
  noiseV_.resize(entries);
  for (std::size_t i = 0; i < entries; ++i) {
    const std::uint64_t r = rng_.next();
    noiseY_[2 * i] = uniform(r, options_.noiseY);
    noiseY_[2 * i + 1] = uniform(r >> 16, options_.noiseY);
    noiseU_[i] = uniform(r >> 32, options_.noiseUV);
    noiseV_[i] = uniform(r >> 48, options_.noiseUV);
  }
  if (options_.reuseStillGround) {
    const std::size_t pixels = hal::kMaxCameraWidth * hal::kMaxCameraHeight;
    stillT_.resize(pixels);
    stillColour_.resize(pixels);
    stillLight_.resize(pixels);
    stillSky_.resize(hal::kMaxCameraHeight);
  }
}

float Renderer::lightAt(double x, double y) const {
  const GroundMap& g = *ground_;
  constexpr double kInvCell = 1.0 / GroundMap::kCellMm;
  const auto gi = static_cast<std::size_t>(std::clamp((x + g.extX) * kInvCell, 0.0, static_cast<double>(g.cellsX - 1)));
  const auto gj = static_cast<std::size_t>(std::clamp((y + g.extY) * kInvCell, 0.0, static_cast<double>(g.cellsY - 1)));
  return g.lightBase + g.lightX[gi] * g.lightY[gj];
}

// The shade of every pixel of the row: two table lookups per pixel pair (gathers, scalar).
void Renderer::shadeLookups(int w) {
  const std::uint8_t* colour = rowColour_.data();
  const std::uint8_t* light = rowLight_.data();
  const int pairs = w / 2;
  std::int16_t* __restrict shadeY = rowShadeY_.data();
  std::int16_t* __restrict shadeU = rowShadeU_.data();
  std::int16_t* __restrict shadeV = rowShadeV_.data();
  for (int p = 0; p < pairs; ++p) {
    const auto k = static_cast<std::size_t>(2 * p);
    const Shade& s0 = shade_[colour[k]][light[k]];
    const Shade& s1 = shade_[colour[k + 1]][light[k + 1]];
    shadeY[k] = s0.y;
    shadeY[k + 1] = s1.y;
    shadeU[p] = static_cast<std::int16_t>(s0.u + s1.u);
    shadeV[p] = static_cast<std::int16_t>(s0.v + s1.v);
  }
}

// One row of YUYV from the row's colour codes and quantised light: Y = Y(colour) * light + noise,
// U and V averaged over the pixel pair with the light capped at 1, then (optionally) the 3-tap
// horizontal blur [1 2 1] / 4 on Y. `noise` holds (Y0, Y1, U, V) per pixel pair.
TROT_RENDER_WIDE void Renderer::shadeRow(std::uint8_t* out, std::size_t noiseOffset, int w) {
  const int pairs = w / 2;
  // The table lookups, then the noise and the clamping (vectorised).
  std::int16_t* __restrict shadeY = rowShadeY_.data();
  std::int16_t* __restrict shadeU = rowShadeU_.data();
  std::int16_t* __restrict shadeV = rowShadeV_.data();
  if (rowSky_ && rowObjectsFrom_ >= rowObjectsTo_) {
    // Only the hall wall: one colour under one light, so one lookup.
    const Shade& s = shade_[rowColour_[0]][rowLight_[0]];
    std::fill_n(shadeY, w, s.y);
    std::fill_n(shadeU, pairs, static_cast<std::int16_t>(2 * s.u));
    std::fill_n(shadeV, pairs, static_cast<std::int16_t>(2 * s.v));
  } else {
    shadeLookups(w);
  }
  auto level = [](int value) { return static_cast<std::uint8_t>(std::min(std::max(value, 0), 255)); };
  const std::int16_t* __restrict noiseY = noiseY_.data() + 2 * noiseOffset;
  const std::int16_t* __restrict noiseU = noiseU_.data() + noiseOffset;
  const std::int16_t* __restrict noiseV = noiseV_.data() + noiseOffset;
  std::uint8_t* __restrict y = rowY_.data();
  std::uint8_t* __restrict uOut = rowU_.data();
  std::uint8_t* __restrict vOut = rowV_.data();
  for (int k = 0; k < w; ++k) y[k] = level(shadeY[k] + noiseY[k]);
  for (int p = 0; p < pairs; ++p) {
    uOut[p] = level(128 + (shadeU[p] >> 1) + noiseU[p]);
    vOut[p] = level(128 + (shadeV[p] >> 1) + noiseV[p]);
  }
  // Interleave into YUYV; the blur's edge pixels (the row's first and last) keep their value.
  const bool blur = options_.blur && w >= 4;
  auto pack = [&](int p, int b0, int b1) {
    std::uint8_t* o = out + 4 * static_cast<std::size_t>(p);
    o[0] = static_cast<std::uint8_t>(b0);
    o[1] = uOut[p];
    o[2] = static_cast<std::uint8_t>(b1);
    o[3] = vOut[p];
  };
  if (!blur) {
    for (int p = 0; p < pairs; ++p) pack(p, y[2 * p], y[2 * p + 1]);
    return;
  }
  pack(0, y[0], (y[0] + 2 * y[1] + y[2] + 2) >> 2);
  for (int p = 1; p + 1 < pairs; ++p) {
    const int u = 2 * p;
    pack(p, (y[u - 1] + 2 * y[u] + y[u + 1] + 2) >> 2, (y[u] + 2 * y[u + 1] + y[u + 2] + 2) >> 2);
  }
  const int last = 2 * (pairs - 1);
  pack(pairs - 1, (y[last - 1] + 2 * y[last] + y[last + 1] + 2) >> 2, y[last + 1]);
}

void Renderer::buildSolids(const Scene& scene, const CameraView& camera, VisibleObjects& visible) {
  solidCount_ = 0;
  visible.count = 0;
  addBall(scene, camera, visible);
  addGoals(camera, visible);
  addBeacons(camera, visible);
  addRobots(scene, camera, visible);
}

int Renderer::candidate(const CameraView& camera, VisibleObjects& visible, ObjectKind kind, int index,
                        const V3& position) {
  if (visible.count >= static_cast<int>(visible.objects.size())) return -1;
  auto& o = visible.objects[static_cast<std::size_t>(visible.count)];
  o = VisibleObject{kind, index, position, 0.0, 0.0, 0};
  if (!project(camera, position, o.u, o.v)) o.u = o.v = -1.0;
  return visible.count++;
}

void Renderer::addSolid(const CameraView& camera, Solid s) {
  if (solidCount_ >= static_cast<int>(solids_.size())) return;
  if (!placeOnScreen(camera, s)) return;
  solids_[static_cast<std::size_t>(solidCount_++)] = s;
}

// The corners of the solid's bounding box in the camera frame (x forward): a box's own corners
// (turned by its yaw); a cylinder's or a sphere's axis-aligned bounding box. False when none is
// in front of the near plane.
bool Renderer::cornersInCamera(const CameraView& camera, const Solid& s, std::array<V3, 8>& pc) {
  const bool box = s.shape == Solid::Shape::Box;
  const double ax = s.half[0], ay = box ? s.half[1] : s.half[0];
  const double cs = box ? s.cosYaw : 1.0, sn = box ? s.sinYaw : 0.0;
  const double z0 = s.shape == Solid::Shape::Cylinder
                        ? s.center[2]
                        : s.center[2] - (s.shape == Solid::Shape::Box ? s.half[2] : s.half[0]);
  const double z1 = s.shape == Solid::Shape::Cylinder
                        ? s.center[2] + s.half[2]
                        : s.center[2] + (s.shape == Solid::Shape::Box ? s.half[2] : s.half[0]);
  bool anyInFront = false;
  for (int c = 0; c < 8; ++c) {
    const double lx = (c & 1) ? ax : -ax, ly = (c & 2) ? ay : -ay;
    const V3 p{s.center[0] + cs * lx - sn * ly, s.center[1] + sn * lx + cs * ly, (c & 4) ? z1 : z0};
    pc[static_cast<std::size_t>(c)] =
        rotateBack(camera.rotation, {p[0] - camera.position[0], p[1] - camera.position[1], p[2] - camera.position[2]});
    anyInFront |= pc[static_cast<std::size_t>(c)][0] > kNearMm;
  }
  return anyInFront;
}

// The screen rectangle that may contain the solid, from its bounding box's corners. The part in
// front of the near plane is the hull of the corners in front and of the points where edges
// cross the plane, so a solid beside the camera gets the screen strip it can reach, not the whole
// image. False when it covers no pixel.
bool Renderer::placeOnScreen(const CameraView& camera, Solid& s) {
  std::array<V3, 8> pc{};
  if (!cornersInCamera(camera, s, pc)) return false;
  const double fx = focal(camera.width, camera.fovX), fy = focal(camera.height, camera.fovY);
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  auto include = [&](const V3& q) {
    const double u = camera.width / 2.0 - fx * q[1] / q[0], v = camera.height / 2.0 - fy * q[2] / q[0];
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  };
  for (int c = 0; c < 8; ++c) {
    const V3& q = pc[static_cast<std::size_t>(c)];
    if (q[0] > kNearMm) include(q);
    for (int bit = 1; bit < 8; bit <<= 1) {  // the three edges to corners with one more bit set
      if ((c & bit) != 0) continue;
      const V3& r = pc[static_cast<std::size_t>(c | bit)];
      if ((q[0] > kNearMm) == (r[0] > kNearMm)) continue;
      const double f = (kNearMm - q[0]) / (r[0] - q[0]);
      include({kNearMm, q[1] + f * (r[1] - q[1]), q[2] + f * (r[2] - q[2])});
    }
  }
  // Compared in double before converting: near the plane the projections are huge.
  const double maxU = camera.width - 1, maxV = camera.height - 1;
  s.u0 = static_cast<int>(std::clamp(std::floor(umin) - 1.0, 0.0, maxU + 1.0));
  s.u1 = static_cast<int>(std::clamp(std::ceil(umax) + 1.0, -1.0, maxU));
  s.v0 = static_cast<int>(std::clamp(std::floor(vmin) - 1.0, 0.0, maxV + 1.0));
  s.v1 = static_cast<int>(std::clamp(std::ceil(vmax) + 1.0, -1.0, maxV));
  return s.u0 <= s.u1 && s.v0 <= s.v1;
}

void Renderer::addBall(const Scene& scene, const CameraView& camera, VisibleObjects& visible) {
  const double ballR = field_.ballDiameter / 2.0;
  const int ball = candidate(camera, visible, ObjectKind::Ball, 0, {scene.ballX, scene.ballY, ballR});
  addSolid(
      camera,
      Solid{Solid::Shape::Sphere, {scene.ballX, scene.ballY, ballR}, {ballR, 0, 0}, 1, 0, SymbolicColor::Orange, ball});
}

// Each goal: its back wall, two side walls and its top, boxes 10 mm thick.
void Renderer::addGoals(const CameraView& camera, VisibleObjects& visible) {
  for (int g = 0; g < 2; ++g) {
    const GoalModel& goal = field_.goals[static_cast<std::size_t>(g)];
    const double out = goal.x > 0 ? 1.0 : -1.0;  // the goal lies beyond its goal line
    const int id = candidate(camera, visible, ObjectKind::Goal, g, {goal.x, 0.0, goal.height / 2.0});
    const double wall = 10.0;
    const double backX = goal.x + out * (goal.depth - wall / 2.0);
    const double midX = goal.x + out * goal.depth / 2.0;
    addSolid(camera, Solid{Solid::Shape::Box,
                           {backX, 0, goal.height / 2.0},
                           {wall / 2.0, goal.width / 2.0, goal.height / 2.0},
                           1,
                           0,
                           goal.colour,
                           id});
    for (double side : {-1.0, 1.0})
      addSolid(camera, Solid{Solid::Shape::Box,
                             {midX, side * (goal.width / 2.0 + wall / 2.0), goal.height / 2.0},
                             {goal.depth / 2.0, wall / 2.0, goal.height / 2.0},
                             1,
                             0,
                             goal.colour,
                             id});
    addSolid(camera, Solid{Solid::Shape::Box,
                           {midX, 0, goal.height - wall / 2.0},
                           {goal.depth / 2.0, goal.width / 2.0, wall / 2.0},
                           1,
                           0,
                           goal.colour,
                           id});
  }
}

void Renderer::addBeacons(const CameraView& camera, VisibleObjects& visible) {
  for (std::size_t b = 0; b < field_.beacons.size(); ++b) {
    const auto& beacon = field_.beacons[b];
    const int id = candidate(camera, visible, ObjectKind::Beacon, static_cast<int>(b),
                             {beacon.position.x, beacon.position.y, 0.0});
    Solid s{Solid::Shape::Cylinder,
            {beacon.position.x, beacon.position.y, 0.0},
            {field_.beaconRadius, 0.0, field_.beaconWhiteHeight + 2.0 * field_.beaconBandHeight},
            1,
            0,
            SymbolicColor::White,
            id};
    s.beacon = static_cast<int>(b);
    addSolid(camera, s);
  }
}

// Each robot: a box in its uniform's colour, a white box below it and a white head in front.
void Renderer::addRobots(const Scene& scene, const CameraView& camera, VisibleObjects& visible) {
  for (std::size_t r = 0; r < scene.robots.size(); ++r) {
    const SceneRobot& robot = scene.robots[r];
    if (!robot.present || static_cast<int>(r) == scene.skipRobot) continue;
    const int id = candidate(camera, visible, ObjectKind::Robot, static_cast<int>(r), {robot.x, robot.y, 0.0});
    const double c = std::cos(robot.theta), s = std::sin(robot.theta);
    const SymbolicColor uniform = robot.uniform == Uniform::Red ? SymbolicColor::Red : SymbolicColor::DarkBlue;
    addSolid(camera, Solid{Solid::Shape::Box, {robot.x, robot.y, 150.0}, {150.0, 90.0, 45.0}, c, s, uniform, id});
    const auto body = static_cast<SymbolicColor>(options_.robotBody);
    addSolid(camera, Solid{Solid::Shape::Box, {robot.x, robot.y, 55.0}, {120.0, 70.0, 50.0}, c, s, body, id});
    addSolid(
        camera,
        Solid{
            Solid::Shape::Box, {robot.x + 185.0 * c, robot.y + 185.0 * s, 235.0}, {40.0, 40.0, 40.0}, c, s, body, id});
  }
}

TROT_RENDER_WIDE void Renderer::traceRow(const V3& o, const V3& base, const V3& step, int v, int w) {
  groundRow(o, base, step, v, w);
  rowObjectsFrom_ = w;
  rowObjectsTo_ = 0;
  // The solids over this row, in order; a hit replaces what is there only when strictly nearer.
  for (int s = 0; s < solidCount_; ++s) {
    const Solid& solid = solids_[static_cast<std::size_t>(s)];
    if (v < solid.v0 || v > solid.v1) continue;
    const int u1 = std::min(solid.u1, w - 1);
    if (solid.u0 > u1) continue;
    if (rowObjectsFrom_ > rowObjectsTo_) std::fill(rowObject_.begin(), rowObject_.begin() + w, std::int8_t{-1});
    rowObjectsFrom_ = std::min(rowObjectsFrom_, solid.u0);
    rowObjectsTo_ = std::max(rowObjectsTo_, u1 + 1);
    switch (solid.shape) {
      case Solid::Shape::Sphere:
        traceSphere(solid, base, step, u1);
        break;
      case Solid::Shape::Cylinder:
        traceCylinder(solid, base, step, u1);
        break;
      case Solid::Shape::Box:
        traceBox(solid, base, step, u1);
        break;
    }
  }
}

// The ground under the row: from the still camera's store when the camera has not moved, else
// traced (and kept when the camera stood still since the last frame).
void Renderer::groundRow(const V3& o, const V3& base, const V3& step, int v, int w) {
  const auto n = static_cast<std::size_t>(w);
  const std::size_t at = static_cast<std::size_t>(v) * n;
  if (still_ == Still::Reuse) {
    std::memcpy(rowT_.data(), stillT_.data() + at, n * sizeof(float));
    std::memcpy(rowColour_.data(), stillColour_.data() + at, n);
    std::memcpy(rowLight_.data(), stillLight_.data() + at, n);
    rowSky_ = stillSky_[static_cast<std::size_t>(v)] != 0;
    return;
  }
  rowSky_ = skyRow(o, base, step, w);
  if (!rowSky_) {
    groundCells(o, base, step, w);
    colourGround(base, step, w);
  }
  if (still_ != Still::Keep) return;
  std::memcpy(stillT_.data() + at, rowT_.data(), n * sizeof(float));
  std::memcpy(stillColour_.data() + at, rowColour_.data(), n);
  std::memcpy(stillLight_.data() + at, rowLight_.data(), n);
  stillSky_[static_cast<std::size_t>(v)] = rowSky_ ? 1 : 0;
}

// A camera pose seen on two frames in a row is kept, and a third frame from it reuses the ground.
void Renderer::planGround(const CameraView& camera) {
  const auto same = [](const CameraView& a, const CameraView& b) {
    return a.position == b.position && a.rotation == b.rotation && a.width == b.width && a.height == b.height &&
           a.fovX == b.fovX && a.fovY == b.fovY;
  };
  if (!options_.reuseStillGround) {
    still_ = Still::Trace;
  } else if (stillValid_ && same(camera, stillCamera_)) {
    still_ = Still::Reuse;
    ++groundReuses_;
  } else if (haveLast_ && same(camera, lastCamera_)) {
    still_ = Still::Keep;
    stillCamera_ = camera;
    stillValid_ = true;
  } else {
    still_ = Still::Trace;
    stillValid_ = false;
  }
  lastCamera_ = camera;
  haveLast_ = true;
}

// A row whose every ray points at or above the horizon sees only the hall wall: its ground pass
// gives every pixel the same colour, light and ray length, set here without the pass. The ray's
// height bz + a * sz is monotonic in the column's slope a (so is its float rounding), so the
// row's two ends decide; a margin keeps a row that grazes the horizon on the full pass, whichever
// way the compiler rounds (or fuses) the sum there.
inline bool Renderer::skyRow(const V3& o, const V3& base, const V3& step, int w) {
  constexpr float kMargin = 1e-6F;
  const auto bz = static_cast<float>(base[2]), sz = static_cast<float>(step[2]);
  if (!(bz + columnF_[0] * sz > kMargin && bz + columnF_[static_cast<std::size_t>(w - 1)] * sz > kMargin)) return false;
  const float rayLength = -static_cast<float>(o[2]) * (1.0F / -kHorizon);  // as groundCells has it
  const auto n = static_cast<std::size_t>(w);
  std::fill_n(rowT_.begin(), n, rayLength);
  std::fill_n(rowColour_.begin(), n, static_cast<std::uint8_t>(SymbolicColor::None));
  std::fill_n(rowLight_.begin(), n, quantiseLight(1.0F));
  return true;
}

__attribute__((target("avx2,tune=znver3"))) void Renderer::groundCells(const V3& o, const V3& base, const V3& step,
                                                                       int w) {
  // A pixel's ray is base + column_[u] * step; it meets the carpet plane at t = -o.z / d.z when
  // it points down. Cell coordinates are affine in d / d.z, so one division per pixel; this pass
  // has no branches and no lookups, so the compiler vectorises it.
  // In float: cell coordinates stay below 1000, and a ray grazing the horizon gives a huge or
  // infinite coordinate, which the carpet test sends to the hall.
  const GroundMap& g = *ground_;
  const auto invCell = static_cast<float>(1.0 / GroundMap::kCellMm);
  const float gx = static_cast<float>(o[0] + g.extX) * invCell, gy = static_cast<float>(o[1] + g.extY) * invCell;
  const float gz = static_cast<float>(-o[2]) * invCell, oz = static_cast<float>(o[2]);
  const auto bx = static_cast<float>(base[0]), by = static_cast<float>(base[1]), bz = static_cast<float>(base[2]);
  const auto sx = static_cast<float>(step[0]), sy = static_cast<float>(step[1]), sz = static_cast<float>(step[2]);
  const auto maxI = static_cast<float>(g.cellsX), maxJ = static_cast<float>(g.cellsY);
  const auto bitsPerRow = static_cast<float>(64 * g.wordsPerRow);
  const auto lightCellsX = static_cast<float>(g.lightCellsX);
  const float lightScale = 1.0F / GroundMap::kLightCells;
  const float* __restrict column = columnF_.data();
  float* __restrict rowT = rowT_.data();
  std::int32_t* __restrict cells = rowCell_.data();
  std::int32_t* __restrict lightCells = rowLightCell_.data();
  for (int u = 0; u < w; ++u) {
    const float a = column[u];
    // At or above the horizon the ray is taken to meet the ground 1e20 ray lengths away:
    // beyond the carpet, and behind every solid.
    const float q = 1.0F / minF(bz + a * sz, -kHorizon);
    const float ci = gx + gz * (bx + a * sx) * q, cj = gy + gz * (by + a * sy) * q;
    rowT[u] = -oz * q;
    const bool onCarpet = (ci >= 0.0F) & (cj >= 0.0F) & (ci < maxI) & (cj < maxJ);
    // Clamped before converting: a ray near the horizon gives a coordinate no int can hold
    // (std::max(0, NaN) is 0).
    const float fi = minF(maxF(0.0F, ci), maxI - 1.0F), fj = minF(maxF(0.0F, cj), maxJ - 1.0F);
    // The indices are products; formed in float (exact below 2^24) because SSE2 has no
    // vector multiply of 32-bit integers.
    const float cell = wholeF(fj) * bitsPerRow + wholeF(fi);
    const float lightCell = wholeF(fj * lightScale) * lightCellsX + wholeF(fi * lightScale);
    // -1 off the carpet, as a mask: a select here becomes a branch where the target has SSE4.1.
    cells[u] = static_cast<std::int32_t>(cell) | -static_cast<std::int32_t>(!onCarpet);
    lightCells[u] = static_cast<std::int32_t>(lightCell);
  }
}

inline void Renderer::colourGround(const V3& base, const V3& step, int w) {
  const GroundMap& g = *ground_;
  const auto bz = static_cast<float>(base[2]), sz = static_cast<float>(step[2]);
  const std::uint64_t* const lineBits = g.white.data();
  const std::uint8_t* const lightQ = g.lightQ.data();
  const std::uint8_t hallLight = quantiseLight(g.hallLight), skyLight = quantiseLight(1.0F);
  constexpr auto kNone = static_cast<std::uint8_t>(SymbolicColor::None);
  constexpr auto kWhite = static_cast<std::uint8_t>(SymbolicColor::White);
  constexpr auto kGreen = static_cast<std::uint8_t>(SymbolicColor::Green);
  for (int u = 0; u < w; ++u) {
    const auto k = static_cast<std::size_t>(u);
    const std::int32_t cell = rowCell_[k];
    if (cell >= 0) {
      const auto bit = static_cast<std::uint32_t>(cell);
      rowColour_[k] = ((lineBits[bit / 64] >> (bit % 64)) & 1U) != 0 ? kWhite : kGreen;
      rowLight_[k] = lightQ[static_cast<std::size_t>(rowLightCell_[k])];
    } else {
      rowColour_[k] = kNone;  // above the horizon the hall wall, below it the floor beyond the carpet
      rowLight_[k] = bz + columnF_[k] * sz >= 0.0F ? skyLight : hallLight;
    }
  }
}

inline void Renderer::traceSphere(const Solid& solid, const V3& base, const V3& step, int u1) {
  const auto object = static_cast<std::int8_t>(solid.object);
  const auto colour = static_cast<std::uint8_t>(solid.colour);
  const V3& e = solid.eye;
  const double r = solid.half[0], invR = 1.0 / r;
  for (int u = solid.u0; u <= u1; ++u) {
    const auto k = static_cast<std::size_t>(u);
    const double a = column_[k];
    const V3 d{base[0] + a * step[0], base[1] + a * step[1], base[2] + a * step[2]};
    const double b = e[0] * d[0] + e[1] * d[1] + e[2] * d[2];
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double disc = b * b - dd * solid.c;
    if (disc < 0.0) continue;
    const double t = (-b - std::sqrt(disc)) / dd;
    if (t <= 0.0 || t >= rowT_[k]) continue;
    const double nx = (e[0] + t * d[0]) * invR, ny = (e[1] + t * d[1]) * invR, nz = (e[2] + t * d[2]) * invR;
    // Light from above and a little behind the camera: the ball's top is bright, its base dark.
    const double lambert = std::max(0.0, 0.25 * nx + 0.15 * ny + 0.95 * nz);
    rowT_[k] = static_cast<float>(t);
    rowColour_[k] = colour;
    rowObject_[k] = object;
    rowLight_[k] = quantiseLight(static_cast<float>(0.55 + 0.5 * lambert) * solid.light);
  }
}

inline void Renderer::traceCylinder(const Solid& solid, const V3& base, const V3& step, int u1) {
  const auto object = static_cast<std::int8_t>(solid.object);
  const std::uint8_t light = quantiseLight(solid.light);
  const V3& e = solid.eye;
  const auto* beacon = solid.beacon >= 0 ? &field_.beacons[static_cast<std::size_t>(solid.beacon)] : nullptr;
  const double white = field_.beaconWhiteHeight, band = field_.beaconBandHeight;
  for (int u = solid.u0; u <= u1; ++u) {
    const auto k = static_cast<std::size_t>(u);
    const double a = column_[k];
    const double dx = base[0] + a * step[0], dy = base[1] + a * step[1], dz = base[2] + a * step[2];
    const double qa = dx * dx + dy * dy;
    if (qa < 1e-12) continue;
    const double b = e[0] * dx + e[1] * dy;
    const double disc = b * b - qa * solid.c;
    if (disc < 0.0) continue;
    const double t = (-b - std::sqrt(disc)) / qa;
    if (t <= 0.0 || t >= rowT_[k]) continue;
    const double z = e[2] + t * dz;
    if (z < 0.0 || z > solid.half[2]) continue;
    SymbolicColor c = SymbolicColor::White;
    if (beacon != nullptr) {
      if (z >= white + band)
        c = beacon->top;
      else if (z >= white)
        c = beacon->bottom;
    }
    rowT_[k] = static_cast<float>(t);
    rowColour_[k] = static_cast<std::uint8_t>(c);
    rowObject_[k] = object;
    rowLight_[k] = light;
  }
}

inline void Renderer::traceBox(const Solid& solid, const V3& base, const V3& step, int u1) {
  // The row's rays in the box's frame (turned by -yaw about z): still base + a * step.
  // A slab test with no branches, in float, so that it vectorises: a ray parallel to a
  // slab gets an infinite reciprocal, which spans the slab's whole line when the eye is
  // between its faces and nothing otherwise.
  const auto object = static_cast<std::int8_t>(solid.object);
  const auto colour = static_cast<std::uint8_t>(solid.colour);
  const std::uint8_t light = quantiseLight(0.95F * solid.light);
  const V3& e = solid.eye;
  const double cs = solid.cosYaw, sn = solid.sinYaw;
  const auto lbx = static_cast<float>(cs * base[0] + sn * base[1]);
  const auto lby = static_cast<float>(-sn * base[0] + cs * base[1]);
  const auto lbz = static_cast<float>(base[2]);
  const auto lsx = static_cast<float>(cs * step[0] + sn * step[1]);
  const auto lsy = static_cast<float>(-sn * step[0] + cs * step[1]);
  const auto lsz = static_cast<float>(step[2]);
  const auto ex = static_cast<float>(e[0]), ey = static_cast<float>(e[1]), ez = static_cast<float>(e[2]);
  const auto hx = static_cast<float>(solid.half[0]), hy = static_cast<float>(solid.half[1]);
  const auto hz = static_cast<float>(solid.half[2]);
  const float* __restrict column = columnF_.data();
  float* __restrict depth = rowT_.data();
  std::uint8_t* __restrict colours = rowColour_.data();
  std::int8_t* __restrict objects = rowObject_.data();
  std::uint8_t* __restrict lights = rowLight_.data();
  for (int u = solid.u0; u <= u1; ++u) {
    const float a = column[u];
    const float ix = 1.0F / (lbx + a * lsx), iy = 1.0F / (lby + a * lsy), iz = 1.0F / (lbz + a * lsz);
    const float x0 = (-hx - ex) * ix, x1 = (hx - ex) * ix;
    const float y0 = (-hy - ey) * iy, y1 = (hy - ey) * iy;
    const float z0 = (-hz - ez) * iz, z1 = (hz - ez) * iz;
    const float enter = std::max(std::max(std::min(x0, x1), std::min(y0, y1)), std::min(z0, z1));
    const float leave = std::min(std::min(std::max(x0, x1), std::max(y0, y1)), std::max(z0, z1));
    const bool hit = (enter <= leave) & (enter > 0.0F) & (enter < depth[u]);
    depth[u] = hit ? enter : depth[u];
    colours[u] = blendByte(hit, colour, colours[u]);
    objects[u] = blendByte(hit, object, objects[u]);
    lights[u] = blendByte(hit, light, lights[u]);
  }
}

void Renderer::render(const Scene& scene, const CameraView& camera, std::uint8_t* yuyv, std::uint8_t* labels,
                      VisibleObjects& visible) {
  buildSolids(scene, camera, visible);
  const int w = std::min<int>(camera.width, static_cast<int>(hal::kMaxCameraWidth)) & ~1;
  const int h = std::min<int>(camera.height, static_cast<int>(hal::kMaxCameraHeight));
  if (w <= 0 || h <= 0) {
    visible.count = 0;
    return;
  }
  const auto rowPixels = static_cast<std::size_t>(w);
  const double fy = focal(camera.height, camera.fovY), cy = camera.height / 2.0;
  const auto& R = camera.rotation;
  placeCamera(camera.position);
  setColumns(camera, w);
  planGround(camera);
  // Camera ray of pixel (u, v): R * (1, column_[u], row) with row = -(v + 0.5 - cy) / fy, so
  // along a row it is base + column_[u] * step.
  const V3 step{R[1], R[4], R[7]};
  for (int v = 0; v < h; ++v) {
    const double b = -(v + 0.5 - cy) / fy;
    const V3 base{R[0] + b * R[2], R[3] + b * R[5], R[6] + b * R[8]};
    traceRow(camera.position, base, step, v, w);

    std::uint8_t* row = yuyv + static_cast<std::size_t>(v) * rowPixels * 2;
    const std::size_t n = static_cast<std::size_t>(rng_.next() % kNoisePairs);
    shadeRow(row, n, w);
    if (labels != nullptr) writeLabels(labels + static_cast<std::size_t>(v) * rowPixels, w);
    countObjectPixels(visible);
  }
  keepInView(visible);
}

// The row's materials as labels: the colour classes as they are, other materials unlabelled.
void Renderer::writeLabels(std::uint8_t* labels, int w) const {
  std::memcpy(labels, rowColour_.data(), static_cast<std::size_t>(w));
  if (options_.robotBody <= kSymbolicColorCount) return;
  for (int u = 0; u < w; ++u)
    if (labels[u] > kSymbolicColorCount) labels[u] = 0;
}

// The camera in each solid's frame, and the light on each solid, once per frame.
void Renderer::placeCamera(const V3& o) {
  for (int k = 0; k < solidCount_; ++k) {
    Solid& s = solids_[static_cast<std::size_t>(k)];
    const V3 rel{o[0] - s.center[0], o[1] - s.center[1], o[2] - s.center[2]};
    s.light = lightAt(s.center[0], s.center[1]);
    switch (s.shape) {
      case Solid::Shape::Sphere:
        s.eye = rel;
        s.c = rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2] - s.half[0] * s.half[0];
        break;
      case Solid::Shape::Cylinder:
        s.eye = rel;
        s.c = rel[0] * rel[0] + rel[1] * rel[1] - s.half[0] * s.half[0];
        break;
      case Solid::Shape::Box:
        s.eye = {s.cosYaw * rel[0] + s.sinYaw * rel[1], -s.sinYaw * rel[0] + s.cosYaw * rel[1], rel[2]};
        break;
    }
  }
}

// The ray slope of each column: column_[u] = -(u + 0.5 - cx) / fx.
void Renderer::setColumns(const CameraView& camera, int w) {
  const double fx = focal(camera.width, camera.fovX), cx = camera.width / 2.0;
  for (int u = 0; u < w; ++u) {
    column_[static_cast<std::size_t>(u)] = -(u + 0.5 - cx) / fx;
    columnF_[static_cast<std::size_t>(u)] = static_cast<float>(column_[static_cast<std::size_t>(u)]);
  }
}

// Pixels per object, counted by runs (an object covers neighbouring pixels), over the part of
// the row that solids covered. A run is walked eight pixels at a time while they all match.
void Renderer::countObjectPixels(VisibleObjects& visible) const {
  const std::int8_t* objects = rowObject_.data();
  for (int u = rowObjectsFrom_; u < rowObjectsTo_;) {
    const std::int8_t object = objects[u];
    const std::uint64_t eight = 0x0101010101010101ULL * static_cast<std::uint8_t>(object);
    int end = u + 1;
    for (std::uint64_t word = 0; end + 8 <= rowObjectsTo_; end += 8) {
      std::memcpy(&word, objects + end, sizeof(word));
      if (word != eight) break;
    }
    while (end < rowObjectsTo_ && objects[end] == object) ++end;
    if (object >= 0) visible.objects[static_cast<std::size_t>(object)].pixels += end - u;
    u = end;
  }
}

// Keeps only what is in view, in candidate order.
void Renderer::keepInView(VisibleObjects& visible) {
  int kept = 0;
  for (int i = 0; i < visible.count; ++i)
    if (visible.objects[static_cast<std::size_t>(i)].pixels > 0)
      visible.objects[static_cast<std::size_t>(kept++)] = visible.objects[static_cast<std::size_t>(i)];
  visible.count = kept;
}

}  // namespace trot::sim
