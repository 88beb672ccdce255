// Unit tests of tmq-embed's patch corner angles at a vertex (vertex_wedges):
// hand-made fans whose chart is the plane and whose 3D embedding is a known
// linear map of it, so every angle has a closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "tools/embed/vertex_wedges.h"
#include "tests/unit/test_util.h"

namespace tmq {
namespace {

// Vertex 0 at the origin with a ring of the 8 points (1, 0), (1, 1), (0, 1),
// ..., (1, -1) around the square [-1, 1]^2 (the boundary on iso-lines): all
// of them (closed), or those from (1, 0) to (-1, 0) (open: the origin on the
// boundary). 3D position f(u, v), chart (u, v).
SeamlessMesh fan(bool closed, const std::function<Vec3(double, double)>& f) {
  TriMesh m;
  m.source = "fan";
  std::vector<Vec2> uv{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  if (!closed) uv.resize(6);
  const int ring = static_cast<int>(uv.size()) - 1;
  for (const Vec2& p : uv) m.positions.push_back(f(p.u, p.v));
  for (int i = 0; i + (closed ? 0 : 1) < ring; ++i) {
    const int a = 1 + i, b = 1 + (i + 1) % ring;
    m.faces.push_back({0, a, b});
    for (int v : {0, a, b}) m.uvs.push_back(uv[v]);
  }
  return make_seamless_mesh(std::move(m));
}

// The face of the fan whose corner at the origin holds direction d.
int face_holding(const SeamlessMesh& M, Vec2 d) {
  for (int f = 0; f < M.num_faces(); ++f) {
    const Vec2 a = M.uv(3 * f + 1), b = M.uv(3 * f + 2);
    if (cross(a, d) >= 0 && cross(d, b) >= 0) return f;
  }
  return -1;
}

embed::CurveEnd end(const SeamlessMesh& M, int id, Vec2 d, double turn = 0) {
  return {id, face_holding(M, d), d, turn};
}

Vec3 flat(double u, double v) { return {u, v, 0}; }

TEST(EmbedVertexWedges, AFlatVertexSplitsItsFullAngleBetweenTheCurves) {
  const SeamlessMesh M = fan(true, flat);
  // four curves, none along a mesh edge, given out of order
  const auto w = embed::vertex_wedges(M, 0, {end(M, 2, {-1, 0.2}), end(M, 0, {1, 0.2}), end(M, 3, {-0.2, -1}),
                                             end(M, 1, {-0.2, 1})});
  ASSERT_EQ(w.size(), 4u);
  double total = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(w[i].to, w[(i + 1) % w.size()].from);
    EXPECT_NEAR(w[i].surface, w[i].chart, 1e-9);
    EXPECT_NEAR(w[i].turned_surface, w[i].surface, 1e-9);  // no turns
    total += w[i].surface;
  }
  EXPECT_NEAR(total, 360, 1e-9);
  // from curve 0 (at atan 0.2) to curve 1 (at 90 + atan 0.2): 90 degrees
  for (const auto& x : w)
    if (x.from == 0) {
      EXPECT_EQ(x.to, 1);
      EXPECT_NEAR(x.surface, 90, 1e-9);
    }
}

TEST(EmbedVertexWedges, TheSurfaceAngleFollowsTheTrianglesLinearMaps) {
  // 3D = (3u, v, 0): the chart's right angle between (1, 1) and (-1, 1)
  // becomes the angle between (3, 1) and (-3, 1), 180 - 2 atan(1/3)
  const SeamlessMesh M = fan(true, [](double u, double v) { return Vec3{3 * u, v, 0}; });
  const auto w = embed::vertex_wedges(M, 0, {end(M, 0, {1, 1}), end(M, 1, {-1, 1})});
  ASSERT_EQ(w.size(), 2u);
  const double expect = 180 - 2 * std::atan(1.0 / 3) * 180 / M_PI;
  EXPECT_EQ(w[0].from, 0);
  EXPECT_NEAR(w[0].chart, 90, 1e-9);
  EXPECT_NEAR(w[0].surface, expect, 1e-9);
  EXPECT_NEAR(w[1].chart, 270, 1e-9);
  EXPECT_NEAR(w[1].surface, 360 - expect, 1e-9);
}

TEST(EmbedVertexWedges, TurnedDirectionsGiveTheWedgesBetweenTheIsoLines) {
  // curves deviating by 20 degrees outward from the iso-lines (1, 0) and (0, 1),
  // on a stretched surface 3D = (u, 2v, 0)
  const SeamlessMesh M = fan(true, [](double u, double v) { return Vec3{u, 2 * v, 0}; });
  const double d = 20 * M_PI / 180;
  const auto w = embed::vertex_wedges(
      M, 0, {end(M, 0, {std::cos(-d), std::sin(-d)}, d), end(M, 1, {std::cos(M_PI / 2 + d), std::sin(M_PI / 2 + d)}, -d)});
  ASSERT_EQ(w.size(), 2u);
  // sorted round the vertex from the fan's first face: curve 1 (at 110 degrees), then curve 0 (at 340)
  const auto& w01 = w[1];
  EXPECT_EQ(w01.from, 0);
  EXPECT_EQ(w01.to, 1);
  EXPECT_NEAR(w01.chart, 130, 1e-9);
  EXPECT_NEAR(w01.turned_chart, 90, 1e-9);
  EXPECT_NEAR(w01.turned_surface, 90, 1e-9);  // between (1, 0) and (0, 2)
  // between (cos 20, -2 sin 20) and (-sin 20, 2 cos 20)
  const double a0 = std::atan2(-2 * std::sin(d), std::cos(d)), a1 = std::atan2(2 * std::cos(d), -std::sin(d));
  EXPECT_NEAR(w01.surface, (a1 - a0) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(w[0].chart, 230, 1e-9);
  EXPECT_NEAR(w[0].turned_chart, 270, 1e-9);
  EXPECT_NEAR(w[0].surface + w01.surface, 360, 1e-9);
}

TEST(EmbedVertexWedges, ABoundaryVertexHasWedgesFromAndToTheBoundary) {
  const SeamlessMesh M = fan(false, [](double u, double v) { return Vec3{u, v, u * v}; });
  ASSERT_TRUE(M.conn.vertex_on_boundary[0]);
  // one curve straight up (along the mesh edge to ring vertex 2), one along the boundary edge
  const auto w = embed::vertex_wedges(M, 0, {end(M, 5, {0, 1}), end(M, 6, {1, 0})});
  ASSERT_EQ(w.size(), 2u);  // the empty wedge between the boundary and curve 6 is left out
  EXPECT_EQ(w[0].from, 6);
  EXPECT_EQ(w[0].to, 5);
  EXPECT_EQ(w[1].from, 5);
  EXPECT_EQ(w[1].to, -1);
  EXPECT_NEAR(w[0].chart, 90, 1e-9);
  EXPECT_NEAR(w[1].chart, 90, 1e-9);
  // on the saddle z = uv: the triangles' own 3D angles at the origin, faces 0-1 and 2-3
  auto angle = [&](int f) {
    const Vec3 a = M.mesh.positions[M.mesh.faces[f][1]], b = M.mesh.positions[M.mesh.faces[f][2]];
    return std::atan2(norm(cross(a, b)), dot(a, b)) * 180 / M_PI;
  };
  EXPECT_NEAR(w[0].surface, angle(0) + angle(1), 1e-9);
  EXPECT_NEAR(w[1].surface, angle(2) + angle(3), 1e-9);
  EXPECT_NE(w[0].surface, 90);
}

TEST(EmbedVertexWedges, RefusesAnEndInAFaceAwayFromTheVertex) {
  const SeamlessMesh M = fan(true, flat);
  const std::string what = test::catch_error([&] { embed::vertex_wedges(M, 3, {end(M, 4, {1, 0.2})}); }).what();
  EXPECT_NE(what.find("curve 4 does not leave mesh vertex 3 into a face at it (face 0)"), std::string::npos) << what;
}

}  // namespace
}  // namespace tmq
