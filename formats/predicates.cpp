#include "formats/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace tmq {

int orient2d(Vec2 a, Vec2 b, Vec2 c) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  static const K::Orientation_2 orientation = K().orientation_2_object();
  const CGAL::Orientation o =
      orientation(K::Point_2(a.u, a.v), K::Point_2(b.u, b.v), K::Point_2(c.u, c.v));
  return o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0;
}

}  // namespace tmq
