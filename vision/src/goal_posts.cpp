// Recognizer::findGoalPosts: a goal blob's bottom outline (where its walls meet the ground) and
// the front posts' feet on it.
#include <algorithm>
#include <cmath>
#include <span>

#include "goal_outline.hpp"
#include "recognition_frame.hpp"

namespace trot::vision {

namespace {
struct GoalModelSide {
  int from;
  int to;
  ObjectKind kind;
};

// The image turned by the camera's roll (head panned while the neck is tilted), in which the
// horizon is level and a post's vertical edge upright. Unrolled, u and v are the image's column
// and row.
struct Turn {
  float roll = 0.0F;
  float cosRoll = 1.0F;
  float sinRoll = 0.0F;

  explicit Turn(const CameraModel& camera, int width) {
    const float horizonLeft = camera.horizonRow(0.0F);
    const float horizonRight = camera.horizonRow(static_cast<float>(width - 1));
    roll = std::isfinite(horizonLeft) && std::isfinite(horizonRight)
               ? std::atan2(horizonRight - horizonLeft, static_cast<float>(width - 1))
               : 0.0F;
    cosRoll = std::cos(roll);
    sinRoll = std::sin(roll);
  }
  float u(float x, float y) const { return x * cosRoll + y * sinRoll; }
  float v(float x, float y) const { return y * cosRoll - x * sinRoll; }
};

// Rounded half away from zero, as std::lround, without its call (per pixel, it made the pipeline
// benchmark 1.4-2x slower): a float plus 0.5 is exact in double, and only values above -0.5 come
// here, so truncating floors.
int rounded(float value) {
  return static_cast<int>(static_cast<double>(value) + 0.5);  // NOLINT(bugprone-incorrect-roundings)
}
}  // namespace

// One goal blob's outline, taken in the turned image: per column u, the lowest row v of the blob
// (the recogniser's bottomRow_, and whether that pixel lies on the image border in
// bottomOnBorder_), with u and v counted from the blob's turned bounding box.
class Recognizer::GoalPostFinder {
 public:
  GoalPostFinder(Recognizer& recognizer, const Frame& f, std::size_t goal, const Blob& g, VisionResult& out)
      : r_(recognizer),
        p_(recognizer.parameters_),
        f_(f),
        goal_(goal),
        g_(g),
        out_(out),
        turn_(f.camera, f.width),
        drop_(std::max(1.0F, p_.goalPostMinDropPx * f.scale)),
        reach_(std::max(3, static_cast<int>(std::lround(4.0F * f.scale)))) {}

  // Fills the outline from the blob's runs; false when it spans fewer than three columns.
  bool traceOutline(std::int32_t blobIndex) {
    if (!placeOutline()) return false;
    std::fill(r_.bottomRow_.begin(), r_.bottomRow_.begin() + columns_, -1);
    std::fill(r_.bottomOnBorder_.begin(), r_.bottomOnBorder_.begin() + columns_, 0);
    const auto& runs = f_.segments.runs();
    for (std::size_t i = static_cast<std::size_t>(g_.firstRun); i < f_.segments.runCount(); ++i) {
      const Run& r = runs[i];
      if (static_cast<std::int32_t>(r.y) > g_.y1) break;
      if (r.blob != blobIndex) continue;
      if (turn_.roll == 0.0F)
        traceUnturnedRun(r);
      else
        traceTurnedRun(r);
    }
    if (turn_.roll == 0.0F) markUnturnedBorder();
    return true;
  }

  // The outline's ends with ground contact; false when fewer than three columns have it.
  bool trimEnds() {
    x0_ = 0;
    x1_ = columns_ - 1;
    while (x0_ < x1_ && rowAt(x0_) < 0) ++x0_;
    while (x1_ > x0_ && rowAt(x1_) < 0) --x1_;
    bool leftCut = false;
    bool rightCut = false;
    while (x0_ < x1_ && (onBorder(x0_) || rowAt(x0_) < 0)) {
      leftCut = true;
      ++x0_;
    }
    while (x1_ > x0_ && (onBorder(x1_) || rowAt(x1_) < 0)) {
      rightCut = true;
      --x1_;
    }
    if (x1_ - x0_ < 2) return false;
    leftEndOnBorder_ = endOnImageBorder(x0_, leftCut);
    rightEndOnBorder_ = endOnImageBorder(x1_, rightCut);
    return true;
  }

