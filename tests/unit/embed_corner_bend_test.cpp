#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/unit/gen_models.h"
#include "tools/embed/corner_bend.h"
#include "tools/embed/vertex_wedges.h"

namespace tmq::embed {
namespace {

constexpr double kDeg = M_PI / 180;

// A corner of tmq-gen cube --n 4 --sub 4 (a valence-3 cone, flat: 270 degrees on the surface and
// in the charts) and lines from it to grid vertices of its three cube faces, each (m, n) grid
// steps from the cone: m along the cube edge that begins the cube face counter-clockwise, n
// across (its iso-line is that cube edge; the line leaves atan(n / m) off it).
struct CubeCorner {
  SeamlessMesh M;
  int v = -1;
  std::vector<FanFace> fan;
  double s0 = 0;  // the chart position of a cube edge at v
  double h = 0;   // the grid step
};

CubeCorner cube_corner() {
  GenerateOptions o;
  o.family = Family::cube;
  o.params.n = 4;
  o.params.sub = 4;
  CubeCorner c;
  c.M = test::generated_mesh(o);
  for (int w = 0; w < c.M.num_vertices() && c.v < 0; ++w)
    if (c.M.vertex_kind[w] == VertexKind::cone) c.v = w;
  double t3 = 0, t2 = 0;
  c.fan = vertex_fan(c.M, c.v, t3, t2);
  for (const FanFace& F : c.fan)
    if (F.e1.u == 0 || F.e1.v == 0) {
      c.s0 = F.chart0;
      c.h = std::hypot(F.e1.u, F.e1.v);
      break;
    }
  return c;
}

Vec2 unit_axis(Vec2 d) {  // the axis direction nearest d
  if (std::fabs(d.u) >= std::fabs(d.v)) return {d.u > 0 ? 1.0 : -1.0, 0};
  return {0, d.v > 0 ? 1.0 : -1.0};
}

// the line from the cone into cube face j (0, 1, 2 counter-clockwise from s0), m and n steps
TracedLine line_into(const CubeCorner& c, int j, int m, int n) {
  const double axis = c.s0 + j * M_PI / 2;
  for (const FanFace& G : c.fan) {
    const double len = std::hypot(G.e1.u, G.e1.v);
    const Vec2 x{G.e1.u / len, G.e1.v / len};
    const double th = axis - G.chart0;
    const Vec2 a = unit_axis({std::cos(th) * x.u - std::sin(th) * x.v, std::sin(th) * x.u + std::cos(th) * x.v});
    const Vec2 b = rotate(a, 1);
    const double h = c.h;
    const Vec2 D = h * (static_cast<double>(m) * a + static_cast<double>(n) * b);
    if (!(cross(G.e1, D) >= 0 && dot(G.e1, D) > 0 && cross(D, G.e2) > 0)) continue;  // (n = 0: along e1)
    // the grid vertex there: nearest to where the flat cube face puts it
    const double den = cross(G.e1, G.e2), al = cross(D, G.e2) / den, be = cross(G.e1, D) / den;
    const Vec3 X = c.M.mesh.positions[c.v] + al * G.E1 + be * G.E2;
    int w = -1;
    double best = 1e300;
    for (int u = 0; u < c.M.num_vertices(); ++u) {
      const double dd = norm(c.M.mesh.positions[u] - X);
      if (dd < best) best = dd, w = u;
    }
    LineStart s;
    s.vertex = c.v;
    s.halfedge = 3 * G.face + G.corner;
    s.direction = D;
    s.target = w;
    return trace_line(c.M, s, "test line");
  }
  ADD_FAILURE() << "no fan face holds the direction";
  return {};
}

// An end drawn far off its iso-line (a chord route's first chord to a grid point): the chart wedges
// as drawn leave the corner as wide as it was, the wedges between the iso-lines split it evenly.
TEST(EmbedCornerBend, AWideCornerOfEndsDrawnOffTheirIsoLinesIsSplitByTheIsoLines) {
  const CubeCorner c = cube_corner();
  ASSERT_GE(c.v, 0);
  std::vector<TracedLine> lines = {line_into(c, 0, 15, 2), line_into(c, 1, 3, 14), line_into(c, 2, 15, 2)};
  const double off[3] = {std::atan2(2.0, 15.0), std::atan2(14.0, 3.0), std::atan2(2.0, 15.0)};
  std::vector<ConeEnd> ends;
  for (int i = 0; i < 3; ++i) ends.push_back({i, true, -off[i]});
  // drawn: wedges of 90 + 77.9 - 7.6 = 160.3, 90 - 77.9 + 7.6 = 19.7 and 90 degrees
  const CornerBend bend = bend_cone_corners(c.M, c.v, lines, ends, 150);
  EXPECT_NEAR(bend.widest_before, 90 + (off[1] - off[0]) / kDeg, 1e-6);
  ASSERT_GT(bend.moved, 0);
  EXPECT_NEAR(bend.widest_after, 90, 1e-6);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(bend.turn[i], ends[i].iso_turn - (ends[0].iso_turn + ends[1].iso_turn + ends[2].iso_turn) / 3, 1e-9) << i;
    ASSERT_FALSE(bend.lines[i].segments.empty()) << i;
    // the same ends: the cone and the line's own target
    EXPECT_EQ(bend.lines[i].points.front().vertex, c.v);
    EXPECT_EQ(bend.lines[i].points.back().vertex, lines[i].points.back().vertex);
  }
  // without the iso-lines (every end on its own): the split as drawn narrows nothing, no bend
  std::vector<ConeEnd> plain;
  for (int i = 0; i < 3; ++i) plain.push_back({i, true, 0});
  const CornerBend none = bend_cone_corners(c.M, c.v, lines, plain, 150);
  EXPECT_EQ(none.moved, 0);
  EXPECT_NEAR(none.widest_after, none.widest_before, 1e-9);
}


// A line along mesh edges all the way (a grid line of an integer-grid map, as the separatrices of
// the shared spherer at alpha 45 run): the bend redraws it inside the disk and keeps the rest of
// it, along its edges, as it was (it used to refuse the whole bend: a run along edges grew to the
// line's end).
TEST(EmbedCornerBend, ALineAlongMeshEdgesIsBentNearTheConeAndKeptBeyond) {
  const CubeCorner c = cube_corner();
  ASSERT_GE(c.v, 0);
  std::vector<TracedLine> lines = {line_into(c, 0, 15, 2), line_into(c, 1, 3, 14), line_into(c, 2, 15, 0)};
  const TracedLine& grid = lines[2];
  ASSERT_FALSE(grid.segments.empty());
  for (const CurveSegment& g : grid.segments) ASSERT_TRUE(g.along_edge);
  const double off[3] = {std::atan2(2.0, 15.0), std::atan2(14.0, 3.0), 0};
  std::vector<ConeEnd> ends;
  for (int i = 0; i < 3; ++i) ends.push_back({i, true, -off[i]});
  // drawn: wedges of 90 + 77.9 - 7.6 = 160.3, 90 - 77.9 = 12.1 and 90 + 7.6 degrees
  const CornerBend bend = bend_cone_corners(c.M, c.v, lines, ends, 150);
  EXPECT_NEAR(bend.widest_before, 90 + (off[1] - off[0]) / kDeg, 1e-6);
  ASSERT_GT(bend.moved, 0);
  EXPECT_NEAR(bend.widest_after, 90, 1e-6);
  const TracedLine& g2 = bend.lines[2];
  ASSERT_FALSE(g2.segments.empty());
  EXPECT_EQ(g2.points.front().vertex, c.v);
  EXPECT_EQ(g2.points.back().vertex, grid.points.back().vertex);
  // beyond the disk: the same edges to the end
  size_t kept = 0;
  while (kept < g2.segments.size() && kept < grid.segments.size() &&
         g2.segments[g2.segments.size() - 1 - kept].along_edge &&
         g2.segments[g2.segments.size() - 1 - kept].face == grid.segments[grid.segments.size() - 1 - kept].face)
    ++kept;
  EXPECT_GE(kept, 4u);
  EXPECT_LT(kept, grid.segments.size());
}

// A line that ends at the cone (its end given, at_start false) is bent as the same line leaving
// the cone would be, and comes back the other way round (bend_cone_corners copies only the lines
// that end at the cone, reversed, and reads the others in place); when nothing is redrawn, no
// line comes back at all.
TEST(EmbedCornerBend, ALineEndingAtTheConeIsBentAsTheSameLineLeavingIt) {
  const CubeCorner c = cube_corner();
  ASSERT_GE(c.v, 0);
  const std::vector<TracedLine> leaving = {line_into(c, 0, 15, 2), line_into(c, 1, 3, 14), line_into(c, 2, 15, 2)};
  const double off[3] = {std::atan2(2.0, 15.0), std::atan2(14.0, 3.0), std::atan2(2.0, 15.0)};
  std::vector<ConeEnd> ends, mixed;
  for (int i = 0; i < 3; ++i) ends.push_back({i, true, -off[i]});
  const CornerBend a = bend_cone_corners(c.M, c.v, leaving, ends, 150);
  ASSERT_GT(a.moved, 0);
  std::vector<TracedLine> lines = leaving;
  lines[1] = reversed(c.M, leaving[1]);
  for (int i = 0; i < 3; ++i) mixed.push_back({i, i != 1, -off[i]});
  const CornerBend b = bend_cone_corners(c.M, c.v, lines, mixed, 150);
  EXPECT_EQ(b.moved, a.moved);
  ASSERT_EQ(b.lines.size(), lines.size());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.turn[i], a.turn[i], 1e-12) << i;
    const TracedLine back = i == 1 ? reversed(c.M, b.lines[i]) : b.lines[i];
    ASSERT_EQ(back.points.size(), a.lines[i].points.size()) << i;
    for (size_t k = 0; k < back.points.size(); ++k) {
      EXPECT_EQ(back.points[k].kind, a.lines[i].points[k].kind) << i << " " << k;
      EXPECT_NEAR(norm(back.points[k].at.x - a.lines[i].points[k].at.x), 0, 1e-12) << i << " " << k;
    }
  }
  EXPECT_EQ(b.lines[1].points.back().vertex, c.v);
  // nothing redrawn: no lines at all
  std::vector<ConeEnd> plain;
  for (int i = 0; i < 3; ++i) plain.push_back({i, true, 0});
  EXPECT_TRUE(bend_cone_corners(c.M, c.v, leaving, plain, 150).lines.empty());
}

}  // namespace
}  // namespace tmq::embed
