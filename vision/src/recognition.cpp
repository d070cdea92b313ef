#include "trot/vision/recognition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "goal_outline.hpp"

namespace trot::vision {

void VisionResult::clear() {
  ball = {};
  landmarks.landmarks.clear();
  players.players.clear();
  linePoints.points.clear();
  objects.clear();
  ballRejections.clear();
  horizonLeftRow = 0.0F;
  horizonRightRow = 0.0F;
  firstRow = 0;
}

bool circleThroughPoints(float x0, float y0, float x1, float y1, float x2, float y2, Circle& out) {
  // Perpendicular bisectors, solved in coordinates relative to the first point.
  const double bx = static_cast<double>(x1 - x0);
  const double by = static_cast<double>(y1 - y0);
  const double cx = static_cast<double>(x2 - x0);
  const double cy = static_cast<double>(y2 - y0);
  const double d = 2.0 * (bx * cy - by * cx);
  const double scale = (bx * bx + by * by) * (cx * cx + cy * cy);
  if (scale <= 0.0 || std::abs(d) < 1e-9 * std::sqrt(scale)) return false;
  const double b2 = bx * bx + by * by;
  const double c2 = cx * cx + cy * cy;
  const double ux = (cy * b2 - by * c2) / d;
  const double uy = (bx * c2 - cx * b2) / d;
  out.cx = static_cast<float>(static_cast<double>(x0) + ux);
  out.cy = static_cast<float>(static_cast<double>(y0) + uy);
  out.radius = static_cast<float>(std::sqrt(ux * ux + uy * uy));
  return true;
}

int skyLineRow(const CameraModel& camera, const RecognitionParameters& parameters) {
  const int width = camera.intrinsics().width;
  const int height = camera.intrinsics().height;
  const float elevation = parameters.skyElevationDeg * std::numbers::pi_v<float> / 180.0F;
  const float row =
      std::min(camera.elevationRow(0.0F, elevation), camera.elevationRow(static_cast<float>(width - 1), elevation));
  if (!std::isfinite(row) || row <= 0.0F) return 0;
  return row >= static_cast<float>(height) ? height : static_cast<int>(row);
}

namespace {
struct GoalModelSide {
  int from;
  int to;
  ObjectKind kind;
};
}  // namespace

struct Recognizer::Frame {
  const Segmenter& segments;
  const std::uint8_t* yuyv;
  const ColorTable& table;
  const CameraModel& camera;
  int width;
  int height;
  float scale;  // image width over the reference width
  float scale2;

  ColorMask at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return 0;
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    const std::uint8_t* p = yuyv + (row + static_cast<std::size_t>(x)) * 2;
    const std::uint8_t* pair = yuyv + (row + static_cast<std::size_t>(x & ~1)) * 2;
    return table.lookup(p[0], pair[1], pair[3]);
  }
  // Whether `color` occurs on column x between rows from and to (inclusive, either order).
  bool vertical(int x, int from, int to, SymbolicColor color) const {
    const int step = to >= from ? 1 : -1;
    from = std::clamp(from, 0, height - 1);
    to = std::clamp(to, 0, height - 1);
    if (x < 0 || x >= width) return false;
    for (int y = from;; y += step) {
      if (hasColor(at(x, y), color)) return true;
      if (y == to) return false;
    }
  }
  bool horizontal(int y, int from, int to, SymbolicColor color) const {
    const int step = to >= from ? 1 : -1;
    from = std::clamp(from, 0, width - 1);
    to = std::clamp(to, 0, width - 1);
    if (y < 0 || y >= height) return false;
    for (int x = from;; x += step) {
      if (hasColor(at(x, y), color)) return true;
      if (x == to) return false;
    }
  }
};

Recognizer::Recognizer(const RecognitionParameters& parameters, std::size_t maxBlobs)
    : parameters_(parameters), usedBlob_(maxBlobs, 0), bottomOnBorder_(640, 0), bottomRow_(640, -1) {}

void Recognizer::recognize(const Segmenter& segments, const std::uint8_t* yuyv, const ColorTable& table,
                           const CameraModel& camera, VisionResult& out) {
  out.clear();
  const int width = segments.width();
  const int height = segments.height();
  out.firstRow = segments.firstRow();
  if (yuyv == nullptr || width <= 0 || height <= 0) return;
  out.horizonLeftRow = camera.horizonRow(0.0F);
  out.horizonRightRow = camera.horizonRow(static_cast<float>(width - 1));
  const float scale = static_cast<float>(width) / parameters_.referenceWidthPx;
  const Frame f{segments, yuyv, table, camera, width, height, scale, scale * scale};
  std::fill(usedBlob_.begin(),
            usedBlob_.begin() + static_cast<std::ptrdiff_t>(std::min(usedBlob_.size(), segments.blobCount())), 0);
  findBall(f, out);
  findBeacons(f, out);
  findGoals(f, out);
  findPlayers(f, out);
  findLinePoints(f, out);
}

