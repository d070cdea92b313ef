#pragma once
// The simulator's camera: ray-casts the field (carpet, white lines, goals, beacons, ball and
// robots in red or blue uniforms) from a camera pose into YUV422 (YUYV) pixels, with lighting
// that varies over the field, ball shading, sensor noise and a little blur. With each image comes
// a ground-truth label image (one trot::SymbolicColor code per pixel, 0 = unlabelled) and the
// true place of every object in view, for training and scoring the vision.
//
//   trot::sim::Renderer renderer(field, trot::sim::RenderOptions{}, seed);
//   renderer.render(scene, camera, yuyv, labels, visible);
//
// Nothing here allocates after construction, so it can run inside the lockstep loop.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "trot/framework/field_model.hpp"
#include "trot/hal/types.hpp"
#include "trot/util/rng.hpp"

namespace trot::sim {

// Where the camera is and where it looks, in the field frame (mm; x towards the yellow goal,
// z up). `rotation` is row-major camera-to-field; the camera's x axis is the optical axis, y is
// image-left and z image-up (the kinematics convention of trot/motion/kinematics.hpp).
struct CameraView {
  std::array<double, 3> position{0.0, 0.0, 250.0};
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  int width = 208;
  int height = 160;
  double fovX = 56.9 * 3.14159265358979323846 / 180.0;  // rad
  double fovY = 45.2 * 3.14159265358979323846 / 180.0;
};

// A camera looking along `yaw` (field frame) with `pitch` (positive: down) from (x, y, z).
CameraView cameraLookingAt(double x, double y, double z, double yaw, double pitch);

// Projects a field point to pixel coordinates (u right, v down; pixel centres at +0.5).
// False when the point is behind the camera.
bool project(const CameraView& camera, const std::array<double, 3>& point, double& u, double& v);

// The carpet's colour at a field point: a line (or the centre circle) is white, the rest of the
// carpet green, beyond it nothing. `lines` is field.lines().
SymbolicColor carpetColour(const FieldModel& field, const std::vector<LineSegment>& lines, double x, double y);

constexpr std::size_t kMaxSceneRobots = 16;
enum class Uniform : std::uint8_t { Red, Blue };

struct SceneRobot {
  double x = 0.0;  // mm, body centre
  double y = 0.0;
  double theta = 0.0;  // rad
  Uniform uniform = Uniform::Red;
  bool present = false;
};

struct Scene {
  double ballX = 0.0;
  double ballY = 0.0;
  std::array<SceneRobot, kMaxSceneRobots> robots{};
  int skipRobot = -1;  // the robot that carries the camera does not see its own body
};

enum class ObjectKind : std::uint8_t { Ball, Goal, Beacon, Robot };
struct VisibleObject {
  ObjectKind kind = ObjectKind::Ball;
  int index = 0;                     // goal 0/1, beacon index, robot index
  std::array<double, 3> position{};  // mm, field frame: ball centre, goal centre, beacon/robot base
  double u = 0.0;                    // pixel where `position` projects (may lie outside the image)
  double v = 0.0;
  int pixels = 0;  // labelled pixels of this object in the image
};
struct VisibleObjects {
  std::array<VisibleObject, 32> objects{};
  int count = 0;
};

// A material's colour under white light of level 1 (RGB, 0-255).
struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};
// Materials are the label codes (SymbolicColor; None is the hall) and, beyond them, surfaces
// that belong to no colour class: those render in their own colour and are labelled 0.
constexpr std::uint8_t kRobotBodyMaterial = 10;
constexpr std::size_t kMaterialCount = 11;
using Palette = std::array<Rgb, kMaterialCount>;
// The colours of the simulator's own venue (the one the shipped colour table is learnt on).
Palette defaultPalette();

struct RenderOptions {
  double noiseY = 4.0;  // amplitude of the per-pixel luma noise (uniform, +-)
  double noiseUV = 2.0;
  double lightingVariation = 0.15;  // fraction of brightness that varies across the field
  bool blur = true;                 // 3-tap horizontal blur, as from a cheap lens
  Palette palette = defaultPalette();
  std::array<double, 3> lightColour{1.0, 1.0, 1.0};  // RGB gain of the hall's light
  double lightLevel = 1.0;                           // its brightness
  // What the robots' bodies (below the uniform, and the head) are made of: white plastic, or
  // kRobotBodyMaterial for bodies of no colour class.
  std::uint8_t robotBody = static_cast<std::uint8_t>(SymbolicColor::White);
  // A camera that stands still (the same pose on consecutive frames) sees the same ground: keep
  // it and reuse it, the same pixels for less work (and up to 6 bytes a pixel of store).
  bool reuseStillGround = true;
};

