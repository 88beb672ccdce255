// Unit tests of edge points on traced lines (line_tracer.h: an edge point as
// a line's start or end), on exact tmq-gen inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "tests/unit/test_util.h"
#include "tools/embed/line_tracer.h"
#include "tools/gen/generate.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

// A regular interior vertex's face and corner with a positive UV area (the first found).
bool regular_corner(const SeamlessMesh& m, int& f, int& c) {
  for (f = 0; f < m.num_faces(); ++f)
    for (c = 0; c < 3; ++c) {
      const int v = m.mesh.faces[f][c];
      if (m.vertex_kind[v] == VertexKind::regular && !m.conn.vertex_on_boundary[v] && m.conn.twin[3 * f + (c + 1) % 3] >= 0)
        return true;
    }
  return false;
}

TEST(EmbedLineTracer, EndsAtAnEdgePointAndStartsFromOne) {
  const SeamlessMesh m = test::generated_mesh(Family::cube, 2);
  int f = -1, c = -1;
  ASSERT_TRUE(regular_corner(m, f, c));
  // from the vertex to the midpoint of the opposite edge, exactly
  const int h = 3 * f + (c + 1) % 3;
  const Vec2 a = m.uv(h), b = m.uv(3 * f + (c + 2) % 3), mid = 0.5 * (a + b);
  embed::LineStart st;
  st.vertex = m.mesh.faces[f][c];
  st.halfedge = 3 * f + c;
  st.direction = mid - m.uv(3 * f + c);
  st.target_edge = h;
  const embed::TracedLine l = embed::trace_line(m, st, "test line");
  ASSERT_EQ(l.segments.size(), 1u);
  ASSERT_EQ(l.points.size(), 2u);
  EXPECT_EQ(l.points.back().kind, embed::CurvePoint::Kind::edge);
  EXPECT_EQ(m.conn.edge_of[l.points.back().halfedge], m.conn.edge_of[h]);
  EXPECT_DOUBLE_EQ(l.points.back().lambda, l.points.back().halfedge == h ? 0.5 : 0.5);
  EXPECT_FALSE(l.hit_boundary);
  // and from there on into the face across, to its far vertex
  const int g = m.conn.twin[h];
  const Vec2 mid_g = m.transition[h].apply(mid);
  embed::LineStart back;
  back.vertex = -1;
  back.edge = g;
  back.at = mid_g;
  const int far = m.mesh.faces[g / 3][(g % 3 + 2) % 3];
  back.direction = m.uv(3 * (g / 3) + (g % 3 + 2) % 3) - mid_g;
  back.target = far;
  const embed::TracedLine l2 = embed::trace_line(m, back, "test line");
  ASSERT_GE(l2.points.size(), 2u);
  EXPECT_EQ(l2.points.front().kind, embed::CurvePoint::Kind::edge);
  // named by the halfedge of the face a curve arriving there leaves (f's)
  EXPECT_EQ(l2.points.front().halfedge, h);
  EXPECT_DOUBLE_EQ(l2.points.front().lambda, 0.5);
  EXPECT_EQ(l2.points.back().kind, embed::CurvePoint::Kind::vertex);
  EXPECT_EQ(l2.points.back().vertex, far);
  EXPECT_EQ(l2.segments.front().face, g / 3);
  // reversed, it ends at the edge point, named by the halfedge of the face it leaves there
  const embed::TracedLine r = embed::reversed(m, l2);
  EXPECT_EQ(r.points.back().kind, embed::CurvePoint::Kind::edge);
  EXPECT_EQ(r.points.back().halfedge, g);
}

TEST(EmbedLineTracer, RefusesAnEdgePointStartOffItsEdgeOrLeavingTheFace) {
  const SeamlessMesh m = test::generated_mesh(Family::cube, 2);
  int f = -1, c = -1;
  ASSERT_TRUE(regular_corner(m, f, c));
  const int h = 3 * f + (c + 1) % 3;
  const Vec2 a = m.uv(h), b = m.uv(3 * f + (c + 2) % 3), mid = 0.5 * (a + b);
  embed::LineStart st;
  st.vertex = -1;
  st.edge = h;
  st.target = m.mesh.faces[f][c];
  // into the face: fine
  st.at = mid;
  st.direction = m.uv(3 * f + c) - mid;
  EXPECT_NO_THROW(embed::trace_line(m, st, "test line"));
  // off the edge (a vertex of it, or beside it)
  st.at = a;
  st.direction = m.uv(3 * f + c) - a;
  EXPECT_THROW(embed::trace_line(m, st, "test line"), AlgorithmError);
  st.at = mid + 0.25 * (m.uv(3 * f + c) - mid);
  st.direction = m.uv(3 * f + c) - st.at;
  EXPECT_THROW(embed::trace_line(m, st, "test line"), AlgorithmError);
  // out of the face (into the one across)
  st.at = mid;
  st.direction = mid - m.uv(3 * f + c);
  st.target = -1;
  EXPECT_THROW(embed::trace_line(m, st, "test line"), AlgorithmError);
  // an edge-point target the line passes without crossing its edge there
  embed::LineStart v;
  v.vertex = m.mesh.faces[f][c];
  v.halfedge = 3 * f + c;
  v.direction = 0.5 * (mid - m.uv(3 * f + c));
  v.target_edge = h;
  EXPECT_THROW(embed::trace_line(m, v, "test line"), AlgorithmError);
}

}  // namespace
}  // namespace tmq
