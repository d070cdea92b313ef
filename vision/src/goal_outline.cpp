#include "goal_outline.hpp"

#include <algorithm>
#include <cstddef>

namespace trot::vision::goal_outline {
namespace {
std::int32_t at(std::span<const std::int32_t> outline, int column) { return outline[static_cast<std::size_t>(column)]; }
}  // namespace

Plateau lowestPlateau(std::span<const std::int32_t> outline, int from, int to) {
  Plateau p;
  for (int x = from; x <= to; ++x) {
    const std::int32_t row = at(outline, x);
    if (row > p.row) {
      p = {x, x, row};
    } else if (row == p.row && p.last == x - 1) {
      p.last = x;
    }
  }
  return p;
}

bool stepBeyond(std::span<const std::int32_t> outline, int from, int direction, int x0, int x1, std::int32_t row,
                float minStepRows, int reachColumns) {
  std::int32_t farthest = row;
  for (int k = 1; k <= reachColumns; ++k) {
    const int x = from + direction * k;
    if (x < x0 || x > x1) break;
    if (at(outline, x) >= 0) farthest = std::min(farthest, at(outline, x));
  }
  return static_cast<float>(row - farthest) >= minStepRows;
}

OuterFace outerFace(std::span<const std::int32_t> outline, int x0, int x1, bool touchesLeft, bool touchesRight,
                    const Plateau& nearest, float minStepRows, int reachColumns) {
  // A nearest point at the blob's end is a post seen from in front, or cut by the image edge.
  if (nearest.row < 0 || nearest.first <= x0 || nearest.last >= x1) return {};
  for (const int side : {1, -1}) {
    if (side > 0 ? touchesRight : touchesLeft) continue;
    const int start = side > 0 ? nearest.last : nearest.first;
    const int end = side > 0 ? x1 : x0;
    // The face joins the post without a step, and its foot recedes (within a row of noise) all the
    // way to the blob's end, where it has risen by a step.
    bool receding = at(outline, start + side) >= nearest.row - 1;
    for (int x = start + side; receding && x != end; x += side)
      receding = at(outline, x + side) <= at(outline, x) + 1 && at(outline, x + side) >= 0;
    if (!receding || static_cast<float>(nearest.row - at(outline, end)) < minStepRows) continue;
    // Beyond the post on the other side, the mouth: the back wall, a step farther within reach.
    if (!stepBeyond(outline, side > 0 ? nearest.first : nearest.last, -side, x0, x1, nearest.row, minStepRows,
                    reachColumns))
      continue;
    OuterFace face{side, end, at(outline, end)};
    for (int k = 1; k < reachColumns && end - side * k != start; ++k)
      if (at(outline, end - side * k) > face.endRow) face = {side, end - side * k, at(outline, end - side * k)};
    return face;
  }
  return {};
}

int farPostFootAtEnd(std::span<const std::int32_t> outline, int end, int inner, int reachColumns) {
  const int inward = inner >= end ? 1 : -1;
  // The foot: the lowest row from the end inward, until the outline rises from it by more than a
  // row (the far wall's inner face, up to the back corner); ragged end columns above it are passed
  // over.
  std::int32_t foot = -1;
  int footColumn = -1;
  for (int x = end; x != inner; x += inward) {
    const std::int32_t row = at(outline, x);
    if (row > foot) {
      foot = row;
      footColumn = x;
    } else if (row < foot - 1) {
      return footColumn;  // a low point
    }
  }
  // The outline never rises again: too flat to tell (far away, the back corner is within a row of
  // the post), or receding all the way to the end, which is then a back corner. A sliver of wall at
  // the image edge is flat too, and tells nothing.
  const int span = (inner - end) * inward;
  if (span < 3 * reachColumns) return -1;
  return foot - at(outline, end + inward * reachColumns) <= 1 ? footColumn : -1;
}

}  // namespace trot::vision::goal_outline
