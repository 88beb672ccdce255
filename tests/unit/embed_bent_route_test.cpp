// Unit tests of tmq-embed's bent routes (bent_route): the waypoint next to a
// cone that a straight line passes on the wrong side, on a traced tmq-gen
// model (icosa: cones of valence 3 and 5) with every patch chart as the
// development.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/predicates.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/bent_route.h"
#include "tools/embed/patch_frames.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

using Model = test::TracedModel;
Model icosa() { return test::traced_icosa(); }

TEST(EmbedBentRoute, AWaypointNextToEachConeOnTheLayoutsSide) {
  const Model md = icosa();
  const TMesh& t = md.t;
  const SeamlessMesh& M = md.mesh;
  const embed::PatchFrames frames = embed::build_patch_frames(t);
  int tried = 0;
  for (size_t p = 0; p < t.patches.size(); ++p) {
    const TPatch& P = t.patches[p];
    for (int c = 0; c < 4; ++c) {
      const HalfArc first = P.sides[c].front();
      if (!first.forward) continue;
      const int node = half_arc_from(t, first);
      if (t.nodes[node].kind != NodeKind::cone) continue;
      // a line across the corner just outside the patch, in the patch's own chart:
      // it has the cone on the patch's side; the layout wants it on the other
      const Vec2 X = embed::patch_corner(P, c);
      const Vec2 in = direction_vector(c) + direction_vector((c + 1) % 4);  // into the patch
      const Vec2 along{-in.v, in.u};
      const Vec2 from = X - 0.125 * in - 4.0 * along, to = X - 0.125 * in + 4.0 * along;
      const int wrong = orient2d(from, to, X);
      ASSERT_NE(wrong, 0);
      embed::WrongCone w;
      w.node = node, w.pos = X, w.tt = 0.5, w.side = -wrong, w.patch = static_cast<int>(p), w.corner = c;
      std::vector<embed::Waypoint> way;
      ASSERT_TRUE(embed::bent_route_waypoints(t, frames, M, from, to, {w}, way)) << "patch " << p << " corner " << c;
      ASSERT_EQ(way.size(), 1u);
      const embed::Waypoint& W = way[0];
      // a regular mesh vertex of a face at the cone
      const int cv = t.nodes[node].vertex;
      int kw = -1, kc = -1;
      for (int k = 0; k < 3; ++k) {
        if (M.mesh.faces[W.face][k] == W.vertex) kw = k;
        if (M.mesh.faces[W.face][k] == cv) kc = k;
      }
      ASSERT_GE(kw, 0);
      ASSERT_GE(kc, 0);
      EXPECT_EQ(M.vertex_kind[W.vertex], VertexKind::regular);
      // its chart position carried into the development, inside the patch's corner
      EXPECT_EQ(W.face_to_dev.apply(M.uv(3 * W.face + kw)), W.dev);
      EXPECT_EQ(W.face_to_dev.apply(M.uv(3 * W.face + kc)), X);
      const Vec2 d = W.dev - X;
      EXPECT_GT(cross(direction_vector(c), d), 0);
      EXPECT_GT(cross(d, direction_vector((c + 1) % 4)), 0);
      // the bent route has the cone on the layout's side of both pieces
      EXPECT_EQ(orient2d(from, W.dev, X), -wrong);
      EXPECT_EQ(orient2d(W.dev, to, X), -wrong);
      ++tried;
    }
  }
  EXPECT_GT(tried, 10);
}

TEST(EmbedBentRoute, NoWaypointWhenNoVertexLeavesTheConeOnItsSide) {
  const Model md = icosa();
  const TMesh& t = md.t;
  const embed::PatchFrames frames = embed::build_patch_frames(t);
  for (size_t p = 0; p < t.patches.size(); ++p) {
    const TPatch& P = t.patches[p];
    const HalfArc first = P.sides[0].front();
    if (!first.forward || t.nodes[half_arc_from(t, first)].kind != NodeKind::cone) continue;
    // a line through the patch far inside: asking for the cone on the far side of it
    // would need a waypoint beyond the line, which no vertex next to the cone is
    const Vec2 X = embed::patch_corner(P, 0);
    const Vec2 from = X + Vec2{3, -40}, to = X + Vec2{3, 40};
    embed::WrongCone w;
    w.node = half_arc_from(t, first), w.pos = X, w.tt = 0.5, w.side = -orient2d(from, to, X), w.patch = static_cast<int>(p),
    w.corner = 0;
    std::vector<embed::Waypoint> way;
    EXPECT_FALSE(embed::bent_route_waypoints(t, frames, md.mesh, from, to, {w}, way));
    return;
  }
  FAIL() << "no patch with a cone at corner 0 and its side leaving it";
}

}  // namespace
}  // namespace tmq