bool Recognizer::ballDiameterFromEdgePoints(const Frame& f, std::int32_t blobIndex, const Blob& blob,
                                            Circle& circle) const {
  // Boundary points of the ball that are not on the image border: run ends away from the left
  // and right edges (a run cut by the top or bottom edge still ends on the circle).
  const auto& runs = f.segments.runs();
  float ax = 0.0F;
  float ay = 0.0F;
  bool haveA = false;
  // A: the first boundary point; B: the one farthest from A; C: the farthest from line AB.
  // That is the widest inscribed triangle the report's Figure 3.1 draws.
  const auto forEachPoint = [&](auto&& visit) {
    for (std::size_t i = static_cast<std::size_t>(blob.firstRun); i < f.segments.runCount(); ++i) {
      const Run& r = runs[i];
      if (r.blob != blobIndex) continue;
      if (r.x0 > 0) visit(static_cast<float>(r.x0) - 0.5F, static_cast<float>(r.y));
      if (r.x1 < f.width - 1) visit(static_cast<float>(r.x1) + 0.5F, static_cast<float>(r.y));
      if (static_cast<std::int32_t>(r.y) > blob.y1) break;
    }
  };
  forEachPoint([&](float x, float y) {
    if (!haveA) {
      ax = x;
      ay = y;
      haveA = true;
    }
  });
  if (!haveA) return false;
  float bx = ax;
  float by = ay;
  float best = -1.0F;
  forEachPoint([&](float x, float y) {
    const float d = (x - ax) * (x - ax) + (y - ay) * (y - ay);
    if (d > best) {
      best = d;
      bx = x;
      by = y;
    }
  });
  float cx = ax;
  float cy = ay;
  best = -1.0F;
  forEachPoint([&](float x, float y) {
    const float d = std::abs((bx - ax) * (y - ay) - (by - ay) * (x - ax));
    if (d > best) {
      best = d;
      cx = x;
      cy = y;
    }
  });
  return circleThroughPoints(ax, ay, bx, by, cx, cy, circle);
}

void Recognizer::findBall(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  const std::size_t candidates = std::min<std::size_t>(f.segments.colorBlobCount(SymbolicColor::Orange),
                                                       static_cast<std::size_t>(p.ballCandidates));
  for (std::size_t rank = 0; rank < candidates; ++rank) {
    const Blob& b = f.segments.colorBlob(SymbolicColor::Orange, rank);
    const std::int32_t index = f.segments.colorBlobIndex(SymbolicColor::Orange, rank);
    const auto reject = [&](BallRejection why) { out.ballRejections.push_back(why); };
    const auto longer = static_cast<float>(b.longerSide());
    if (longer <= p.ballMinLongerSidePx * f.scale) {
      reject(BallRejection::TooSmall);
      continue;
    }
    if (b.fill() <= p.ballMinFill) {
      reject(BallRejection::LowFill);
      continue;
    }
    // Centre and diameter: the bounding box when the whole ball is in view, else the circle
    // through three edge points (3.2, Figure 3.1).
    Circle circle{static_cast<float>(b.x0 + b.x1) / 2.0F, static_cast<float>(b.y0 + b.y1) / 2.0F, longer / 2.0F};
    bool threePoint = false;
    if (b.touchesEdge()) {
      Circle fitted;
      if (ballDiameterFromEdgePoints(f, index, b, fitted) && fitted.radius * 2.0F >= longer * 0.9F &&
          fitted.radius * 2.0F <= longer * 6.0F) {
        circle = fitted;
        threePoint = true;
      }
    }
    if (b.touchesEdge() && longer <= p.ballMinLongerSideAtEdgePx * f.scale) {
      const float circleArea = std::numbers::pi_v<float> * circle.radius * circle.radius;
      const bool mostlyInView = p.ballEdgeMinCircleShare > 0.0F && threePoint &&
                                static_cast<float>(b.area) >= p.ballEdgeMinCircleShare * circleArea &&
                                circle.radius * 2.0F > p.ballMinLongerSidePx * f.scale;
      if (!mostlyInView) {
        reject(BallRejection::EdgeTooSmall);
        continue;
      }
    }
    // A yellow-pink beacon boundary: one of the two colours above, the other below.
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
    if ((b.y0 > 0 && b.y1 < f.height - 1) && ((yellowAbove && pinkBelow) || (pinkAbove && yellowBelow))) {
      reject(BallRejection::BeaconBoundary);
      continue;
    }
    // Around the ball: red or white (not orange) more than three times means a uniform; no
    // green at all means a ball off the field.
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
            (hasColor(m, SymbolicColor::Red) || hasColor(m, SymbolicColor::White)))
          ++uniformHits;
      }
    }
    if (uniformHits > p.ballMaxUniformHits) {
      reject(BallRejection::Uniform);
      continue;
    }
    if (inside > 0 && !green) {
      reject(BallRejection::NoGreen);
      continue;
    }
    out.ballRejections.push_back(BallRejection::None);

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
    ball.confidence =
        std::clamp(b.fill() / (std::numbers::pi_v<float> / 4.0F), 0.0F, 1.0F) * (threePoint ? 0.8F : 1.0F);
    // One pixel of diameter error, doubled for a fitted circle.
    ball.distanceSigmaMm = distance * (threePoint ? 2.0F : 1.0F) / std::max(diameterPx, 1.0F) + 0.02F * distance;
    DetectedObject* o = out.objects.emplace();
    if (o != nullptr) {
      o->kind = ObjectKind::Ball;
      o->colors = {SymbolicColor::Orange, SymbolicColor::None};
      o->x = b.x0;
      o->y = b.y0;
      o->w = b.width();
      o->h = b.height();
      o->bearing = ball.bearing;
      o->distanceMm = ball.distanceMm;
      o->distanceSigmaMm = ball.distanceSigmaMm;
      o->confidence = ball.confidence;
      o->centerPx = ball.centerPx;
      o->diameterPx = diameterPx;
      o->threePointCircle = threePoint;
    }
    return;
  }
}

