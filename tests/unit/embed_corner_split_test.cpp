// Unit tests of tmq-embed's split of a cone's surface angle (corner_split):
// the choice on angles alone (split_corners), and the moves on a small grid
// mesh whose centre vertex sits off-centre in 3D (its chart is flat, its
// surface corners are not), with the waypoints checked exactly in a
// development rotated and shifted against the chart.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/seamless.h"
#include "tools/embed/corner_split.h"
#include "tools/embed/vertex_wedges.h"

namespace tmq {
namespace {

constexpr double kDeg = M_PI / 180;

double widest(const std::vector<double>& at, double total) {
  double w = 0;
  for (size_t i = 0; i < at.size(); ++i) w = std::max(w, i + 1 < at.size() ? at[i + 1] - at[i] : at[0] + total - at[i]);
  return w;
}

TEST(EmbedCornerSplit, NothingMovesWhenEveryCornerIsNarrowEnough) {
  const double total = 2 * M_PI;
  const auto s = embed::split_corners({0, 120 * kDeg, 240 * kDeg}, total, {60 * kDeg, 180 * kDeg}, 120 * kDeg, 150 * kDeg);
  EXPECT_EQ(s.pick, (std::vector<int>{-1, -1, -1}));
  EXPECT_NEAR(s.widest_before, 120 * kDeg, 1e-12);
  EXPECT_NEAR(s.widest_after, 120 * kDeg, 1e-12);
}

TEST(EmbedCornerSplit, AReflexCornerIsSplitByMovingTheFewestEnds) {
  // corners 30, 100, 230 degrees. Reachable: the end at 0 to 250 (-110) gives 140, 100, 120 (one
  // move, the narrowest widest corner); 0 to 100 and 130 to 250 give 100, 150, 110 (two moves);
  // 130 to 190 gives 30, 160, 170
  const double total = 2 * M_PI;
  const std::vector<double> ends{0, 30 * kDeg, 130 * kDeg};
  const std::vector<double> cand{190 * kDeg, 250 * kDeg, 100 * kDeg};
  const auto s = embed::split_corners(ends, total, cand, 120 * kDeg, 150 * kDeg);
  EXPECT_NEAR(s.widest_before, 230 * kDeg, 1e-12);
  EXPECT_EQ(s.pick, (std::vector<int>{1, -1, -1}));
  EXPECT_NEAR(s.widest_after, 140 * kDeg, 1e-9);
  // with a looser aim the fewest moves still win: 130 -> 190 is one move too, but 170 > 160
  const auto t = embed::split_corners(ends, total, cand, 120 * kDeg, 170 * kDeg);
  EXPECT_EQ(t.pick.size(), 3u);
  int moved = 0;
  for (int p : t.pick) moved += p >= 0;
  EXPECT_EQ(moved, 1);
  EXPECT_LE(t.widest_after, 170 * kDeg + 1e-9);
  std::vector<double> after;
  for (size_t i = 0; i < ends.size(); ++i) after.push_back(t.pick[i] < 0 ? ends[i] : cand[t.pick[i]]);
  if (t.pick[0] >= 0) after[0] -= total;  // the end at 0 moved clockwise past 0
  EXPECT_NEAR(widest(after, total), t.widest_after, 1e-9);
}

TEST(EmbedCornerSplit, EndsMoveNoFurtherThanAllowedAndKeepTheirOrder) {
  const double total = 2 * M_PI;
  // the only way to split the 270-degree corner would be a move of 150 degrees: not allowed
  const auto s = embed::split_corners({0, 90 * kDeg}, total, {225 * kDeg}, 120 * kDeg, 150 * kDeg);
  EXPECT_EQ(s.pick, (std::vector<int>{-1, -1}));
  EXPECT_NEAR(s.widest_after, 270 * kDeg, 1e-12);
  // a move across a neighbour's position is refused when it would swap them
  const auto t = embed::split_corners({0, 20 * kDeg}, total, {40 * kDeg}, 120 * kDeg, 150 * kDeg);
  EXPECT_EQ(t.pick, (std::vector<int>{-1, 0}));  // the end at 20 moves to 40; 0 -> 40 would pass it
}

// The 5 x 5 grid [-2, 2]^2 (squares cut along the diagonal (i, j)-(i+1, j+1)),
// chart = the grid; in 3D the centre vertex 12 is moved to (0.9, 0, 0).
SeamlessMesh off_centre_grid() {
  TriMesh m;
  m.source = "grid";
  std::vector<Vec2> uv;
  for (int j = -2; j <= 2; ++j)
    for (int i = -2; i <= 2; ++i) {
      uv.push_back({static_cast<double>(i), static_cast<double>(j)});
      m.positions.push_back({static_cast<double>(i), static_cast<double>(j), 0});
    }
  m.positions[12] = {0.9, 0, 0};
  auto id = [](int i, int j) { return (j + 2) * 5 + (i + 2); };
  for (int j = -2; j < 2; ++j)
    for (int i = -2; i < 2; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      for (const auto& f : {std::array<int, 3>{a, b, c}, std::array<int, 3>{a, c, d}}) {
        m.faces.push_back(f);
        for (int v : f) m.uvs.push_back(uv[v]);
      }
    }
  return make_seamless_mesh(std::move(m));
}

// The face at vertex 12 whose corner holds chart direction d (from the origin).
int face_holding(const SeamlessMesh& M, Vec2 d) {
  for (int f = 0; f < M.num_faces(); ++f) {
    const int c = corner_of(M.mesh, f, 12);
    if (c < 0) continue;
    const Vec2 a = M.uv(3 * f + (c + 1) % 3), b = M.uv(3 * f + (c + 2) % 3);
    if (cross(a, d) >= 0 && cross(d, b) > 0) return f;
  }
  return -1;
}

TEST(EmbedCornerSplit, AnEndMovesOntoTheMeshEdgeThatSplitsTheWidestCornerOnTheSurface) {
  const SeamlessMesh M = off_centre_grid();
  // ends along (1, 0), (0, 1), (-1, -1): on the surface at 0, 132 and 208 degrees round (0.9, 0),
  // corners of 132, 76 and 152 degrees; the edge to (0, -1) is at 228 degrees
  const std::vector<Vec2> dirs{{1, 0}, {0, 1}, {-1, -1}};
  std::vector<embed::SeparatrixEnd> ends;
  const Vec2 cone_dev{5, 7};
  for (size_t i = 0; i < dirs.size(); ++i)
    ends.push_back({static_cast<int>(i), true, face_holding(M, dirs[i]), dirs[i], rotate(dirs[i], 1), cone_dev,
                    cone_dev + rotate(Vec2{4 * dirs[i].u, 4 * dirs[i].v}, 1), true});
  double before = 0, after = 0;
  // below the threshold: nothing moves
  EXPECT_TRUE(embed::split_cone_corners(M, 12, ends, 160, &before, &after).empty());
  EXPECT_NEAR(before, 152.24, 0.01);
  const auto moves = embed::split_cone_corners(M, 12, ends, 140, &before, &after);
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].end, 2);
  EXPECT_EQ(moves[0].waypoint.vertex, 7);  // (0, -1)
  EXPECT_NEAR(after, 132.0, 0.1);
  // the waypoint in the development: the chart's (0, -1) turned a quarter and moved to the cone's place, exactly
  EXPECT_EQ(moves[0].waypoint.dev, rotate(Vec2{0, -1}, 1) + cone_dev);
  const Transition& T = moves[0].waypoint.face_to_dev;
  EXPECT_EQ(T.apply(M.uv(3 * moves[0].waypoint.face + corner_of(M.mesh, moves[0].waypoint.face, 12))), cone_dev);
  // the corners after the move, measured again round the vertex
  std::vector<embed::CurveEnd> moved;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const Vec2 d = i == 2 ? Vec2{0, -1} : dirs[i];
    moved.push_back({static_cast<int>(i), face_holding(M, d), d, 0});
  }
  double w = 0;
  for (const auto& x : embed::vertex_wedges(M, 12, moved)) w = std::max(w, x.surface);
  EXPECT_NEAR(w, after, 1e-6);
}