  // The front posts are the goal's nearest points, so the outline is lowest at their feet: the
  // left post is the lowest point of the left half, the right post of the right half. The outline
  // must rise again towards the blob's end (else the post may lie beyond the image edge or behind
  // something), and green must lie below the foot.
  void reportPosts() {
    const int split = std::clamp(static_cast<int>(std::lround(turn_.u(g_.cx, g_.cy) - uBase_)), x0_, x1_);
    GoalModelSide sides[2] = {{x0_, split, ObjectKind::GoalPostLeft}, {split, x1_, ObjectKind::GoalPostRight}};
    // Seen from outside a side wall, the nearest point is the post on that wall's side, wherever the
    // centroid falls (the wall's outer face can outweigh the mouth); the post is the plateau's side
    // towards the mouth, and the other post lies beyond the mouth.
    const goal_outline::Plateau nearest = goal_outline::lowestPlateau(outline(), x0_, x1_);
    const int face = sideWallFace(nearest);
    if (face > 0) {
      report(ObjectKind::GoalPostRight, nearest.first, nearest.row, static_cast<float>(nearest.first) - 0.5F, false);
      sides[0].to = nearest.first - reach_;  // the step to the mouth belongs to neither post
      sides[1].from = sides[1].to + 1;
    } else if (face < 0) {
      report(ObjectKind::GoalPostLeft, nearest.last, nearest.row, static_cast<float>(nearest.last) + 0.5F, false);
      sides[1].from = nearest.last + reach_;
      sides[0].to = sides[0].from - 1;
    }
    for (const GoalModelSide& side : sides) {
      if (side.from > side.to) continue;
      const bool left = side.kind == ObjectKind::GoalPostLeft;
      Foot foot;
      if (!footOnSide(side, left, foot) || occludedBeside(foot, left)) continue;
      // The post is the outer side of the plateau at the foot; its foot meets the ground there.
      const float u = left ? static_cast<float>(foot.column) - 0.5F : static_cast<float>(foot.column) + 0.5F;
      report(side.kind, foot.rowColumn, foot.row, u, foot.atImageEdge);
    }
  }

 private:
  // A post's foot on the outline: `column` is where the post stands, `rowColumn` the outline's
  // column whose row is the foot's (the post's column but at a ragged end), `row` that row.
  struct Foot {
    int column = -1;
    int rowColumn = -1;
    std::int32_t row = -1;
    bool atImageEdge = false;
  };

  std::span<const std::int32_t> outline() const { return r_.bottomRow_; }
  std::int32_t rowAt(int column) const { return r_.bottomRow_[static_cast<std::size_t>(column)]; }
  bool onBorder(int column) const { return r_.bottomOnBorder_[static_cast<std::size_t>(column)] != 0; }

  // A point of the turned outline (column edge `u`, row edge `v`) in the image.
  Vec2 toImage(float u, float v) const {
    const float tu = u + uBase_;
    const float tv = v + vBase_;
    return Vec2{tu * turn_.cosRoll - tv * turn_.sinRoll, tu * turn_.sinRoll + tv * turn_.cosRoll};
  }

  // The blob's bounding box turned: where column 0 and row 0 lie, and how many columns there are.
  bool placeOutline() {
    float uLow = 1e9F, uHigh = -1e9F, vLow = 1e9F;
    for (const float x : {static_cast<float>(g_.x0), static_cast<float>(g_.x1)})
      for (const float y : {static_cast<float>(g_.y0), static_cast<float>(g_.y1)}) {
        uLow = std::min(uLow, turn_.u(x, y));
        uHigh = std::max(uHigh, turn_.u(x, y));
        vLow = std::min(vLow, turn_.v(x, y));
      }
    uBase_ = std::floor(uLow);
    vBase_ = std::floor(vLow);
    const float uSpan = std::ceil(uHigh) - uBase_;
    if (!(uSpan >= 2.0F) || uSpan >= static_cast<float>(r_.bottomRow_.size())) return false;
    columns_ = static_cast<int>(uSpan) + 1;
    return true;
  }

  // Unrolled, the image's own columns and rows (uBase = x0, vBase = y0).
  void traceUnturnedRun(const Run& r) {
    const int y = static_cast<int>(r.y);
    for (int x = r.x0; x <= r.x1; ++x) {
      std::int32_t& lowest = r_.bottomRow_[static_cast<std::size_t>(x - g_.x0)];
      lowest = std::max(lowest, y - g_.y0);
    }
  }

  void traceTurnedRun(const Run& r) {
    const int y = static_cast<int>(r.y);
    for (int x = r.x0; x <= r.x1; ++x) {
      const float u = turn_.u(static_cast<float>(x), static_cast<float>(y)) - uBase_;
      const float v = turn_.v(static_cast<float>(x), static_cast<float>(y)) - vBase_;
      if (u <= -0.5F || v <= -0.5F) continue;
      const int column = rounded(u);
      if (column >= columns_) continue;
      const auto c = static_cast<std::size_t>(column);
      const int row = rounded(v);
      if (row <= r_.bottomRow_[c]) continue;
      r_.bottomRow_[c] = row;
      r_.bottomOnBorder_[c] = x == 0 || x == f_.width - 1 || y + 1 >= f_.height ? 1 : 0;
    }
  }