void Recognizer::findBeacons(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  struct Found {
    bool seen = false;
    std::int32_t top = -1;
    std::int32_t bottom = -1;
    std::int32_t pairHeight = 0;
    DetectedObject object;
  };
  std::array<Found, 4> found{};
  const std::size_t count = std::min<std::size_t>(p.beaconCount, found.size());
  constexpr std::size_t kTries = 4;
  const float minBandArea = std::max(2.0F, 8.0F * f.scale2);
  for (std::size_t bi = 0; bi < count; ++bi) {
    const BeaconDefinition& def = p.beacons[bi];
    const std::size_t tops = std::min(f.segments.colorBlobCount(def.top), kTries);
    const std::size_t bottoms = std::min(f.segments.colorBlobCount(def.bottom), kTries);
    for (std::size_t ti = 0; ti < tops; ++ti) {
      const Blob& t = f.segments.colorBlob(def.top, ti);
      if (static_cast<float>(t.area) < minBandArea) continue;
      for (std::size_t bj = 0; bj < bottoms; ++bj) {
        const Blob& b = f.segments.colorBlob(def.bottom, bj);
        if (static_cast<float>(b.area) < minBandArea) continue;
        const std::int32_t gap = b.y0 - t.y1 - 1;
        if (gap < -std::max(1, t.height() / 3) || gap > std::max(2, t.height() / 2)) continue;
        const std::int32_t overlap = std::min(t.x1, b.x1) - std::max(t.x0, b.x0) + 1;
        if (overlap * 2 < std::min(t.width(), b.width())) continue;
        if (t.width() * 2 < b.width() || b.width() * 2 < t.width()) continue;
        // White below the bands.
        const std::int32_t pairHeight = b.y1 - t.y0 + 1;
        const int columns[3] = {(b.x0 + b.x1) / 2, b.x0 + b.width() / 4, b.x1 - b.width() / 4};
        bool white = false;
        for (const int x : columns)
          white = white || f.vertical(x, b.y1 + 1, b.y1 + std::max(3, pairHeight), SymbolicColor::White);
        if (b.touchesBottom || !white) continue;
        // Distance from the two bands (or the width, when the top is cut), then the rows the
        // bands must sit on at that distance: an audience member above or below is refused.
        const float cx = static_cast<float>(std::min(t.x0, b.x0) + std::max(t.x1, b.x1)) / 2.0F;
        const float cy = static_cast<float>(t.y0 + b.y1) / 2.0F;
        // The bands' centres are one band height apart. Not the bands' bounding box: with the
        // camera rolled (the head panned while the neck is tilted) the box is taller than the
        // bands, which read up to 7 % near. And they are seen on the beacon's near side, a
        // radius short of its axis (the field position). The width, when the top is cut,
        // spans the silhouette, whose angle gives the distance to the axis itself.
        const float radius = p.beaconRadiusMm;
        Eigen::Vector3f seen;  // on the near side: where the bands must be imaged
        Eigen::Vector3f axis;  // on the beacon's axis: what is reported
        float relativeSigma = 0.0F;
        if (!t.touchesTop) {
          // Pixel (i, j) is centred at (i + 0.5, j + 0.5); the centroids are means of indices.
          const float tx = t.cx + 0.5F, ty = t.cy + 0.5F, bx = b.cx + 0.5F, by = b.cy + 0.5F;
          const float theta = f.camera.angleBetween(tx, ty, bx, by);
          if (theta <= 1e-4F) continue;
          seen = f.camera.position() + p.beaconBandHeightMm / 2.0F / std::tan(theta / 2.0F) *
                                           f.camera.ray((tx + bx) / 2.0F, (ty + by) / 2.0F);
          const Eigen::Vector2f across = (seen - f.camera.position()).head<2>();
          const float norm = across.norm();
          axis = seen;
          if (norm > 0.0F) axis.head<2>() += radius / norm * across;
          // About a third of a pixel on the centres' distance apart (half the pair's height).
          relativeSigma = 0.6F / std::max(static_cast<float>(pairHeight), 1.0F) + 0.02F;
        } else {
          const float theta = f.camera.angleBetween(static_cast<float>(b.x0), static_cast<float>(b.y0) + 0.5F,
                                                    static_cast<float>(b.x1) + 1.0F, static_cast<float>(b.y0) + 0.5F);
          if (theta <= 1e-4F || radius <= 0.0F) continue;
          axis = f.camera.position() + radius / std::sin(theta / 2.0F) * f.camera.ray(cx + 0.5F, cy + 0.5F);
          seen = axis;
          relativeSigma = 1.5F / std::max(static_cast<float>(b.width()), 1.0F) + 0.03F;
        }
        Eigen::Vector3f expected = seen;
        expected.z() = p.beaconWhiteHeightMm + p.beaconBandHeightMm;
        float ex = 0.0F;
        float ey = 0.0F;
        if (!t.touchesTop) {
          if (!f.camera.project(expected, ex, ey)) continue;
          if (std::abs(ey - (cy + 0.5F)) > std::max(static_cast<float>(pairHeight), 4.0F) * p.beaconHeightTolerance)
            continue;
        }
        if (found[bi].seen && found[bi].pairHeight >= pairHeight) continue;
        Found& fb = found[bi];
        fb.seen = true;
        fb.top = f.segments.colorBlobIndex(def.top, ti);
        fb.bottom = f.segments.colorBlobIndex(def.bottom, bj);
        fb.pairHeight = pairHeight;
        DetectedObject& o = fb.object;
        o = DetectedObject{};
        o.kind = ObjectKind::Beacon;
        o.id = static_cast<std::uint8_t>(bi);
        o.colors = {def.top, def.bottom};
        o.x = std::min(t.x0, b.x0);
        o.y = t.y0;
        o.w = std::max(t.x1, b.x1) - o.x + 1;
        o.h = pairHeight;
        o.bearing = std::atan2(axis.y(), axis.x());
        o.distanceMm = std::hypot(axis.x(), axis.y());
        o.distanceSigmaMm = relativeSigma * o.distanceMm;
        o.confidence = t.touchesTop ? 0.6F : 0.9F;
        o.centerPx = {cx, cy};
      }
    }
  }
  // Of two diagonally opposite beacons seen at once, only the nearer is believed (2.1.2).
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j) {
      const Vec2 a = p.beacons[i].field;
      const Vec2 c = p.beacons[j].field;
      const bool diagonal = std::abs(a.x + c.x) < 100.0F && std::abs(a.y + c.y) < 100.0F;
      if (!diagonal || !found[i].seen || !found[j].seen) continue;
      (found[i].pairHeight >= found[j].pairHeight ? found[j] : found[i]).seen = false;
    }
  for (std::size_t i = 0; i < count; ++i) {
    if (!found[i].seen) continue;
    usedBlob_[static_cast<std::size_t>(found[i].top)] = 1;
    usedBlob_[static_cast<std::size_t>(found[i].bottom)] = 1;
    const DetectedObject& o = found[i].object;
    out.objects.push_back(o);
    Landmark l;
    l.type = LandmarkType::Beacon;
    l.id = o.id;
    l.bearing = o.bearing;
    l.distanceMm = o.distanceMm;
    l.bearingSigma = 1.0F / f.camera.fx() * 2.0F;
    l.distanceSigmaMm = o.distanceSigmaMm;
    l.confidence = o.confidence;
    out.landmarks.landmarks.push_back(l);
  }
}

