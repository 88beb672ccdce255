#include "tools/embed/strip_points.h"

#include <cmath>

#include "formats/predicates.h"

namespace tmq::embed {

bool walk_to(const SeamlessMesh& M, int f0, Vec2 from, Vec2 x, int* face, Transition* f0_to_face) {
  int f = f0;
  Transition T;
  Vec2 a = from, p = x;  // in f's chart
  const int limit = 4 * M.num_faces() + 8;
  for (int step = 0; step < limit; ++step) {
    const Vec2 u[3] = {M.uv(3 * f), M.uv(3 * f + 1), M.uv(3 * f + 2)};
    if (orient2d(u[0], u[1], u[2]) <= 0) return false;  // a face of no area
    int exit = -1;
    for (int k = 0; k < 3 && exit < 0; ++k) {
      const Vec2 p0 = u[k], p1 = u[(k + 1) % 3];
      if (orient2d(p0, p1, p) >= 0) continue;  // x is on this edge's inner side
      // the segment a -> x leaves through this edge: its line passes between the edge's ends
      const int s0 = orient2d(a, p, p0), s1 = orient2d(a, p, p1);
      if (s0 * s1 <= 0) exit = k;
    }
    if (exit < 0) {
      bool inside = true;
      for (int k = 0; k < 3; ++k) inside = inside && orient2d(u[k], u[(k + 1) % 3], p) >= 0;
      if (!inside) return false;
      *face = f;
      *f0_to_face = T;
      return true;
    }
    const int h = 3 * f + exit, g = M.conn.twin[h];
    if (g < 0) return false;
    const Transition& X = M.transition[h];
    a = X.apply(a), p = X.apply(p);
    T = T.then(X);
    f = g / 3;
  }
  return false;
}

std::vector<GridView> points_between(const SeamlessMesh& M, const GridView& a0, const GridView& b0, int vertex,
                                     double step) {
  const bool swap = b0.key < a0.key;
  const GridView& a = swap ? b0 : a0;
  const GridView& b = swap ? a0 : b0;
  // both in the chart of a's face
  const Transition chart_to_a = a.face_to_patch.inverse();
  const Vec2 pa = a.at.uv, pb = chart_to_a.apply(b.face_to_patch.apply(b.at.uv));
  std::vector<GridView> out;
  if (pa == pb) return out;
  for (int k = 1; k < kStripSteps; ++k) {
    const double t = static_cast<double>(k) / kStripSteps;
    const Vec2 x = pa + t * (pb - pa);
    int f = -1;
    Transition T;
    if (!walk_to(M, a.at.face, pa, x, &f, &T)) continue;
    Vec2 y = T.apply(x);
    y = {std::round(y.u / step) * step, std::round(y.v / step) * step};
    const Vec2 u0 = M.uv(3 * f), u1 = M.uv(3 * f + 1), u2 = M.uv(3 * f + 2);
    if (!(orient2d(u0, u1, y) >= 0 && orient2d(u1, u2, y) >= 0 && orient2d(u2, u0, y) >= 0)) continue;
    GridView c;
    c.key = {kStripKey - vertex, k};
    c.at = {f, y};
    c.face_to_patch = T.inverse().then(a.face_to_patch);
    out.push_back(c);
  }
  return out;
}

}  // namespace tmq::embed
