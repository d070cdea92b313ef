#pragma once
// Object recognition on the blobs of one frame, with the restrictions of Jolly Pochie's report
// (2.1, 2.2, 3.2): ball, beacons, goals, players, field-line points. Distances and bearings come
// from the camera model at this frame's camera pose.
//
// Pixel thresholds are the report's, which were tuned at 412 px width (its camera's maximum);
// they scale with the image width (a 10 px edge at 412 px is 5 px at 208 px).
#include <array>
#include <cstdint>
#include <vector>

#include "trot/framework/fixed_vector.hpp"
#include "trot/framework/parameters.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_table.hpp"
#include "trot/vision/segmentation.hpp"

namespace trot::vision {

struct BeaconDefinition {
  SymbolicColor top = SymbolicColor::Pink;
  SymbolicColor bottom = SymbolicColor::Yellow;
  Vec2 field;  // mm, field frame; diagonal partners are found from it
};

struct GoalDefinition {
  SymbolicColor color = SymbolicColor::Yellow;
};

// The configurable recognition parameters (docs/parameters.md#vision).
#define TROT_RECOGNITION_PARAMETERS(P)                                                              \
  P(param::Float, ballDiameterMm, "vision.ball_diameter_mm", 80.0, (10.0, 500.0), "mm",             \
    "the ball's diameter, from which its distance follows")                                         \
  P(param::Float, skyElevationDeg, "vision.sky_elevation_deg", 25.0, (0.0, 90.0), "deg",            \
    "rays more than this above level are sky: segmentation starts below them")                      \
  P(param::Float, lineScanSpacingPx, "vision.line_scan_spacing_px", 16.0, (2.0, 200.0), "px",       \
    "spacing of the vertical field-line scan lines, at 412 px image width (scaled with the width)") \
  P(param::Bool, ballShapeTest, "vision.ball_shape_test", true, (), "",                             \
    "ball shape test (thickness, aspect, fill), diameter from a robust circle fit, a beacon's "     \
    "base no uniform; off: the report's rules (box, three-point circle when cut)")

struct RecognitionParameters {
  TROT_PARAMETERS(RecognitionParameters, TROT_RECOGNITION_PARAMETERS)
  float referenceWidthPx = 412.0F;
  // Ball (3.2): edge over 10 px, fill over 40 %, over 20 px when cut by the image edge.
  float ballMinLongerSidePx = 10.0F;
  float ballMinFill = 0.4F;
  float ballMinLongerSideAtEdgePx = 20.0F;
  // Beyond the report: a ball cut by the image edge whose side is not over 20 px is still taken
  // when the circle through three of its edge points shows at least this share of the ball in
  // view (its area over the circle's) and a diameter over the 10 px edge length. 0 keeps the
  // report's rule alone. At 208x160 a ball 1.5 m away is 10 px across, so the literal rule
  // refuses every ball beyond that which the image edge cuts.
  float ballEdgeMinCircleShare = 0.5F;
  // Beyond the report, the ball's shape: a ball is round. One not cut by the image edge needs
  // its shorter side at least this share of its longer and this fill of its box (a disc fills
  // 79 %); every candidate needs its shorter side over this many pixels (at the reference
  // width), so a strip where a pixel pair straddles a colour edge (its chroma the mean of a
  // saturated colour and grey) is not a ball.
  float ballMinAspect = 0.6F;
  float ballMinWholeFill = 0.55F;
  float ballMinShorterSidePx = 5.0F;
  float ballFitInlierPx = 1.0F;  // edge points within this of the fitted circle are its own
  int ballMaxUniformHits = 3;    // "red or white more than three times around" rejects
  int ballCandidates = 6;        // largest orange blobs tried, biggest first
  // Beacons (2.1.2), sizes from the field file.
  float beaconBandHeightMm = 100.0F;
  float beaconWhiteHeightMm = 200.0F;
  float beaconRadiusMm = 50.0F;        // the distance is to the axis, the bands are seen on the near side
  float beaconHeightTolerance = 1.0F;  // allowed offset from the expected row, in pair heights
  std::array<BeaconDefinition, 4> beacons = {
      BeaconDefinition{SymbolicColor::Pink, SymbolicColor::Yellow, {1350.0F, 1950.0F}},
      BeaconDefinition{SymbolicColor::Yellow, SymbolicColor::Pink, {1350.0F, -1950.0F}},
      BeaconDefinition{SymbolicColor::LightBlue, SymbolicColor::Pink, {-1350.0F, 1950.0F}},
      BeaconDefinition{SymbolicColor::Pink, SymbolicColor::LightBlue, {-1350.0F, -1950.0F}}};
  std::size_t beaconCount = 4;
  // Goals (2.1.2): green below, none above. Landmark id = index here (field file order).
  std::array<GoalDefinition, 2> goals = {GoalDefinition{SymbolicColor::LightBlue},
                                         GoalDefinition{SymbolicColor::Yellow}};
  std::size_t goalCount = 2;
  float goalHeightMm = 300.0F;
  float goalDepthMm = 300.0F;  // a side wall's length on the ground, to tell its outer face
  float goalMinAreaPx = 40.0F;
  // Goal posts: the lowest point of the goal's bottom outline in its left and right half (the
  // front posts are the goal's nearest points), reported when it lies inside the image, at
  // least this many rows below the outline where the blob ends, with green below it.
  float goalPostMinDropPx = 2.0F;
  // Players (2.2): red or blue uniform, edge over 3 px, area over 5 px, white beside.
  float playerMinLongerSidePx = 3.0F;
  float playerMinAreaPx = 5.0F;
  float playerUniformHeightMm = 100.0F;  // ground-plane height of the uniform's lower edge
  // Field lines: white runs between green on vertical scan lines (lineScanSpacingPx apart).
  float lineMaxRangeMm = 4000.0F;
};

enum class ObjectKind : std::uint8_t { Ball, Beacon, Goal, Player, GoalPostLeft, GoalPostRight };

// One recognised object with its image evidence, for `trot detect` and the tests.
struct DetectedObject {
  ObjectKind kind = ObjectKind::Ball;
  std::uint8_t id = 0;  // beacon or goal index
  std::array<SymbolicColor, 2> colors{};
  std::int32_t x = 0;  // bounding box
  std::int32_t y = 0;
  std::int32_t w = 0;
  std::int32_t h = 0;
  float bearing = 0.0F;
  float distanceMm = 0.0F;
  float distanceSigmaMm = 0.0F;
  float confidence = 0.0F;
  Vec2 centerPx;
  float diameterPx = 0.0F;
  bool threePointCircle = false;
};

// Why ball candidates were turned down, for tests and statistics.
enum class BallRejection : std::uint8_t {
  None,
  TooSmall,
  LowFill,
  EdgeTooSmall,
  BeaconBoundary,
  Uniform,
  NoGreen,
  TooThin,   // shorter side too short: an edge strip
  NotRound,  // whole in view, but too elongated or too sparse for a disc
};

// The rejection's name in reports: "accepted", "too_small", "low_fill", ...
const char* ballRejectionName(BallRejection r);

struct VisionResult {
  BallPercept ball;
  LandmarkPercepts landmarks;
  PlayerPercepts players;
  LinePointPercepts linePoints;
  FixedVector<DetectedObject, 24> objects;
  FixedVector<BallRejection, 8> ballRejections;  // per candidate tried, biggest first
  float horizonLeftRow = 0.0F;                   // horizon at the first and last column
  float horizonRightRow = 0.0F;
  int firstRow = 0;  // first row segmented (below the sky)
  void clear();
};

struct Circle {
  float cx = 0.0F;
  float cy = 0.0F;
  float radius = 0.0F;
};
// The circle through three points; false when they are (nearly) on one line.
bool circleThroughPoints(float x0, float y0, float x1, float y1, float x2, float y2, Circle& out);
// A circle fitted to edge points, robust to strays (an orange pixel of the hall beside the ball,
// a notch where a line crosses it): of the three-point circles (the report's construction)
// through points a third of the list apart, tried from 12 starts, the one with the most points
// within `inlierPx`; then the least-squares circle (algebraic) through its inliers, twice.
// False with fewer than 5 points or when no triple spans a circle.
bool fitCircle(const Vec2* points, std::size_t count, float inlierPx, Circle& out);

// The first row worth segmenting: below the sky line at both image ends.
int skyLineRow(const CameraModel& camera, const RecognitionParameters& parameters);

namespace detail {
struct RecognitionFrame;  // one frame as the recogniser's steps read it (src/recognition_frame.hpp)
}

class Recognizer {
 public:
  explicit Recognizer(const RecognitionParameters& parameters = {}, std::size_t maxBlobs = 8192);
  const RecognitionParameters& parameters() const { return parameters_; }

