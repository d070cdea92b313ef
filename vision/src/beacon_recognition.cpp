// Recognizer::findBeacons (2.1.2): pairs of band blobs of a beacon's two colours, one above the
// other with white below, at the rows a beacon's bands sit on at their distance.
#include <algorithm>
#include <array>
#include <cmath>

#include "recognition_frame.hpp"

namespace trot::vision {
namespace {
using Frame = detail::RecognitionFrame;

// The best pair of bands found for one beacon: the tallest.
struct BeaconSighting {
  bool seen = false;
  std::int32_t top = -1;  // the bands' blob indices
  std::int32_t bottom = -1;
  std::int32_t pairHeight = 0;
  DetectedObject object;
};

// Whether blobs t (above) and b (below) lie as a beacon's two bands do: touching or nearly,
// overlapping across, of about one width.
bool bandsLineUp(const Blob& t, const Blob& b) {
  const std::int32_t gap = b.y0 - t.y1 - 1;
  if (gap < -std::max(1, t.height() / 3) || gap > std::max(2, t.height() / 2)) return false;
  const std::int32_t overlap = std::min(t.x1, b.x1) - std::max(t.x0, b.x0) + 1;
  if (overlap * 2 < std::min(t.width(), b.width())) return false;
  return !(t.width() * 2 < b.width() || b.width() * 2 < t.width());
}

// White below the bands (the beacon's white foot), and the lower band not cut by the image.
bool whiteBelow(const Frame& f, const Blob& b, std::int32_t pairHeight) {
  const int columns[3] = {(b.x0 + b.x1) / 2, b.x0 + b.width() / 4, b.x1 - b.width() / 4};
  bool white = false;
  for (const int x : columns)
    white = white || f.vertical(x, b.y1 + 1, b.y1 + std::max(3, pairHeight), SymbolicColor::White);
  return !b.touchesBottom && white;
}

// Where a beacon stands: `seen` on its near side (where the bands must be imaged), `axis` on its
// axis (what is reported), and the distance's relative sigma.
struct BeaconPlace {
  Eigen::Vector3f seen;
  Eigen::Vector3f axis;
  float relativeSigma = 0.0F;
};

// From the bands' centres, one band height apart. Not the bands' bounding box: with the camera
// rolled (the head panned while the neck is tilted) the box is taller than the bands, which read
// up to 7 % near. And they are seen on the beacon's near side, a radius short of its axis (the
// field position).
bool placeFromBands(const RecognitionParameters& p, const Frame& f, const Blob& t, const Blob& b,
                    std::int32_t pairHeight, BeaconPlace& place) {
  // Pixel (i, j) is centred at (i + 0.5, j + 0.5); the centroids are means of indices.
  const float tx = t.cx + 0.5F, ty = t.cy + 0.5F, bx = b.cx + 0.5F, by = b.cy + 0.5F;
  const float theta = f.camera.angleBetween(tx, ty, bx, by);
  if (theta <= 1e-4F) return false;
  place.seen = f.camera.position() +
               p.beaconBandHeightMm / 2.0F / std::tan(theta / 2.0F) * f.camera.ray((tx + bx) / 2.0F, (ty + by) / 2.0F);
  const Eigen::Vector2f across = (place.seen - f.camera.position()).head<2>();
  const float norm = across.norm();
  place.axis = place.seen;
  if (norm > 0.0F) place.axis.head<2>() += p.beaconRadiusMm / norm * across;
  // About a third of a pixel on the centres' distance apart (half the pair's height).
  place.relativeSigma = 0.6F / std::max(static_cast<float>(pairHeight), 1.0F) + 0.02F;
  return true;
}

// With the top band cut by the image: the lower band's width spans the silhouette, whose angle
// gives the distance to the axis itself. (cx, cy): the pair's centre in the image.
bool placeFromWidth(const RecognitionParameters& p, const Frame& f, const Blob& b, float cx, float cy,
                    BeaconPlace& place) {
  const float radius = p.beaconRadiusMm;
  const float theta = f.camera.angleBetween(static_cast<float>(b.x0), static_cast<float>(b.y0) + 0.5F,
                                            static_cast<float>(b.x1) + 1.0F, static_cast<float>(b.y0) + 0.5F);
  if (theta <= 1e-4F || radius <= 0.0F) return false;
  place.axis = f.camera.position() + radius / std::sin(theta / 2.0F) * f.camera.ray(cx + 0.5F, cy + 0.5F);
  place.seen = place.axis;
  place.relativeSigma = 1.5F / std::max(static_cast<float>(b.width()), 1.0F) + 0.03F;
  return true;
}

// Whether the bands sit on the row a beacon's bands would at that distance: an audience member
// above or below is refused. (Not tested with the top cut: its row is not known.)
bool bandsAtTheirRow(const RecognitionParameters& p, const Frame& f, const BeaconPlace& place, float cy,
                     std::int32_t pairHeight) {
  Eigen::Vector3f expected = place.seen;
  expected.z() = p.beaconWhiteHeightMm + p.beaconBandHeightMm;
  float ex = 0.0F;
  float ey = 0.0F;
  if (!f.camera.project(expected, ex, ey)) return false;
  return !(std::abs(ey - (cy + 0.5F)) > std::max(static_cast<float>(pairHeight), 4.0F) * p.beaconHeightTolerance);
}

// Beacon `id` seen as bands t and b: its object, false when the pair is no beacon.
bool sightBeacon(const RecognitionParameters& p, const Frame& f, std::size_t id, const Blob& t, const Blob& b,
                 DetectedObject& o) {
  if (!bandsLineUp(t, b)) return false;
  const std::int32_t pairHeight = b.y1 - t.y0 + 1;
  if (!whiteBelow(f, b, pairHeight)) return false;
  // Distance from the two bands (or the width, when the top is cut), then the rows the bands
  // must sit on at that distance.
  const float cx = static_cast<float>(std::min(t.x0, b.x0) + std::max(t.x1, b.x1)) / 2.0F;
  const float cy = static_cast<float>(t.y0 + b.y1) / 2.0F;
  BeaconPlace place;
  const bool placed =
      t.touchesTop ? placeFromWidth(p, f, b, cx, cy, place) : placeFromBands(p, f, t, b, pairHeight, place);
  if (!placed) return false;
  if (!t.touchesTop && !bandsAtTheirRow(p, f, place, cy, pairHeight)) return false;
  const BeaconDefinition& def = p.beacons[id];
  o = DetectedObject{};
  o.kind = ObjectKind::Beacon;
  o.id = static_cast<std::uint8_t>(id);
  o.colors = {def.top, def.bottom};
  o.x = std::min(t.x0, b.x0);
  o.y = t.y0;
  o.w = std::max(t.x1, b.x1) - o.x + 1;
  o.h = pairHeight;
  o.bearing = std::atan2(place.axis.y(), place.axis.x());
  o.distanceMm = std::hypot(place.axis.x(), place.axis.y());
  o.distanceSigmaMm = place.relativeSigma * o.distanceMm;
  o.confidence = t.touchesTop ? 0.6F : 0.9F;
  o.centerPx = {cx, cy};
  return true;
}

// The tallest pair of bands of beacon `id` among the largest blobs of its two colours.
BeaconSighting bestBandPair(const RecognitionParameters& p, const Frame& f, std::size_t id) {
  constexpr std::size_t kTries = 4;
  const float minBandArea = std::max(2.0F, 8.0F * f.scale2);
  const BeaconDefinition& def = p.beacons[id];
  const std::size_t tops = std::min(f.segments.colorBlobCount(def.top), kTries);
  const std::size_t bottoms = std::min(f.segments.colorBlobCount(def.bottom), kTries);
  BeaconSighting best;
  for (std::size_t ti = 0; ti < tops; ++ti) {
    const Blob& t = f.segments.colorBlob(def.top, ti);
    if (static_cast<float>(t.area) < minBandArea) continue;
    for (std::size_t bj = 0; bj < bottoms; ++bj) {
      const Blob& b = f.segments.colorBlob(def.bottom, bj);
      if (static_cast<float>(b.area) < minBandArea) continue;
      DetectedObject o;
      if (!sightBeacon(p, f, id, t, b, o)) continue;
      if (best.seen && best.pairHeight >= o.h) continue;
      best = {true, f.segments.colorBlobIndex(def.top, ti), f.segments.colorBlobIndex(def.bottom, bj), o.h, o};
    }
  }
  return best;
}
}  // namespace

void Recognizer::findBeacons(const Frame& f, VisionResult& out) {
  const RecognitionParameters& p = parameters_;
  std::array<BeaconSighting, 4> found{};
  const std::size_t count = std::min<std::size_t>(p.beaconCount, found.size());
  for (std::size_t i = 0; i < count; ++i) found[i] = bestBandPair(p, f, i);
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

}  // namespace trot::vision
