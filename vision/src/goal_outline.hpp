#pragma once
// The shape of a goal blob's bottom outline (per column, the lowest row of the blob): where the
// goal's walls meet the ground. Lower rows are nearer, so the front posts, the goal's nearest
// points, are its low points, and the back corners behind them are higher. The outline given here
// is taken in the image turned by the camera's roll, so that a rolled camera does not tilt it.

#include <cstdint>
#include <span>

namespace trot::vision::goal_outline {

// A run of columns of equal lowest row: the outline's lowest point over a range.
struct Plateau {
  int first = -1;
  int last = -1;
  std::int32_t row = -1;  // -1: no column of the range holds the blob
};

// The first lowest run of equal rows over columns [from, to]; `outline` is indexed by column.
Plateau lowestPlateau(std::span<const std::int32_t> outline, int from, int to);

// Whether the outline, within `reachColumns` columns of `from` going `direction` (+1 right, -1
// left; columns [x0, x1] only), rises by at least `minStepRows` above `row`: a step to something
// farther, such as the goal's mouth beside a post.
bool stepBeyond(std::span<const std::int32_t> outline, int from, int direction, int x0, int x1, std::int32_t row,
                float minStepRows, int reachColumns);

// Seen from beside the goal, outside one of its side walls, the nearer post stands inside the
// blob: that wall's outer face runs from the post to the blob's end (the back corner), its foot
// receding, and on the post's other side the goal's mouth shows the back wall, a step farther
// away. `side` is +1 when such a face runs right of `nearest` (the nearer post is then the right
// post), -1 when it runs left (the left post), 0 otherwise; `endColumn` and `endRow` are the
// face's far foot (the lowest row of the `reachColumns` columns at the blob's end, which may be
// ragged), for the caller to check the face's length on the ground against the goal's depth. A
// face cut by the image edge is not taken: the same outline could be a post's inner face with the
// rest of the goal beyond the edge.
struct OuterFace {
  int side = 0;
  int endColumn = -1;
  std::int32_t endRow = -1;
};
OuterFace outerFace(std::span<const std::int32_t> outline, int x0, int x1, bool touchesLeft, bool touchesRight,
                    const Plateau& nearest, float minStepRows, int reachColumns);

// A goal at a slant whose nearer post is out of view: the outline falls all the way across the
// blob towards the nearer side, and the far post is at the blob's far end `end` (the other end of
// the half is `inner`). It is a post where it is a low point, the far side wall's inner face rising
// from it to the back corner, or where the half is too flat to tell; where the outline instead
// recedes all the way from `inner` to the end, the end is a back corner, beyond a side wall's outer
// face. Returns the column holding the foot (passing over ragged end columns), or -1.
int farPostFootAtEnd(std::span<const std::int32_t> outline, int end, int inner, int reachColumns);

}  // namespace trot::vision::goal_outline