  // Fills `out` from one segmented frame. Allocates nothing.
  void recognize(const Segmenter& segments, const std::uint8_t* yuyv, const ColorTable& table,
                 const CameraModel& camera, VisionResult& out);

 private:
  using Frame = detail::RecognitionFrame;
  class GoalPostFinder;  // findGoalPosts' steps
  void findBall(const Frame& f, VisionResult& out);
  void findBeacons(const Frame& f, VisionResult& out);
  void findGoals(const Frame& f, VisionResult& out);
  void findGoalPosts(const Frame& f, std::size_t goal, std::int32_t blobIndex, const Blob& g, VisionResult& out);
  void findPlayers(const Frame& f, VisionResult& out);
  void findLinePoints(const Frame& f, VisionResult& out);
  // The scan columns' white and green bits per row, from the segmenter's runs (no table lookups).
  void fillLineScan(const Frame& f, int spacing, int columns);

  RecognitionParameters parameters_;
  std::vector<std::uint8_t> usedBlob_;  // blobs taken by a beacon, so goals skip them
  // The goal blob's outline in the image turned by the camera's roll: per column, its lowest row
  // (-1: none), and whether that pixel lies on the image border.
  std::vector<std::uint8_t> bottomOnBorder_;
  std::vector<std::int32_t> bottomRow_;
  static constexpr std::size_t kMaxEdgePoints = 2 * 480 + 2;
  std::vector<Vec2> edgePoints_;  // the ball candidate's edge points, for the circle fit
  // Per row and field-line scan column: bit 0 white, bit 1 green (row-major, lineScanColumns_ wide).
  std::size_t lineScanColumns_ = 0;
  std::vector<std::uint8_t> lineScan_;
};

}  // namespace trot::vision

namespace trot {
struct FieldModel;
}
namespace trot::vision {
// Beacon colours and places, goal colours and object sizes from the field file.
void applyField(const FieldModel& field, RecognitionParameters& parameters);
}  // namespace trot::vision
