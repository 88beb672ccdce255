#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/unit/gen_models.h"
#include "tools/embed/cone_disk.h"
#include "tools/embed/cone_rings.h"
#include "tools/embed/corner_bend.h"
#include "tools/embed/line_tracer.h"

namespace tmq::embed {
namespace {

constexpr double kDeg = M_PI / 180;

SeamlessMesh cube(int n, int sub) {
  GenerateOptions o;
  o.family = Family::cube;
  o.params.n = n;
  o.params.sub = sub;
  return test::generated_mesh(o);
}

int first_cone(const SeamlessMesh& M) {
  for (int w = 0; w < M.num_vertices(); ++w)
    if (M.vertex_kind[w] == VertexKind::cone) return w;
  return -1;
}

// The line from cone v to the mesh vertex at the exact chart offset (a, b) grid units in fan face
// i's chart (an integer-grid map: the axes of every chart are grid lines).
TracedLine line_to(const SeamlessMesh& M, int v, int i, Vec2 D) {
  double t3 = 0, t2 = 0;
  const FanFace G = vertex_fan(M, v, t3, t2)[i];
  const ConeDisk disk(M, v);
  ConeSample s;
  const double phi = G.chart0 + std::atan2(cross(G.e1, D), dot(G.e1, D));
  EXPECT_TRUE(disk.walk(phi, norm(D), s));
  int w = -1;
  for (int k = 0; k < 3; ++k)
    if (norm(M.uv(3 * s.face + k) - s.uv) < 1e-9) w = M.mesh.faces[s.face][k];
  EXPECT_GE(w, 0) << "no vertex at the offset";
  LineStart st;
  st.vertex = v;
  st.halfedge = 3 * G.face + G.corner;
  st.direction = D;
  st.target = w;
  return trace_line(M, st, "test line");
}

// Three lines from the cone of tmq-gen cube --n 2 (a flat valence-3 corner; the next cones two
// grid units away), each into one cube face, one step across its edge for every two along it
// (or two across for one along): the chart wedges between them are 126.9, 33.1 and 90 degrees.
struct Corner {
  std::vector<TracedLine> lines;
  std::vector<ConeEnd> ends;
};
Corner three_lines(const SeamlessMesh& M, int v) {
  double t3 = 0, t2 = 0;
  const std::vector<FanFace> fan = vertex_fan(M, v, t3, t2);
  // the fan faces that begin along a grid axis: one per cube face, counter-clockwise
  std::vector<int> axis;
  for (size_t i = 0; i < fan.size(); ++i)
    if (fan[i].e1.u == 0 || fan[i].e1.v == 0) axis.push_back(static_cast<int>(i));
  EXPECT_EQ(axis.size(), 3u);
  Corner c;
  const int along[3] = {2, 1, 2}, across[3] = {1, 2, 1};
  for (int j = 0; j < 3 && j < static_cast<int>(axis.size()); ++j) {
    const FanFace& F = fan[axis[j]];
    const Vec2 x = (1 / norm(F.e1)) * F.e1, y = rotate(x, 1);
    const Vec2 D = static_cast<double>(along[j]) * x + static_cast<double>(across[j]) * y;
    // the fan face that holds D (counter-clockwise from F)
    int i = axis[j];
    for (size_t k = 0; k < fan.size(); ++k) {
      const int g = (axis[j] + static_cast<int>(k)) % static_cast<int>(fan.size());
      const Vec2 Dg = D;  // (the cube face is flat: one chart for its fan faces)
      if (cross(fan[g].e1, Dg) >= 0 && cross(Dg, fan[g].e2) > 0) {
        i = g;
        break;
      }
    }
    c.lines.push_back(line_to(M, v, i, D));
    c.ends.push_back({j, true, -std::atan2(static_cast<double>(across[j]), static_cast<double>(along[j]))});
  }
  return c;
}

TEST(EmbedConeRings, NoPointsWhereEveryConeHasRoomForItsBend) {
  EXPECT_TRUE(close_cone_ring_points(cube(4, 4)).empty());  // cones 16 edges apart
}

// The cube's corners two grid units apart: no radius between twice the first ring and 0.9 of the
// distance to the next cone, so no bend; with the edges at the cones split at a quarter of that
// distance (cone_rings.h) the bend fits and splits the 126.9-degree corner by the iso-lines.
TEST(EmbedConeRings, TheEdgesAtCloseConesSplitGiveTheirBendRoom) {
  const SeamlessMesh M = cube(2, 1);
  const int v = first_cone(M);
  ASSERT_GE(v, 0);
  const std::vector<FacePoint> ring = close_cone_ring_points(M);
  // every cone, every edge at it: 8 cones of 3 quads (3 axis edges and 3 diagonals or fewer)
  ASSERT_GE(ring.size(), 8u * 4u);
  for (const FacePoint& p : ring) {
    // on an edge at a cone of the face, within a quarter of the 2 units to the next cone
    const auto& F = M.mesh.faces[p.face];
    int at = -1;
    for (int k = 0; k < 3; ++k)
      if (M.vertex_kind[F[k]] == VertexKind::cone) at = k;
    ASSERT_GE(at, 0);
    const Vec2 c = M.uv(3 * p.face + at), e = M.uv(3 * p.face + (at + 1) % 3) - c;
    EXPECT_EQ(cross(e, p.uv - c), 0.0);
    EXPECT_GT(dot(e, p.uv - c), 0.0);
    EXPECT_LE(norm(p.uv - c), kRingShare * 2 + 1e-12);
  }
  const Corner in = three_lines(M, v);
  ASSERT_EQ(in.lines.size(), 3u);
  const CornerBend none = bend_cone_corners(M, v, in.lines, in.ends, 120);
  EXPECT_NEAR(none.widest_before, 90 + (std::atan2(2.0, 1.0) - std::atan2(1.0, 2.0)) / kDeg, 1e-6);
  EXPECT_EQ(none.moved, 0) << "the input's first ring leaves no room (this test would not test the rings)";

  const PointInsertion finer = insert_points(M, TMesh{}, ring);
  const SeamlessMesh& R = finer.finer.mesh;
  ASSERT_EQ(R.vertex_kind[v], VertexKind::cone);
  const Corner out = three_lines(R, v);
  ASSERT_EQ(out.lines.size(), 3u);
  const CornerBend bend = bend_cone_corners(R, v, out.lines, out.ends, 120);
  EXPECT_NEAR(bend.widest_before, none.widest_before, 1e-6);
  ASSERT_GT(bend.moved, 0);
  EXPECT_NEAR(bend.widest_after, 90, 1e-6);
  EXPECT_LT(bend.radius, 0.9 * 2 + 1e-9);
  for (int i = 0; i < 3; ++i) {
    ASSERT_FALSE(bend.lines[i].segments.empty()) << i;
    EXPECT_EQ(bend.lines[i].points.front().vertex, v);
    EXPECT_EQ(bend.lines[i].points.back().vertex, out.lines[i].points.back().vertex);
  }
}

}  // namespace
}  // namespace tmq::embed
