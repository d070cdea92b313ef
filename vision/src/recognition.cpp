#include "trot/vision/recognition.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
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

bool fitCircle(const Vec2* p, std::size_t n, float inlierPx, Circle& out) {
  if (n < 5) return false;
  // Within inlierPx of the circle: between the squared radii r - inlierPx and r + inlierPx.
  const auto near = [&](const Circle& c, std::size_t i) {
    const float dx = p[i].x - c.cx, dy = p[i].y - c.cy, d2 = dx * dx + dy * dy;
    const float inner = std::max(c.radius - inlierPx, 0.0F), outer = c.radius + inlierPx;
    return d2 >= inner * inner && d2 <= outer * outer;
  };
  const auto inliers = [&](const Circle& c) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) k += near(c, i) ? 1 : 0;
    return k;
  };
  constexpr std::size_t kStarts = 12;
  Circle best;
  std::size_t bestCount = 0;
  for (std::size_t k = 0; k < kStarts; ++k) {
    const std::size_t a = k * n / kStarts, b = (a + n / 3) % n, c = (a + 2 * n / 3) % n;
    Circle candidate;
    if (!circleThroughPoints(p[a].x, p[a].y, p[b].x, p[b].y, p[c].x, p[c].y, candidate)) continue;
    const std::size_t count = inliers(candidate);
    if (count > bestCount) {
      bestCount = count;
      best = candidate;
    }
  }
  if (bestCount < 3) return false;
  for (int pass = 0; pass < 2; ++pass) {
    // x^2 + y^2 + D x + E y + F = 0 by least squares over the inliers, about their mean.
    const Circle from = best;
    double mx = 0.0, my = 0.0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (near(from, i)) {
        mx += p[i].x, my += p[i].y, ++m;
      }
    if (m < 3) break;
    mx /= static_cast<double>(m), my /= static_cast<double>(m);
    double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, sz = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!near(from, i)) continue;
      const double x = p[i].x - mx, y = p[i].y - my, z = x * x + y * y;
      sxx += x * x, sxy += x * y, syy += y * y, sxz += x * z, syz += y * z, sz += z;
    }
    // With centred coordinates the sums of x and y vanish: D, E from a 2x2 system, F = -mean z.
    const double det = sxx * syy - sxy * sxy;
    if (std::abs(det) < 1e-9) break;
    const double d = -(sxz * syy - syz * sxy) / det, e = -(syz * sxx - sxz * sxy) / det;
    const double f = -sz / static_cast<double>(m);
    const double cx = -d / 2.0, cy = -e / 2.0, r2 = cx * cx + cy * cy - f;
    if (r2 <= 0.0) break;
    best = Circle{static_cast<float>(mx + cx), static_cast<float>(my + cy), static_cast<float>(std::sqrt(r2))};
  }
  out = best;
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
constexpr int kMaxWidth = 640;
constexpr int kMaxHeight = 480;
constexpr std::uint8_t kScanWhite = 1;
constexpr std::uint8_t kScanGreen = 2;

// The field-line scan's column spacing at an image width, and how many columns that gives.
int lineScanSpacing(const RecognitionParameters& p, int width) {
  const float scale = static_cast<float>(width) / p.referenceWidthPx;  // as the frame's scale
  return std::max(2, static_cast<int>(std::lround(p.lineScanSpacingPx * scale)));
}
int lineScanColumns(int width, int spacing) {
  return width <= spacing / 2 ? 0 : (width - spacing / 2 - 1) / spacing + 1;
}
std::size_t maxLineScanColumns(const RecognitionParameters& p) {
  int most = 0;
  for (int w = 2; w <= kMaxWidth; w += 2) most = std::max(most, lineScanColumns(w, lineScanSpacing(p, w)));
  return static_cast<std::size_t>(most);
}
}  // namespace

Recognizer::Recognizer(const RecognitionParameters& parameters, std::size_t maxBlobs)
    : parameters_(parameters),
      usedBlob_(maxBlobs, 0),
      bottomOnBorder_(kMaxWidth, 0),
      bottomRow_(kMaxWidth, -1),
      edgePoints_(kMaxEdgePoints),
      lineScanColumns_(maxLineScanColumns(parameters)),
      lineScan_(lineScanColumns_ * kMaxHeight, 0) {}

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

