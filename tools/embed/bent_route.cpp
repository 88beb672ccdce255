#include "tools/embed/bent_route.h"

#include <algorithm>
#include <cmath>

#include "formats/predicates.h"

namespace tmq::embed {

bool bent_route_waypoints(const TMesh& t, const PatchFrames& frames, const SeamlessMesh& M, Vec2 from, Vec2 to,
                          std::vector<WrongCone> wrong_cones, std::vector<Waypoint>& waypoints) {
  waypoints.clear();
  std::stable_sort(wrong_cones.begin(), wrong_cones.end(),
                   [](const WrongCone& a, const WrongCone& b) { return a.tt < b.tt; });
  for (const WrongCone& X : wrong_cones) {
    const TPatch& P = t.patches[X.patch];
    // an arc leaving the cone along a side of this corner, and its start face's chart in the patch's
    int arc = -1;
    bool left = true;
    const HalfArc first = P.sides[X.corner].front(), last = P.sides[(X.corner + 3) % 4].back();
    if (first.forward) arc = first.arc, left = true;
    else if (!last.forward) arc = last.arc, left = false;
    if (arc < 0 || t.arcs[arc].from != X.node) return false;
    const int xv = t.nodes[X.node].vertex;
    const int g = t.arcs[arc].face;
    const Transition F = left ? frames.face_to_left[arc] : frames.face_to_right[arc];
    const Vec2 e0 = direction_vector(X.corner), e1 = direction_vector((X.corner + 1) % 4);
    const Vec2 xp = patch_corner(P, X.corner);
    const Transition patch_to_dev = X.dev_to_patch.inverse();
    double best = 1e300;
    Waypoint pick{-1, -1, {}, {}};
    // round the cone both ways from the arc's face, at most half a turn each way
    for (int way_round = 0; way_round < 2; ++way_round) {
      int f = g;
      Transition A = F;  // chart of f -> patch chart
      double turned = 0;
      for (int steps = 0; steps < 64 && f >= 0; ++steps) {
        const int c = corner_of(M.mesh, f, xv);
        if (c < 0) break;
        for (int k = 1; k <= 2; ++k) {
          const int wv = M.mesh.faces[f][(c + k) % 3];
          const Vec2 wp = A.apply(M.uv(3 * f + (c + k) % 3));
          const Vec2 w = wp - xp;
          if (!(cross(e0, w) > 0 && cross(w, e1) > 0)) continue;  // not inside the patch's corner
          if (M.vertex_kind[wv] == VertexKind::cone || M.vertex_kind[wv] == VertexKind::boundary_corner ||
              M.conn.vertex_on_boundary[wv])
            continue;
          const Vec2 wd = patch_to_dev.apply(wp);
          if (orient2d(from, wd, X.pos) != X.side || orient2d(wd, to, X.pos) != X.side) continue;
          const double dist = norm(w);
          if (dist < best) best = dist, pick = {wv, f, wd, A.then(patch_to_dev)};
        }
        const Vec2 ea = M.uv(3 * f + (c + 1) % 3) - M.uv(3 * f + c), eb = M.uv(3 * f + (c + 2) % 3) - M.uv(3 * f + c);
        turned += std::atan2(std::fabs(cross(ea, eb)), dot(ea, eb));
        if (turned > M_PI) break;
        // the next face round the cone: counter-clockwise across the edge arriving at it, else clockwise
        const int h = way_round == 0 ? 3 * f + (c + 2) % 3 : 3 * f + c;
        const int tw = M.conn.twin[h];
        if (tw < 0) break;
        A = M.transition[tw].then(A);
        f = tw / 3;
      }
    }
    if (pick.vertex < 0) return false;
    waypoints.push_back(pick);
    from = pick.dev;
  }
  return true;
}

}  // namespace tmq::embed