void Recognizer::findGoals(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  const std::size_t count = std::min<std::size_t>(p.goalCount, p.goals.size());
  for (std::size_t gi = 0; gi < count; ++gi) {
    const SymbolicColor color = p.goals[gi].color;
    const std::size_t tries = std::min<std::size_t>(f.segments.colorBlobCount(color), 4);
    for (std::size_t rank = 0; rank < tries; ++rank) {
      const std::int32_t index = f.segments.colorBlobIndex(color, rank);
      if (usedBlob_[static_cast<std::size_t>(index)] != 0) continue;
      const Blob& g = f.segments.colorBlob(color, rank);
      if (static_cast<float>(g.area) < p.goalMinAreaPx * f.scale2) break;
      if (g.touchesBottom) continue;
      // Green below and no green above (2.1.2), on five columns across the goal.
      bool greenBelow = false;
      bool greenAbove = false;
      for (int k = 0; k < 5; ++k) {
        const int x = g.x0 + (g.width() - 1) * k / 4;
        greenBelow = greenBelow || f.vertical(x, g.y1 + 1, g.y1 + std::max(3, g.height() / 4), SymbolicColor::Green);
        if (g.y0 > 0) greenAbove = greenAbove || f.vertical(x, g.y0 - 1, g.y0 - g.height(), SymbolicColor::Green);
      }
      if (!greenBelow || greenAbove) continue;
      const float cx = g.cx;
      Vec2 foot;
      DetectedObject o;
      o.kind = ObjectKind::Goal;
      o.id = static_cast<std::uint8_t>(gi);
      o.colors = {color, SymbolicColor::None};
      o.x = g.x0;
      o.y = g.y0;
      o.w = g.width();
      o.h = g.height();
      if (f.camera.intersectPlane(cx, static_cast<float>(g.y1) + 0.5F, 0.0F, foot)) {
        o.distanceMm = std::hypot(foot.x, foot.y);
        o.bearing = std::atan2(foot.y, foot.x);
      } else {
        const Eigen::Vector3f r = f.camera.ray(cx, g.cy);
        o.bearing = std::atan2(r.y(), r.x());
        if (!g.touchesTop) {
          const float theta =
              f.camera.angleBetween(cx, static_cast<float>(g.y0) - 0.5F, cx, static_cast<float>(g.y1) + 0.5F);
          if (theta > 1e-4F) o.distanceMm = p.goalHeightMm / 2.0F / std::tan(theta / 2.0F);
        }
      }
      o.distanceSigmaMm = 0.15F * o.distanceMm;
      o.confidence = g.touchesTop || g.touchesLeft || g.touchesRight ? 0.6F : 0.8F;
      o.centerPx = {g.cx, g.cy};
      out.objects.push_back(o);
      Landmark l;
      l.type = LandmarkType::GoalCenter;
      l.id = o.id;
      l.bearing = o.bearing;
      l.distanceMm = o.distanceMm;
      l.bearingSigma = static_cast<float>(g.width()) / f.camera.fx() / 2.0F;
      l.distanceSigmaMm = o.distanceSigmaMm;
      l.confidence = o.confidence;
      out.landmarks.landmarks.push_back(l);
      findGoalPosts(f, gi, index, g, out);
      break;
    }
  }
}

