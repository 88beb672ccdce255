// Unit tests of the points between a layout node's two grid points
// (strip_points.h): the walk along a straight segment of the chart finds the
// face a point lies in across the transitions (and says so where it leaves
// the mesh); the points between two candidates lie at k / 8 of the segment in
// the common chart, on the sanitization grid, named alike whichever candidate
// comes first.
#include <gtest/gtest.h>

#include <set>

#include "formats/predicates.h"
#include "tests/unit/gen_models.h"
#include "tools/embed/strip_points.h"

namespace tmq {
namespace {

bool in_face(const SeamlessMesh& M, int f, Vec2 p) {
  const Vec2 u0 = M.uv(3 * f), u1 = M.uv(3 * f + 1), u2 = M.uv(3 * f + 2);
  return orient2d(u0, u1, p) >= 0 && orient2d(u1, u2, p) >= 0 && orient2d(u2, u0, p) >= 0;
}

Vec2 centroid(const SeamlessMesh& M, int f) {
  return (1.0 / 3) * (M.uv(3 * f) + M.uv(3 * f + 1) + M.uv(3 * f + 2));
}

TEST(EmbedStripPoints, TheWalkFindsTheFaceAcrossTheTransitions) {
  const SeamlessMesh M = test::generated_mesh(Family::icosa, 3);
  int checked = 0;
  for (int f = 0; f < M.num_faces(); f += 7) {
    const Vec2 a = centroid(M, f);
    // its own centroid: no step
    int g = -1;
    Transition T;
    ASSERT_TRUE(embed::walk_to(M, f, a, a, &g, &T));
    EXPECT_EQ(g, f);
    EXPECT_TRUE(T.is_identity());
    // the centroid of each neighbour, in f's chart
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * f + k, tw = M.conn.twin[h];
      if (tw < 0) continue;
      const Vec2 x = M.transition[h].inverse().apply(centroid(M, tw / 3));
      ASSERT_TRUE(embed::walk_to(M, f, a, x, &g, &T)) << "face " << f << " edge " << k;
      EXPECT_TRUE(in_face(M, g, T.apply(x))) << "face " << f << " edge " << k;
      EXPECT_EQ(g, tw / 3);
      EXPECT_EQ(T, M.transition[h]);
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(EmbedStripPoints, TheWalkStopsAtTheBoundary) {
  const SeamlessMesh M = test::generated_mesh(Family::disk, 2);
  ASSERT_GT(M.num_faces(), 0);
  // far outside the disk's chart: the walk leaves the mesh
  const Vec2 a = centroid(M, 0);
  int g = -1;
  Transition T;
  EXPECT_FALSE(embed::walk_to(M, 0, a, a + Vec2{1e4, 3e3}, &g, &T));
}

TEST(EmbedStripPoints, PointsBetweenTwoCandidatesAtEighthsNamedAlikeEitherWay) {
  const SeamlessMesh M = test::generated_mesh(Family::icosa, 3);
  const double step = M.report.grid / 2;
  // two corners of face 0 as the two candidates of a node, in face 0's chart
  embed::GridView a, b;
  a.key = {-1 - 5, 0}, a.at = {0, M.uv(0)};
  b.key = {12, 3}, b.at = {0, M.uv(1)};
  const auto mid = embed::points_between(M, a, b, 42, step);
  ASSERT_EQ(mid.size(), static_cast<size_t>(embed::kStripSteps - 1));
  // from the candidate of smaller key: a's key (-6, 0) < b's (12, 3)
  for (size_t i = 0; i < mid.size(); ++i) {
    const double t = static_cast<double>(i + 1) / embed::kStripSteps;
    EXPECT_EQ(mid[i].key, embed::GridKey(embed::kStripKey - 42, static_cast<long>(i + 1)));
    const Vec2 x = mid[i].face_to_patch.apply(mid[i].at.uv), want = M.uv(0) + t * (M.uv(1) - M.uv(0));
    EXPECT_LE(std::abs(x.u - want.u), step) << i;
    EXPECT_LE(std::abs(x.v - want.v), step) << i;
    EXPECT_EQ(std::round(mid[i].at.uv.u / step) * step, mid[i].at.uv.u);
    EXPECT_TRUE(in_face(M, mid[i].at.face, mid[i].at.uv));
  }
  const auto back = embed::points_between(M, b, a, 42, step);
  ASSERT_EQ(back.size(), mid.size());
  for (size_t i = 0; i < mid.size(); ++i) {
    EXPECT_EQ(back[i].key, mid[i].key);
    EXPECT_EQ(back[i].at.face, mid[i].at.face);
    EXPECT_EQ(back[i].at.uv, mid[i].at.uv);
  }
  // one point: nothing between
  EXPECT_TRUE(embed::points_between(M, a, a, 42, step).empty());
}

}  // namespace
}  // namespace tmq
