// Recognizer::findBall (3.2): the largest orange blobs in turn, until one passes the report's
// restrictions and the shape test; its distance from the angle its fitted circle spans.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "recognition_frame.hpp"

namespace trot::vision {
namespace {
using Frame = detail::RecognitionFrame;

// The ball's boundary points that are not on the image border: run ends away from the left and
// right edges (a run cut by the top or bottom edge still ends on the circle), and the middle of
// the top and bottom rows above and below them when those are not on the border.
std::size_t edgePoints(const Frame& f, std::int32_t blobIndex, const Blob& blob, bool topAndBottom,
                       std::vector<Vec2>& points) {
  const auto& runs = f.segments.runs();
  std::size_t n = 0;
  const auto add = [&](float x, float y) {
    if (n < points.size()) points[n++] = Vec2{x, y};
  };
  for (std::size_t i = static_cast<std::size_t>(blob.firstRun); i < f.segments.runCount(); ++i) {
    const Run& r = runs[i];
    if (static_cast<std::int32_t>(r.y) > blob.y1) break;
    if (r.blob != blobIndex) continue;
    if (r.x0 > 0) add(static_cast<float>(r.x0) - 0.5F, static_cast<float>(r.y));
    if (r.x1 < f.width - 1) add(static_cast<float>(r.x1) + 0.5F, static_cast<float>(r.y));
    const bool topRow = topAndBottom && static_cast<std::int32_t>(r.y) == blob.y0 && !blob.touchesTop;
    const bool bottomRow = topAndBottom && static_cast<std::int32_t>(r.y) == blob.y1 && !blob.touchesBottom;
    const float middle = static_cast<float>(r.x0 + r.x1) / 2.0F;
    if (topRow) add(middle, static_cast<float>(r.y) - 0.5F);
    if (bottomRow) add(middle, static_cast<float>(r.y) + 0.5F);
  }
  return n;
}

// The report's circle (3.2, Figure 3.1): through the first edge point A, the one farthest from
// it B, and the one farthest from line AB, the widest inscribed triangle.
bool threePointCircle(const Vec2* p, std::size_t n, Circle& circle) {
  if (n == 0) return false;
  std::size_t b = 0, c = 0;
  float best = -1.0F;
  for (std::size_t i = 0; i < n; ++i) {
    const float d = (p[i].x - p[0].x) * (p[i].x - p[0].x) + (p[i].y - p[0].y) * (p[i].y - p[0].y);
    if (d > best) best = d, b = i;
  }
  best = -1.0F;
  for (std::size_t i = 0; i < n; ++i) {
    const float d = std::abs((p[b].x - p[0].x) * (p[i].y - p[0].y) - (p[b].y - p[0].y) * (p[i].x - p[0].x));
    if (d > best) best = d, c = i;
  }
  return circleThroughPoints(p[0].x, p[0].y, p[b].x, p[b].y, p[c].x, p[c].y, circle);
}

// The report's centre and diameter: the bounding box when the whole ball is in view, else the
// three-point circle when that fits the blob's size.
Circle reportCircle(const Frame& f, std::int32_t blobIndex, const Blob& b, std::vector<Vec2>& points,
                    bool& threePoint) {
  const auto longer = static_cast<float>(b.longerSide());
  Circle circle{static_cast<float>(b.x0 + b.x1) / 2.0F, static_cast<float>(b.y0 + b.y1) / 2.0F, longer / 2.0F};
  threePoint = false;
  Circle fitted;
  if (b.touchesEdge() && threePointCircle(points.data(), edgePoints(f, blobIndex, b, false, points), fitted) &&
      fitted.radius * 2.0F >= longer * 0.9F && fitted.radius * 2.0F <= longer * 6.0F) {
    circle = fitted;
    threePoint = true;
  }
  return circle;
}

// Centre and diameter: the circle fitted to the blob's edge points (3.2, Figure 3.1's three-point
// circle made robust with more points) when it fits the blob's size, else the bounding box.
// `threePoint`: the ball is cut by the image edge and the fitted circle gives its size.
Circle ballCircle(const RecognitionParameters& p, const Frame& f, std::int32_t blobIndex, const Blob& b,
                  std::vector<Vec2>& points, bool& threePoint) {
  const auto longer = static_cast<float>(b.longerSide());
  Circle circle{static_cast<float>(b.x0 + b.x1) / 2.0F, static_cast<float>(b.y0 + b.y1) / 2.0F, longer / 2.0F};
  threePoint = false;
  Circle fitted;
  if (!fitCircle(points.data(), edgePoints(f, blobIndex, b, true, points), p.ballFitInlierPx, fitted)) return circle;
  const float diameter = fitted.radius * 2.0F;
  if (b.touchesEdge()) {
    if (diameter >= longer * 0.9F && diameter <= longer * 6.0F) {
      circle = fitted;
      threePoint = true;
    }
  } else if (diameter >= longer * 0.75F && diameter <= longer * 1.25F) {
    circle = fitted;
  }
  return circle;
}

// A ball cut by the image edge whose side is short: taken only when its fitted circle shows most
// of it in view (RecognitionParameters::ballEdgeMinCircleShare).
bool edgeBallInView(const RecognitionParameters& p, const Frame& f, const Blob& b, const Circle& circle,
                    bool threePoint) {
  const float circleArea = std::numbers::pi_v<float> * circle.radius * circle.radius;
  return p.ballEdgeMinCircleShare > 0.0F && threePoint &&
         static_cast<float>(b.area) >= p.ballEdgeMinCircleShare * circleArea &&
         circle.radius * 2.0F > p.ballMinLongerSidePx * f.scale;
}

// A yellow-pink beacon boundary: one of the two colours above the blob, the other below.
bool onBeaconBoundary(const Frame& f, const Blob& b) {
  const std::int32_t reach = b.height();
  const int columns[3] = {static_cast<int>(b.cx), b.x0 + b.width() / 4, b.x1 - b.width() / 4};
  bool yellowAbove = false;
  bool pinkAbove = false;
  bool yellowBelow = false;
  bool pinkBelow = false;
  for (const int x : columns) {
    yellowAbove = yellowAbove || f.vertical(x, b.y0 - 1, b.y0 - reach, SymbolicColor::Yellow);
    pinkAbove = pinkAbove || f.vertical(x, b.y0 - 1, b.y0 - reach, SymbolicColor::Pink);
    yellowBelow = yellowBelow || f.vertical(x, b.y1 + 1, b.y1 + reach, SymbolicColor::Yellow);
    pinkBelow = pinkBelow || f.vertical(x, b.y1 + 1, b.y1 + reach, SymbolicColor::Pink);
  }
  return (b.y0 > 0 && b.y1 < f.height - 1) && ((yellowAbove && pinkBelow) || (pinkAbove && yellowBelow));
}

// Whether white at (x, y) is a beacon's base: a band colour above it on its column, within the
// base's height (it is 2.5 ball diameters tall, and beyond the ball). A ball at a beacon's foot
// is no ball on a robot.
bool beaconBase(const Frame& f, int x, int y, const Circle& ball) {
  const int reach = static_cast<int>(6.0F * ball.radius) + 4;
  for (const SymbolicColor band : {SymbolicColor::Pink, SymbolicColor::Yellow, SymbolicColor::LightBlue})
    if (f.vertical(x, y - 1, y - reach, band)) return true;
  return false;
}

// Around the ball: red or white (not orange) more than three times means a uniform; no green at
// all means a ball off the field. None when neither.
BallRejection checkSurroundings(const RecognitionParameters& p, const Frame& f, const Circle& circle) {
  constexpr int kRingSamples = 12;
  int uniformHits = 0;
  int inside = 0;
  bool green = false;
  for (int ring = 0; ring < 2; ++ring) {
    const float radius = ring == 0 ? circle.radius * 1.3F + 2.0F : circle.radius * 2.0F + 3.0F;
    for (int k = 0; k < kRingSamples; ++k) {
      const float angle = 2.0F * std::numbers::pi_v<float> * static_cast<float>(k) / kRingSamples;
      const int x = static_cast<int>(std::lround(circle.cx + radius * std::cos(angle)));
      const int y = static_cast<int>(std::lround(circle.cy + radius * std::sin(angle)));
      if (x < 0 || y < 0 || x >= f.width || y >= f.height) continue;
      const ColorMask m = f.at(x, y);
      ++inside;
      green = green || hasColor(m, SymbolicColor::Green);
      if (ring == 0 && !hasColor(m, SymbolicColor::Orange) &&
          (hasColor(m, SymbolicColor::Red) ||
           (hasColor(m, SymbolicColor::White) && !(p.ballShapeTest && beaconBase(f, x, y, circle)))))
        ++uniformHits;
    }
  }
  if (uniformHits > p.ballMaxUniformHits) return BallRejection::Uniform;
  if (inside > 0 && !green) return BallRejection::NoGreen;
  return BallRejection::None;
}

// Why orange blob `b` is not the ball, None when it is; then `circle` is its circle.
BallRejection checkBall(const RecognitionParameters& p, const Frame& f, std::int32_t blobIndex, const Blob& b,
                        std::vector<Vec2>& points, Circle& circle, bool& threePoint) {
  const auto longer = static_cast<float>(b.longerSide());
  const auto shorter = static_cast<float>(std::min(b.width(), b.height()));
  if (longer <= p.ballMinLongerSidePx * f.scale) return BallRejection::TooSmall;
  if (b.fill() <= p.ballMinFill) return BallRejection::LowFill;
  if (p.ballShapeTest && shorter <= p.ballMinShorterSidePx * f.scale) return BallRejection::TooThin;
  if (p.ballShapeTest && !b.touchesEdge() && (shorter < p.ballMinAspect * longer || b.fill() < p.ballMinWholeFill))
    return BallRejection::NotRound;
  circle = p.ballShapeTest ? ballCircle(p, f, blobIndex, b, points, threePoint)
                           : reportCircle(f, blobIndex, b, points, threePoint);
  if (b.touchesEdge() && longer <= p.ballMinLongerSideAtEdgePx * f.scale &&
      !edgeBallInView(p, f, b, circle, threePoint))
    return BallRejection::EdgeTooSmall;
  if (onBeaconBoundary(f, b)) return BallRejection::BeaconBoundary;
  return checkSurroundings(p, f, circle);
}

// The ball percept and its object from the blob and its circle.
void reportBall(const RecognitionParameters& p, const Frame& f, const Blob& b, const Circle& circle, bool threePoint,
                VisionResult& out) {
  const float diameterPx = circle.radius * 2.0F;
  // The angle the ball spans, between the rays through the two ends of a diameter (on a line
  // through the centre, so the plane of the two rays holds the ball's centre): away from the
  // optical axis a ball's image is stretched (up to 1/cos^2 of the angle off the axis, 28 % at
  // the image edge), which diameter / focal length would read as a nearer ball.
  const bool wide = threePoint || b.width() >= b.height();
  const float rx = wide ? circle.radius : 0.0F;
  const float ry = wide ? 0.0F : circle.radius;
  const float theta =
      std::max(f.camera.angleBetween(circle.cx - rx, circle.cy - ry, circle.cx + rx, circle.cy + ry), 1e-4F);
  const float toCentre = p.ballDiameterMm / 2.0F / std::sin(theta / 2.0F);
  const Eigen::Vector3f centre = f.camera.position() + toCentre * f.camera.ray(circle.cx, circle.cy);
  const float distance = std::hypot(centre.x(), centre.y());
  BallPercept& ball = out.ball;
  ball.seen = true;
  ball.position = {centre.x(), centre.y()};
  ball.distanceMm = distance;
  ball.bearing = std::atan2(centre.y(), centre.x());
  ball.centerPx = {circle.cx, circle.cy};
  ball.diameterPx = diameterPx;
  ball.confidence = std::clamp(b.fill() / (std::numbers::pi_v<float> / 4.0F), 0.0F, 1.0F) * (threePoint ? 0.8F : 1.0F);
  // One pixel of diameter error, doubled for a fitted circle.
  ball.distanceSigmaMm = distance * (threePoint ? 2.0F : 1.0F) / std::max(diameterPx, 1.0F) + 0.02F * distance;
  DetectedObject* o = out.objects.emplace();
  if (o == nullptr) return;
  *o = blobObject(ObjectKind::Ball, SymbolicColor::Orange, SymbolicColor::None, b);
  o->bearing = ball.bearing;
  o->distanceMm = ball.distanceMm;
  o->distanceSigmaMm = ball.distanceSigmaMm;
  o->confidence = ball.confidence;
  o->centerPx = ball.centerPx;
  o->diameterPx = diameterPx;
  o->threePointCircle = threePoint;
}
}  // namespace

const char* ballRejectionName(BallRejection r) {
  switch (r) {
    case BallRejection::None:
      return "accepted";
    case BallRejection::TooSmall:
      return "too_small";
    case BallRejection::LowFill:
      return "low_fill";
    case BallRejection::EdgeTooSmall:
      return "edge_too_small";
    case BallRejection::BeaconBoundary:
      return "beacon_boundary";
    case BallRejection::Uniform:
      return "uniform";
    case BallRejection::NoGreen:
      return "no_green";
    case BallRejection::TooThin:
      return "too_thin";
    case BallRejection::NotRound:
      return "not_round";
  }
  return "?";
}

void Recognizer::findBall(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  const std::size_t candidates = std::min<std::size_t>(f.segments.colorBlobCount(SymbolicColor::Orange),
                                                       static_cast<std::size_t>(p.ballCandidates));
  for (std::size_t rank = 0; rank < candidates; ++rank) {
    const Blob& b = f.segments.colorBlob(SymbolicColor::Orange, rank);
    Circle circle;
    bool threePoint = false;
    const BallRejection why =
        checkBall(p, f, f.segments.colorBlobIndex(SymbolicColor::Orange, rank), b, edgePoints_, circle, threePoint);
    out.ballRejections.push_back(why);
    if (why != BallRejection::None) continue;
    reportBall(p, f, b, circle, threePoint, out);
    return;
  }
}

}  // namespace trot::vision
