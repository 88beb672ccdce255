// Exact geometric predicates on doubles (robust for any finite input, not
// only grid coordinates). The CGAL headers stay inside predicates.cpp, so
// including this header costs nothing at compile time.
#pragma once
#include "formats/geometry.h"

namespace tmq {

// Sign of the signed area of triangle (a, b, c): +1 counter-clockwise,
// -1 clockwise, 0 collinear (or coincident points). Exact.
int orient2d(Vec2 a, Vec2 b, Vec2 c);

}  // namespace tmq
