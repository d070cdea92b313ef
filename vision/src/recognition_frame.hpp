#pragma once
// One frame as the recogniser's steps read it (internal to trot_vision): the segmented blobs, the
// pixels' colour classes and the camera at this frame's pose; and the pieces of what they report.
#include <algorithm>
#include <cstdint>

#include "trot/vision/recognition.hpp"

namespace trot::vision {

namespace detail {
struct RecognitionFrame {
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
  bool vertical(int x, int from, int to, SymbolicColor color) const { return scan<true>(x, from, to, color); }
  // Whether `color` occurs on row y between columns from and to (inclusive, either order).
  bool horizontal(int y, int from, int to, SymbolicColor color) const { return scan<false>(y, from, to, color); }

 private:
  // Along a column (or a row), from `from` to `to` clamped to the image.
  template <bool Column>
  bool scan(int line, int from, int to, SymbolicColor color) const {
    const int length = Column ? height : width;
    const int lines = Column ? width : height;
    const int step = to >= from ? 1 : -1;
    from = std::clamp(from, 0, length - 1);
    to = std::clamp(to, 0, length - 1);
    if (line < 0 || line >= lines) return false;
    for (int i = from;; i += step) {
      if (hasColor(Column ? at(line, i) : at(i, line), color)) return true;
      if (i == to) return false;
    }
  }
};
}  // namespace detail

// An object seen as blob `b`: its kind, colours and bounding box.
inline DetectedObject blobObject(ObjectKind kind, SymbolicColor first, SymbolicColor second, const Blob& b) {
  DetectedObject o;
  o.kind = kind;
  o.colors = {first, second};
  o.x = b.x0;
  o.y = b.y0;
  o.w = b.width();
  o.h = b.height();
  return o;
}

// A recognised object as a landmark for the self-localisation, its bearing good to bearingSigma.
inline Landmark landmarkOf(const DetectedObject& o, LandmarkType type, float bearingSigma) {
  Landmark l;
  l.type = type;
  l.id = o.id;
  l.bearing = o.bearing;
  l.distanceMm = o.distanceMm;
  l.bearingSigma = bearingSigma;
  l.distanceSigmaMm = o.distanceSigmaMm;
  l.confidence = o.confidence;
  return l;
}

}  // namespace trot::vision
