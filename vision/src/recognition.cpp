#include "trot/vision/recognition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "recognition_frame.hpp"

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
      *o = blobObject(ObjectKind::Ball, SymbolicColor::Orange, SymbolicColor::None, b);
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
    out.landmarks.landmarks.push_back(landmarkOf(o, LandmarkType::Beacon, 1.0F / f.camera.fx() * 2.0F));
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
      DetectedObject o = blobObject(ObjectKind::Goal, color, SymbolicColor::None, g);
      o.id = static_cast<std::uint8_t>(gi);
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
      out.landmarks.landmarks.push_back(
          landmarkOf(o, LandmarkType::GoalCenter, static_cast<float>(g.width()) / f.camera.fx() / 2.0F));
      findGoalPosts(f, gi, index, g, out);
      break;
    }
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
      *o = blobObject(ObjectKind::Player, color, SymbolicColor::White, u);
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