void Recognizer::findGoalPosts(const Frame& f, std::size_t goal, std::int32_t blobIndex, const Blob& g,
                               VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  if (g.width() < 3) return;
  // The outline is taken in the image turned by the camera's roll (head panned while the neck is
  // tilted), in which the horizon is level and a post's vertical edge upright: per column u, the
  // lowest row v of the blob. Unrolled, u and v are the image's column and row (plus offsets).
  const float horizonLeft = f.camera.horizonRow(0.0F);
  const float horizonRight = f.camera.horizonRow(static_cast<float>(f.width - 1));
  const float roll = std::isfinite(horizonLeft) && std::isfinite(horizonRight)
                         ? std::atan2(horizonRight - horizonLeft, static_cast<float>(f.width - 1))
                         : 0.0F;
  const float cosRoll = std::cos(roll);
  const float sinRoll = std::sin(roll);
  const auto turnedU = [&](float x, float y) { return x * cosRoll + y * sinRoll; };
  const auto turnedV = [&](float x, float y) { return y * cosRoll - x * sinRoll; };
  float uLow = 1e9F, uHigh = -1e9F, vLow = 1e9F;
  for (const float x : {static_cast<float>(g.x0), static_cast<float>(g.x1)})
    for (const float y : {static_cast<float>(g.y0), static_cast<float>(g.y1)}) {
      uLow = std::min(uLow, turnedU(x, y));
      uHigh = std::max(uHigh, turnedU(x, y));
      vLow = std::min(vLow, turnedV(x, y));
    }
  const float uBase = std::floor(uLow);
  const float vBase = std::floor(vLow);
  const float uSpan = std::ceil(uHigh) - uBase;
  if (!(uSpan >= 2.0F) || uSpan >= static_cast<float>(bottomRow_.size())) return;
  const int columns = static_cast<int>(uSpan) + 1;
  std::fill(bottomRow_.begin(), bottomRow_.begin() + columns, -1);
  std::fill(bottomOnBorder_.begin(), bottomOnBorder_.begin() + columns, 0);
  const auto& runs = f.segments.runs();
  for (std::size_t i = static_cast<std::size_t>(g.firstRun); i < f.segments.runCount(); ++i) {
    const Run& r = runs[i];
    if (static_cast<std::int32_t>(r.y) > g.y1) break;
    if (r.blob != blobIndex) continue;
    const int y = static_cast<int>(r.y);
    if (roll == 0.0F) {  // the image's own columns and rows (uBase = x0, vBase = y0)
      for (int x = r.x0; x <= r.x1; ++x) {
        std::int32_t& lowest = bottomRow_[static_cast<std::size_t>(x - g.x0)];
        lowest = std::max(lowest, y - g.y0);
      }
      continue;
    }
    // Rounded half away from zero, as std::lround, without its call (per pixel, it made the
    // pipeline benchmark 1.4-2x slower): a float plus 0.5 is exact in double, and only values
    // above -0.5 come here, so truncating floors.
    const auto rounded = [](float value) {
      return static_cast<int>(static_cast<double>(value) + 0.5);  // NOLINT(bugprone-incorrect-roundings)
    };
    for (int x = r.x0; x <= r.x1; ++x) {
      const float u = turnedU(static_cast<float>(x), static_cast<float>(y)) - uBase;
      const float v = turnedV(static_cast<float>(x), static_cast<float>(y)) - vBase;
      if (u <= -0.5F || v <= -0.5F) continue;
      const int column = rounded(u);
      if (column >= columns) continue;
      const auto c = static_cast<std::size_t>(column);
      const int row = rounded(v);
      if (row <= bottomRow_[c]) continue;
      bottomRow_[c] = row;
      bottomOnBorder_[c] = x == 0 || x == f.width - 1 || y + 1 >= f.height ? 1 : 0;
    }
  }
  // Columns whose lowest pixel lies on the image border show no ground contact: the blob runs on
  // beyond the border there (rolled, a side border cuts several columns at the outline's end).
  if (roll == 0.0F)
    for (int u = 0; u < columns; ++u) {
      const int x = u + g.x0;
      const std::int32_t row = bottomRow_[static_cast<std::size_t>(u)];
      const int y = row + g.y0;
      bottomOnBorder_[static_cast<std::size_t>(u)] =
          row >= 0 && (x == 0 || x == f.width - 1 || y + 1 >= f.height) ? 1 : 0;
    }
  int x0 = 0;
  int x1 = columns - 1;
  while (x0 < x1 && bottomRow_[static_cast<std::size_t>(x0)] < 0) ++x0;
  while (x1 > x0 && bottomRow_[static_cast<std::size_t>(x1)] < 0) --x1;
  bool leftCut = false;
  bool rightCut = false;
  while (x0 < x1 &&
         (bottomOnBorder_[static_cast<std::size_t>(x0)] != 0 || bottomRow_[static_cast<std::size_t>(x0)] < 0)) {
    leftCut = true;
    ++x0;
  }
  while (x1 > x0 &&
         (bottomOnBorder_[static_cast<std::size_t>(x1)] != 0 || bottomRow_[static_cast<std::size_t>(x1)] < 0)) {
    rightCut = true;
    --x1;
  }
  if (x1 - x0 < 2) return;
  const std::span<const std::int32_t> outline(bottomRow_);
  const auto rowAt = [&](int column) { return bottomRow_[static_cast<std::size_t>(column)]; };
  // A point of the turned outline (column edge `u`, row edge `v`) in the image.
  const auto toImage = [&](float u, float v) {
    const float tu = u + uBase;
    const float tv = v + vBase;
    return Vec2{tu * cosRoll - tv * sinRoll, tu * sinRoll + tv * cosRoll};
  };
  const float drop = std::max(1.0F, p.goalPostMinDropPx * f.scale);
  const int reach = std::max(3, static_cast<int>(std::lround(4.0F * f.scale)));
  // Whether the outline's end at `column` lies on the image border: the blob may run on beyond
  // it. Rolled, the top and bottom borders cut the outline's ends as well as the sides.
  const auto onImageBorder = [&](int column, bool touchesSide) {
    if (touchesSide) return true;
    const Vec2 end = toImage(static_cast<float>(column), static_cast<float>(rowAt(column)));
    return std::min(end.x, end.y) < 1.5F || end.x > static_cast<float>(f.width) - 2.5F ||
           end.y > static_cast<float>(f.height) - 2.5F;
  };
  const bool leftEndOnBorder = onImageBorder(x0, leftCut);
  const bool rightEndOnBorder = onImageBorder(x1, rightCut);

  // Reports a post whose foot meets the ground at (`u`, `footRow`) of the turned outline, if green
  // lies below it; `column` is the outline's column holding the foot.
  const auto report = [&](ObjectKind kind, int column, std::int32_t footRow, float u, bool atImageEdge) {
    const Vec2 image = toImage(u, static_cast<float>(footRow) + 0.5F);
    const Vec2 centre = toImage(static_cast<float>(column), static_cast<float>(footRow));
    const int imageColumn = static_cast<int>(std::lround(centre.x));
    const int imageRow = static_cast<int>(std::lround(centre.y));
    if (imageColumn < 0 || imageColumn >= f.width || imageRow < 0 || imageRow >= f.height - 1) return;
    if (!f.vertical(imageColumn, imageRow + 1, imageRow + reach, SymbolicColor::Green)) return;
    Vec2 foot;
    if (!f.camera.intersectPlane(image.x, image.y, 0.0F, foot)) return;
    DetectedObject o;
    o.kind = kind;
    o.id = static_cast<std::uint8_t>(goal);
    o.colors = {g.color, SymbolicColor::None};
    o.x = imageColumn;
    o.y = g.y0;
    o.w = 1;
    o.h = std::max(1, imageRow - g.y0 + 1);
    o.distanceMm = std::hypot(foot.x, foot.y);
    o.bearing = std::atan2(foot.y, foot.x);
    // One row of foot error at this range (ground projection), at least 5 %.
    Vec2 nearer;
    const float rowError = f.camera.intersectPlane(image.x, image.y + 1.0F, 0.0F, nearer)
                               ? std::abs(o.distanceMm - std::hypot(nearer.x, nearer.y))
                               : 0.2F * o.distanceMm;
    o.distanceSigmaMm = std::max(rowError, 0.05F * o.distanceMm);
    // Lower than a goal's: about one post in twenty is something else (a robot's edge before it).
    o.confidence = atImageEdge ? 0.4F : 0.5F;
    o.centerPx = {image.x, image.y};
    out.objects.push_back(o);
    Landmark l;
    l.type = kind == ObjectKind::GoalPostLeft ? LandmarkType::GoalPostLeft : LandmarkType::GoalPostRight;
    l.id = o.id;
    l.bearing = o.bearing;
    l.distanceMm = o.distanceMm;
    l.bearingSigma = 1.5F / f.camera.fx();
    l.distanceSigmaMm = o.distanceSigmaMm;
    l.confidence = o.confidence;
    out.landmarks.landmarks.push_back(l);
  };

  // The front posts are the goal's nearest points, so the outline is lowest at their feet: the
  // left post is the lowest point of the left half, the right post of the right half. The outline
  // must rise again towards the blob's end (else the post may lie beyond the image edge or behind
  // something), and green must lie below the foot.
  const int split = std::clamp(static_cast<int>(std::lround(turnedU(g.cx, g.cy) - uBase)), x0, x1);
  GoalModelSide sides[2] = {{x0, split, ObjectKind::GoalPostLeft}, {split, x1, ObjectKind::GoalPostRight}};
  // Seen from outside a side wall, the nearest point is the post on that wall's side, wherever the
  // centroid falls (the wall's outer face can outweigh the mouth); the post is the plateau's side
  // towards the mouth, and the other post lies beyond the mouth.
  const goal_outline::Plateau nearest = goal_outline::lowestPlateau(outline, x0, x1);
  const goal_outline::OuterFace candidate =
      goal_outline::outerFace(outline, x0, x1, leftEndOnBorder, rightEndOnBorder, nearest, drop, reach);
  int face = 0;
  if (candidate.side != 0) {
    // The face is a side wall: from the post to the back corner it spans the goal's depth on the
    // ground (a post's inner face and the back wall beyond it would span more).
    const float side = static_cast<float>(candidate.side);
    const int postColumn = candidate.side > 0 ? nearest.first : nearest.last;
    const Vec2 postImage =
        toImage(static_cast<float>(postColumn) - 0.5F * side, static_cast<float>(nearest.row) + 0.5F);
    const Vec2 cornerImage =
        toImage(static_cast<float>(candidate.endColumn) + 0.5F * side, static_cast<float>(candidate.endRow) + 0.5F);
    Vec2 post;
    Vec2 corner;
    if (f.camera.intersectPlane(postImage.x, postImage.y, 0.0F, post) &&
        f.camera.intersectPlane(cornerImage.x, cornerImage.y, 0.0F, corner) &&
        std::abs(std::hypot(corner.x - post.x, corner.y - post.y) - p.goalDepthMm) <= 0.5F * p.goalDepthMm)
      face = candidate.side;
  }
  if (face > 0) {
    report(ObjectKind::GoalPostRight, nearest.first, nearest.row, static_cast<float>(nearest.first) - 0.5F, false);
    sides[0].to = nearest.first - reach;  // the step to the mouth belongs to neither post
    sides[1].from = sides[1].to + 1;
  } else if (face < 0) {
    report(ObjectKind::GoalPostLeft, nearest.last, nearest.row, static_cast<float>(nearest.last) + 0.5F, false);
    sides[1].from = nearest.last + reach;
    sides[0].to = sides[0].from - 1;
  }
  for (const GoalModelSide& side : sides) {
    if (side.from > side.to) continue;
    const bool left = side.kind == ObjectKind::GoalPostLeft;
    const goal_outline::Plateau lowest = goal_outline::lowestPlateau(outline, side.from, side.to);
    if (lowest.row < 0) continue;
    // Where the blob ends on this side: the outline there must be higher than the foot, and the
    // blob must not run into the image edge (the post could be beyond it).
    const int endColumn = left ? x0 : x1;
    const bool atImageEdge = left ? leftEndOnBorder : rightEndOnBorder;
    int footColumn = left ? lowest.first : lowest.last;
    int footRowColumn = footColumn;  // where the foot's row is read: the post's column but at a ragged end
    // Lowest where the half meets the other half: the goal is seen at a slant with its nearer
    // post out of view, and the outline falls all the way from the far end, whose column is the
    // far post if the outline rises from it towards the back corner.
    const int innerColumn = left ? side.to : side.from;
    if ((left ? lowest.last : lowest.first) == innerColumn && footColumn != endColumn) {
      if (atImageEdge) continue;
      footColumn = endColumn;
      footRowColumn = goal_outline::farPostFootAtEnd(outline, endColumn, innerColumn, reach);
      if (footRowColumn < 0) continue;
    }
    // A low point with the blob running on beyond it is a post when the blob beyond is the post's
    // own edge (off the image centre, a pitched camera leans vertical edges: it climbs at least a
    // row per column to the blob's end), or with the mouth a step farther on its inner side (the
    // post's outer face beyond it, cut by the image edge); else it is the back wall's nearest point,
    // its post out of view or hidden. Ragged end columns do not count as the blob running on.
    const int outwardRun = left ? lowest.first - x0 : x1 - lowest.last;
    const bool postEdgeBeyond = lowest.row - rowAt(endColumn) >= outwardRun;
    if (footColumn != endColumn && outwardRun >= reach && !postEdgeBeyond &&
        !goal_outline::stepBeyond(outline, left ? lowest.last : lowest.first, left ? 1 : -1, x0, x1, lowest.row, drop,
                                  reach))
      continue;
    const std::int32_t best = rowAt(footRowColumn);
    if (best < 0) continue;
    // Cut by the image edge, the post may lie beyond it: the outline must rise again from the
    // foot to the edge (the side wall behind the post) by `drop` rows.
    if (atImageEdge && (footColumn == endColumn || static_cast<float>(best - rowAt(endColumn)) < drop)) continue;
    // Where the blob ends beside the post, a robot standing in front of the goal may end it:
    // above the foot no uniform colour may lie just outside (white would catch field lines).
    const Vec2 footImage = toImage(static_cast<float>(footColumn), static_cast<float>(best));
    const int footImageRow = static_cast<int>(std::lround(footImage.y));
    const int probeRow = footImageRow - std::max(2, (footImageRow - g.y0) / 3);
    const int blobEnd = left ? g.x0 : g.x1;
    const int outward = left ? -1 : 1;
    bool occluded = false;
    for (const SymbolicColor c : {SymbolicColor::Red, SymbolicColor::DarkBlue})
      occluded = occluded || f.horizontal(probeRow, blobEnd + outward, blobEnd + outward * reach, c);
    if (occluded) continue;
    // The post is the outer side of the plateau at the foot; its foot meets the ground there.
    const float u = left ? static_cast<float>(footColumn) - 0.5F : static_cast<float>(footColumn) + 0.5F;
    report(side.kind, footRowColumn, best, u, atImageEdge);
  }
}