class Renderer {
 public:
  Renderer(const FieldModel& field, RenderOptions options, std::uint64_t seed);
  // Fills width*height*2 bytes of YUYV and width*height labels (labels may be null).
  void render(const Scene& scene, const CameraView& camera, std::uint8_t* yuyv, std::uint8_t* labels,
              VisibleObjects& visible);
  // Frames whose ground came from the still camera's store.
  std::uint64_t groundReuses() const { return groundReuses_; }

 private:
  // One solid in the frame's scene: a box turned about z, a vertical cylinder or a sphere.
  struct Solid {
    enum class Shape : std::uint8_t { Box, Cylinder, Sphere } shape = Shape::Box;
    std::array<double, 3> center{};  // box centre, cylinder base centre, sphere centre
    std::array<double, 3> half{};    // box half extents; cylinder radius, -, height; sphere radius
    double cosYaw = 1.0;
    double sinYaw = 0.0;
    SymbolicColor colour = SymbolicColor::White;
    int object = -1;                     // index into the frame's visible-object candidates
    int beacon = -1;                     // for beacon cylinders: which beacon, for its bands
    int u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // screen rectangle that may contain it
    // Per frame: the camera in the solid's frame (box: turned by -yaw; others: relative to the
    // centre) and the constant term of the quadric (sphere, cylinder).
    std::array<double, 3> eye{};
    double c = 0.0;
    float light = 1.0F;  // the hall lighting at the solid's centre (its base for beacons, robots)
  };
  using V3 = std::array<double, 3>;
  // The frame's solids (ball, goals, beacons, robots) on the screen, and their visible-object
  // candidates.
  void buildSolids(const Scene& scene, const CameraView& camera, VisibleObjects& visible);
  void addBall(const Scene& scene, const CameraView& camera, VisibleObjects& visible);
  void addGoals(const CameraView& camera, VisibleObjects& visible);
  void addBeacons(const CameraView& camera, VisibleObjects& visible);
  void addRobots(const Scene& scene, const CameraView& camera, VisibleObjects& visible);
  // A visible-object candidate; its index, or -1 when there is no room.
  static int candidate(const CameraView& camera, VisibleObjects& visible, ObjectKind kind, int index,
                       const V3& position);
  void addSolid(const CameraView& camera, Solid solid);
  static bool cornersInCamera(const CameraView& camera, const Solid& solid, std::array<V3, 8>& corners);
  static bool placeOnScreen(const CameraView& camera, Solid& solid);
  void placeCamera(const V3& origin);
  void setColumns(const CameraView& camera, int w);
  // One image row: the ground (or the hall or the sky) under every pixel, then each solid whose
  // screen rectangle covers the row, nearest hit wins (a depth test per pixel).
  void traceRow(const V3& origin, const V3& base, const V3& step, int v, int w);
  // The row's ground cells (rowCell_, rowLightCell_) and ray lengths to the ground (rowT_), then
  // their colours and light.
  void groundCells(const V3& origin, const V3& base, const V3& step, int w);
  void groundRow(const V3& origin, const V3& base, const V3& step, int v, int w);
  void planGround(const CameraView& camera);
  // The row's ground pass when every ray of it points above the horizon; false otherwise.
  bool skyRow(const V3& origin, const V3& base, const V3& step, int w);
  void colourGround(const V3& base, const V3& step, int w);
  // One solid's hits on the row, columns solid.u0 to u1.
  void traceSphere(const Solid& solid, const V3& base, const V3& step, int u1);
  void traceCylinder(const Solid& solid, const V3& base, const V3& step, int u1);
  void traceBox(const Solid& solid, const V3& base, const V3& step, int u1);
  // The row's pixels per object into `visible`, and at the end of the frame the objects in view.
  void countObjectPixels(VisibleObjects& visible) const;
  static void keepInView(VisibleObjects& visible);
  // The hall lighting at a field point, clamped to the carpet's edge (objects take the lighting
  // of the carpet below them).
  float lightAt(double x, double y) const;