  // Columns whose lowest pixel lies on the image border show no ground contact: the blob runs on
  // beyond the border there (rolled, a side border cuts several columns at the outline's end, and
  // the turned runs mark them as they go).
  void markUnturnedBorder() {
    for (int u = 0; u < columns_; ++u) {
      const int x = u + g_.x0;
      const std::int32_t row = rowAt(u);
      const int y = row + g_.y0;
      r_.bottomOnBorder_[static_cast<std::size_t>(u)] =
          row >= 0 && (x == 0 || x == f_.width - 1 || y + 1 >= f_.height) ? 1 : 0;
    }
  }

  // Whether the outline's end at `column` lies on the image border: the blob may run on beyond
  // it. Rolled, the top and bottom borders cut the outline's ends as well as the sides.
  bool endOnImageBorder(int column, bool touchesSide) const {
    if (touchesSide) return true;
    const Vec2 end = toImage(static_cast<float>(column), static_cast<float>(rowAt(column)));
    return std::min(end.x, end.y) < 1.5F || end.x > static_cast<float>(f_.width) - 2.5F ||
           end.y > static_cast<float>(f_.height) - 2.5F;
  }

  // +1 when the outline shows a side wall's outer face right of the nearest plateau (the nearer
  // post is then the right post), -1 left of it, 0 none. The face is a side wall when from the
  // post to the back corner it spans the goal's depth on the ground (a post's inner face and the
  // back wall beyond it would span more).
  int sideWallFace(const goal_outline::Plateau& nearest) const {
    const goal_outline::OuterFace candidate =
        goal_outline::outerFace(outline(), x0_, x1_, leftEndOnBorder_, rightEndOnBorder_, nearest, drop_, reach_);
    if (candidate.side == 0) return 0;
    const float side = static_cast<float>(candidate.side);
    const int postColumn = candidate.side > 0 ? nearest.first : nearest.last;
    const Vec2 postImage =
        toImage(static_cast<float>(postColumn) - 0.5F * side, static_cast<float>(nearest.row) + 0.5F);
    const Vec2 cornerImage =
        toImage(static_cast<float>(candidate.endColumn) + 0.5F * side, static_cast<float>(candidate.endRow) + 0.5F);
    Vec2 post;
    Vec2 corner;
    if (f_.camera.intersectPlane(postImage.x, postImage.y, 0.0F, post) &&
        f_.camera.intersectPlane(cornerImage.x, cornerImage.y, 0.0F, corner) &&
        std::abs(std::hypot(corner.x - post.x, corner.y - post.y) - p_.goalDepthMm) <= 0.5F * p_.goalDepthMm)
      return candidate.side;
    return 0;
  }

  // The post's foot on one side of the outline: the side's lowest point, where the outline rises
  // from it towards the blob's end; false when there is no post to see on this side.
  bool footOnSide(const GoalModelSide& side, bool left, Foot& foot) const {
    const goal_outline::Plateau lowest = goal_outline::lowestPlateau(outline(), side.from, side.to);
    if (lowest.row < 0) return false;
    // Where the blob ends on this side: the outline there must be higher than the foot, and the
    // blob must not run into the image edge (the post could be beyond it).
    const int endColumn = left ? x0_ : x1_;
    foot.atImageEdge = left ? leftEndOnBorder_ : rightEndOnBorder_;
    foot.column = left ? lowest.first : lowest.last;
    foot.rowColumn = foot.column;
    // Lowest where the half meets the other half: the goal is seen at a slant with its nearer
    // post out of view, and the outline falls all the way from the far end, whose column is the
    // far post if the outline rises from it towards the back corner.
    const int innerColumn = left ? side.to : side.from;
    if ((left ? lowest.last : lowest.first) == innerColumn && foot.column != endColumn) {
      if (foot.atImageEdge) return false;
      foot.column = endColumn;
      foot.rowColumn = goal_outline::farPostFootAtEnd(outline(), endColumn, innerColumn, reach_);
      if (foot.rowColumn < 0) return false;
    }
    if (!postNotBackWall(lowest, left, foot.column != endColumn)) return false;
    foot.row = rowAt(foot.rowColumn);
    if (foot.row < 0) return false;
    // Cut by the image edge, the post may lie beyond it: the outline must rise again from the
    // foot to the edge (the side wall behind the post) by `drop` rows.
    return !(foot.atImageEdge && (foot.column == endColumn || static_cast<float>(foot.row - rowAt(endColumn)) < drop_));
  }