void Recognizer::findPlayers(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  for (const SymbolicColor color : {SymbolicColor::Red, SymbolicColor::DarkBlue}) {
    const std::size_t tries = std::min<std::size_t>(f.segments.colorBlobCount(color), 8);
    for (std::size_t rank = 0; rank < tries && !out.players.players.full(); ++rank) {
      const Blob& u = f.segments.colorBlob(color, rank);
      if (static_cast<float>(u.longerSide()) <= p.playerMinLongerSidePx * f.scale) continue;
      if (static_cast<float>(u.area) <= p.playerMinAreaPx * f.scale2) continue;
      // The shade of the ball is red too; a red blob on the ball is not a player.
      if (out.ball.seen && std::abs(u.cx - out.ball.centerPx.x) <= out.ball.diameterPx / 2.0F &&
          std::abs(u.cy - out.ball.centerPx.y) <= out.ball.diameterPx / 2.0F)
        continue;
      // White robot body on both sides of the uniform, on the line through the centroid.
      const int row = static_cast<int>(std::lround(u.cy));
      const int reach = std::max(3, u.width());
      const bool left = f.horizontal(row, u.x0 - 1, u.x0 - reach, SymbolicColor::White);
      const bool right = f.horizontal(row, u.x1 + 1, u.x1 + reach, SymbolicColor::White);
      if (!left || !right) continue;
      const Eigen::Vector3f r = f.camera.ray(u.cx, u.cy);
      PlayerPercept player;
      player.redTeam = color == SymbolicColor::Red;
      player.bearing = std::atan2(r.y(), r.x());
      Vec2 foot;
      if (f.camera.intersectPlane(u.cx, static_cast<float>(u.y1) + 0.5F, p.playerUniformHeightMm, foot))
        player.distanceMm = std::hypot(foot.x, foot.y);
      player.confidence = 0.6F;
      out.players.players.push_back(player);
      DetectedObject* o = out.objects.emplace();
      if (o == nullptr) continue;
      o->kind = ObjectKind::Player;
      o->colors = {color, SymbolicColor::White};
      o->x = u.x0;
      o->y = u.y0;
      o->w = u.width();
      o->h = u.height();
      o->bearing = player.bearing;
      o->distanceMm = player.distanceMm;
      o->distanceSigmaMm = 0.5F * player.distanceMm;
      o->confidence = player.confidence;
      o->centerPx = {u.cx, u.cy};
    }
  }
}