  // The carpet precomputed at 10 mm cells (white or green, one bit each, and the separable hall
  // lighting), shared by every renderer of the same field and lighting: in a match the eight
  // robots' renderers then read one 34 KB map instead of eight byte maps that crowd the cache.
  struct GroundMap;
  static std::shared_ptr<const GroundMap> sharedGround(const FieldModel& field, double lightingVariation);
  std::shared_ptr<const GroundMap> ground_;

  // Sensor noise, drawn once at construction: integer offsets for each YUYV pixel pair (two Y,
  // one U, one V), kept as three planes. Each row reads consecutive pairs from one of
  // kNoisePairs offsets drawn from the seeded Rng.
  static constexpr std::size_t kNoisePairs = 4096;
  std::vector<std::int16_t> noiseY_;  // 2 per pair
  std::vector<std::int16_t> noiseU_;
  std::vector<std::int16_t> noiseV_;

  // Light is quantised to 1/kLightSteps (0 .. 255 / kLightSteps), so shading is a table lookup
  // per pixel: Y(colour) * light, and U, V (centred on 0) * min(light, 1).
  static constexpr int kLightSteps = 64;
  static std::uint8_t quantiseLight(float light);
  struct Shade {
    std::int16_t y, u, v, unused;
  };
  std::array<std::array<Shade, 256>, 16> shade_{};  // by colour code and quantised light
  void shadeRow(std::uint8_t* out, std::size_t noiseOffset, int w);
  void shadeLookups(int w);
  void writeLabels(std::uint8_t* labels, int w) const;

  FieldModel field_;
  RenderOptions options_;
  Rng rng_;
  std::array<Solid, 64> solids_{};
  int solidCount_ = 0;
  // One row's worth of per-pixel state, and the per-column ray slope.
  std::array<double, hal::kMaxCameraWidth> column_{};
  std::array<float, hal::kMaxCameraWidth> columnF_{};
  std::array<float, hal::kMaxCameraWidth> rowT_{};
  std::array<std::int32_t, hal::kMaxCameraWidth> rowCell_{};  // the ground cell's bit under each pixel, or -1
  std::array<std::int32_t, hal::kMaxCameraWidth> rowLightCell_{};
  std::array<std::uint8_t, hal::kMaxCameraWidth> rowLight_{};  // quantised, see kLightSteps
  std::array<std::uint8_t, hal::kMaxCameraWidth> rowColour_{};
  std::array<std::int8_t, hal::kMaxCameraWidth> rowObject_{};
  std::array<std::int16_t, hal::kMaxCameraWidth> rowShadeY_{};  // before noise; U and V summed over the pair
  std::array<std::int16_t, hal::kMaxCameraWidth / 2> rowShadeU_{};
  std::array<std::int16_t, hal::kMaxCameraWidth / 2> rowShadeV_{};
  std::array<std::uint8_t, hal::kMaxCameraWidth> rowY_{};
  std::array<std::uint8_t, hal::kMaxCameraWidth / 2> rowU_{};
  std::array<std::uint8_t, hal::kMaxCameraWidth / 2> rowV_{};
  bool rowSky_ = false;  // the row's ground pass saw only the hall wall
  // The ground of a still camera (rowT_, rowColour_, rowLight_, rowSky_ of every row), allocated
  // at construction: Keep writes it while tracing, Reuse reads it instead of tracing.
  enum class Still : std::uint8_t { Trace, Keep, Reuse } still_ = Still::Trace;
  CameraView lastCamera_;
  CameraView stillCamera_;
  bool haveLast_ = false;
  bool stillValid_ = false;
  std::uint64_t groundReuses_ = 0;
  std::vector<float> stillT_;
  std::vector<std::uint8_t> stillColour_;
  std::vector<std::uint8_t> stillLight_;
  std::vector<std::uint8_t> stillSky_;
  int rowObjectsFrom_ = 0;  // the columns [from, to) of this row that solids covered
  int rowObjectsTo_ = 0;
};

}  // namespace trot::sim