  // A low point with the blob running on beyond it is a post when the blob beyond is the post's
  // own edge (off the image centre, a pitched camera leans vertical edges: it climbs at least a
  // row per column to the blob's end), or with the mouth a step farther on its inner side (the
  // post's outer face beyond it, cut by the image edge); else it is the back wall's nearest point,
  // its post out of view or hidden. Ragged end columns do not count as the blob running on.
  bool postNotBackWall(const goal_outline::Plateau& lowest, bool left, bool runsOn) const {
    const int endColumn = left ? x0_ : x1_;
    const int outwardRun = left ? lowest.first - x0_ : x1_ - lowest.last;
    const bool postEdgeBeyond = lowest.row - rowAt(endColumn) >= outwardRun;
    return !(runsOn && outwardRun >= reach_ && !postEdgeBeyond &&
             !goal_outline::stepBeyond(outline(), left ? lowest.last : lowest.first, left ? 1 : -1, x0_, x1_,
                                       lowest.row, drop_, reach_));
  }

  // Where the blob ends beside the post, a robot standing in front of the goal may end it: above
  // the foot no uniform colour may lie just outside (white would catch field lines).
  bool occludedBeside(const Foot& foot, bool left) const {
    const Vec2 footImage = toImage(static_cast<float>(foot.column), static_cast<float>(foot.row));
    const int footImageRow = static_cast<int>(std::lround(footImage.y));
    const int probeRow = footImageRow - std::max(2, (footImageRow - g_.y0) / 3);
    const int blobEnd = left ? g_.x0 : g_.x1;
    const int outward = left ? -1 : 1;
    bool occluded = false;
    for (const SymbolicColor c : {SymbolicColor::Red, SymbolicColor::DarkBlue})
      occluded = occluded || f_.horizontal(probeRow, blobEnd + outward, blobEnd + outward * reach_, c);
    return occluded;
  }

  // Reports a post whose foot meets the ground at (`u`, `footRow`) of the turned outline, if green
  // lies below it; `column` is the outline's column holding the foot.
  void report(ObjectKind kind, int column, std::int32_t footRow, float u, bool atImageEdge) const {
    const Vec2 image = toImage(u, static_cast<float>(footRow) + 0.5F);
    const Vec2 centre = toImage(static_cast<float>(column), static_cast<float>(footRow));
    const int imageColumn = static_cast<int>(std::lround(centre.x));
    const int imageRow = static_cast<int>(std::lround(centre.y));
    if (imageColumn < 0 || imageColumn >= f_.width || imageRow < 0 || imageRow >= f_.height - 1) return;
    if (!f_.vertical(imageColumn, imageRow + 1, imageRow + reach_, SymbolicColor::Green)) return;
    Vec2 foot;
    if (!f_.camera.intersectPlane(image.x, image.y, 0.0F, foot)) return;
    DetectedObject o;
    o.kind = kind;
    o.id = static_cast<std::uint8_t>(goal_);
    o.colors = {g_.color, SymbolicColor::None};
    o.x = imageColumn;
    o.y = g_.y0;
    o.w = 1;
    o.h = std::max(1, imageRow - g_.y0 + 1);
    o.distanceMm = std::hypot(foot.x, foot.y);
    o.bearing = std::atan2(foot.y, foot.x);
    // One row of foot error at this range (ground projection), at least 5 %.
    Vec2 nearer;
    const float rowError = f_.camera.intersectPlane(image.x, image.y + 1.0F, 0.0F, nearer)
                               ? std::abs(o.distanceMm - std::hypot(nearer.x, nearer.y))
                               : 0.2F * o.distanceMm;
    o.distanceSigmaMm = std::max(rowError, 0.05F * o.distanceMm);
    // Lower than a goal's: about one post in twenty is something else (a robot's edge before it).
    o.confidence = atImageEdge ? 0.4F : 0.5F;
    o.centerPx = {image.x, image.y};
    out_.objects.push_back(o);
    out_.landmarks.landmarks.push_back(
        landmarkOf(o, kind == ObjectKind::GoalPostLeft ? LandmarkType::GoalPostLeft : LandmarkType::GoalPostRight,
                   1.5F / f_.camera.fx()));
  }

  Recognizer& r_;
  const RecognitionParameters& p_;
  const Frame& f_;
  std::size_t goal_;
  const Blob& g_;
  VisionResult& out_;
  Turn turn_;
  float drop_;
  int reach_;
  float uBase_ = 0.0F;
  float vBase_ = 0.0F;
  int columns_ = 0;
  int x0_ = 0;  // the outline's columns with ground contact
  int x1_ = 0;
  bool leftEndOnBorder_ = false;
  bool rightEndOnBorder_ = false;
};

void Recognizer::findGoalPosts(const Frame& f, std::size_t goal, std::int32_t blobIndex, const Blob& g,
                               VisionResult& out) {
  if (g.width() < 3) return;
  GoalPostFinder posts(*this, f, goal, g, out);
  if (posts.traceOutline(blobIndex) && posts.trimEnds()) posts.reportPosts();
}

}  // namespace trot::vision