void Recognizer::findLinePoints(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  const int spacing = std::max(2, static_cast<int>(std::lround(p.lineScanSpacingPx * f.scale)));
  const int maxLinePx = std::max(2, f.height / 4);
  constexpr int kMaxGap = 2;  // pixels of neither colour allowed between green and white
  for (int x = spacing / 2; x < f.width && !out.linePoints.points.full(); x += spacing) {
    const float horizon = f.camera.horizonRow(static_cast<float>(x));
    int y = std::max(f.segments.firstRow(),
                     horizon < 0.0F ? 0 : static_cast<int>(std::min(horizon + 1.0F, static_cast<float>(f.height))));
    int lastGreen = -1000;
    int whiteStart = -1;
    int whiteEnd = -1;
    int greenBeforeWhite = -1000;
    for (; y < f.height; ++y) {
      const ColorMask m = f.at(x, y);
      const bool white = hasColor(m, SymbolicColor::White);
      const bool green = hasColor(m, SymbolicColor::Green);
      if (white && !green) {
        if (whiteStart < 0) {
          whiteStart = y;
          greenBeforeWhite = lastGreen;
        }
        whiteEnd = y;
      } else if (green) {
        if (whiteStart >= 0 && whiteStart - greenBeforeWhite <= kMaxGap + 1 && y - whiteEnd <= kMaxGap + 1 &&
            whiteEnd - whiteStart + 1 <= maxLinePx) {
          Vec2 point;
          const float middle = static_cast<float>(whiteStart + whiteEnd) / 2.0F;
          if (f.camera.intersectPlane(static_cast<float>(x), middle, 0.0F, point) &&
              std::hypot(point.x, point.y) <= p.lineMaxRangeMm && !out.linePoints.points.push_back(point))
            return;
        }
        whiteStart = -1;
        lastGreen = y;
      } else if (whiteStart >= 0 && y - whiteEnd > kMaxGap) {
        whiteStart = -1;
      }
    }
  }
}

}  // namespace trot::vision

#include "trot/framework/field_model.hpp"

namespace trot::vision {
void applyField(const FieldModel& field, RecognitionParameters& p) {
  p.beaconCount = std::min(field.beacons.size(), p.beacons.size());
  for (std::size_t i = 0; i < p.beaconCount; ++i)
    p.beacons[i] = BeaconDefinition{field.beacons[i].top, field.beacons[i].bottom, field.beacons[i].position};
  p.goalCount = field.goals.size();
  for (std::size_t i = 0; i < field.goals.size(); ++i) p.goals[i].color = field.goals[i].colour;
  p.goalHeightMm = field.goals[0].height;
  p.goalDepthMm = field.goals[0].depth;
  p.beaconBandHeightMm = field.beaconBandHeight;
  p.beaconWhiteHeightMm = field.beaconWhiteHeight;
  p.beaconRadiusMm = field.beaconRadius;
  p.ballDiameterMm = field.ballDiameter;
}
}  // namespace trot::vision