TEST(EmbedCornerSplit, NoEndMovesOntoAnEdgeWhoseOtherVertexAnotherSeparatrixPasses) {
  // as above, but vertex 7 at (0, -1) is refused (two other separatrices cross there, at a chord
  // route's grid point: the moved end would meet both there): the end takes another edge or none
  const SeamlessMesh M = off_centre_grid();
  const std::vector<Vec2> dirs{{1, 0}, {0, 1}, {-1, -1}};
  std::vector<embed::SeparatrixEnd> ends;
  const Vec2 cone_dev{5, 7};
  for (size_t i = 0; i < dirs.size(); ++i)
    ends.push_back({static_cast<int>(i), true, face_holding(M, dirs[i]), dirs[i], rotate(dirs[i], 1), cone_dev,
                    cone_dev + rotate(Vec2{4 * dirs[i].u, 4 * dirs[i].v}, 1), true});
  double before = 0, after = 0;
  const auto free_moves = embed::split_cone_corners(M, 12, ends, 140, &before, &after);
  ASSERT_EQ(free_moves.size(), 1u);
  EXPECT_EQ(free_moves[0].waypoint.vertex, 7);
  const auto moves = embed::split_cone_corners(M, 12, ends, 140, &before, &after, [](int v) { return v == 7; });
  for (const auto& m : moves) EXPECT_NE(m.waypoint.vertex, 7);
  EXPECT_NEAR(before, 152.24, 0.01);
  EXPECT_GE(after, 132.0 - 0.1);  // no better than with vertex 7
}

TEST(EmbedCornerSplit, NoMoveAtABoundaryVertexOrWithFewerThanTwoEnds) {
  const SeamlessMesh M = off_centre_grid();
  std::vector<embed::SeparatrixEnd> one{{0, true, face_holding(M, {1, 0}), {1, 0}, {1, 0}, {0, 0}, {4, 0}, true}};
  EXPECT_TRUE(embed::split_cone_corners(M, 12, one, 0).empty());
  EXPECT_TRUE(embed::split_cone_corners(M, 0, {}, 0).empty());
}

}  // namespace
}  // namespace tmq