// Every pixel the table calls white (green) lies in a white (green) run of its row, so the
// runs give the scan columns' colours without looking the pixels up again (the lookups, random
// reads in the table, were about a seventh of the pipeline). Column-major, kMaxHeight a column.
void Recognizer::fillLineScan(const Frame& f, int spacing, int columns) {
  const auto first = static_cast<std::size_t>(f.segments.firstRow());
  const auto height = static_cast<std::size_t>(f.height);
  for (int k = 0; k < columns; ++k)
    std::fill_n(lineScan_.data() + static_cast<std::size_t>(k) * kMaxHeight + first, height - first, 0);
  const int offset = spacing / 2;
  const auto& runs = f.segments.runs();
  for (std::size_t i = 0; i < f.segments.runCount(); ++i) {
    const Run& r = runs[i];
    const auto color = static_cast<SymbolicColor>(r.color);
    if (color != SymbolicColor::White && color != SymbolicColor::Green) continue;
    const std::uint8_t bit = color == SymbolicColor::White ? kScanWhite : kScanGreen;
    // Columns offset + k * spacing within [x0, x1].
    const int k0 = r.x0 <= offset ? 0 : (r.x0 - offset + spacing - 1) / spacing;
    const int k1 = std::min(columns - 1, r.x1 < offset ? -1 : (r.x1 - offset) / spacing);
    std::uint8_t* cell = lineScan_.data() + static_cast<std::size_t>(k0) * kMaxHeight + r.y;
    for (int k = k0; k <= k1; ++k, cell += kMaxHeight) *cell |= bit;
  }
}

void Recognizer::findLinePoints(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  const int spacing = lineScanSpacing(p, f.width);
  const int columns = std::min(lineScanColumns(f.width, spacing), static_cast<int>(lineScanColumns_));
  if (f.height > kMaxHeight || columns <= 0) return;
  fillLineScan(f, spacing, columns);
  const int maxLinePx = std::max(2, f.height / 4);
  constexpr int kMaxGap = 2;  // pixels of neither colour allowed between green and white
  for (int k = 0; k < columns && !out.linePoints.points.full(); ++k) {
    const int x = spacing / 2 + k * spacing;
    const float horizon = f.camera.horizonRow(static_cast<float>(x));
    const int top =
        std::max(f.segments.firstRow(),
                 horizon < 0.0F ? 0 : static_cast<int>(std::min(horizon + 1.0F, static_cast<float>(f.height))));
    const std::uint8_t* column = lineScan_.data() + static_cast<std::size_t>(k) * kMaxHeight;
    int y = top;
    while (y < f.height) {
      // Outside a white run only white without green starts one: jump to it (memchr), and look
      // back at most the allowed gap for the green it must follow.
      const auto* hit =
          static_cast<const std::uint8_t*>(std::memchr(column + y, kScanWhite, static_cast<std::size_t>(f.height - y)));
      if (hit == nullptr) break;
      const int whiteStart = static_cast<int>(hit - column);
      bool greenBefore = false;
      for (int g = whiteStart - 1; g >= std::max(top, whiteStart - kMaxGap - 1) && !greenBefore; --g)
        greenBefore = (column[g] & kScanGreen) != 0;
      // The white run: white without green, gaps of neither colour up to kMaxGap, until green.
      int whiteEnd = whiteStart;
      for (y = whiteStart + 1; y < f.height; ++y) {
        const std::uint8_t m = column[y];
        if (m == kScanWhite)
          whiteEnd = y;
        else if ((m & kScanGreen) != 0 || y - whiteEnd > kMaxGap)
          break;
      }
      if (y >= f.height || (column[y] & kScanGreen) == 0) continue;  // no green after it
      if (greenBefore && whiteEnd - whiteStart + 1 <= maxLinePx) {
        Vec2 point;
        const float middle = static_cast<float>(whiteStart + whiteEnd) / 2.0F;
        if (f.camera.intersectPlane(static_cast<float>(x), middle, 0.0F, point) &&
            std::hypot(point.x, point.y) <= p.lineMaxRangeMm && !out.linePoints.points.push_back(point))
          return;
      }
      ++y;  // the green that ended the run starts no run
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
