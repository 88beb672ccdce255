// Unit tests of tmq-embed's finer mesh (subdivide): the input cut 1-to-4 with
// the same parametrization, the quantized T-mesh carried onto it, and the
// layout carried back; on a traced tmq-gen model (icosa: cones of valence 3
// and 5) quantized by q = round(length).
#include <gtest/gtest.h>

#include <cmath>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/embed.h"
#include "tools/embed/subdivide.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

using Model = test::TracedModel;
Model icosa() { return test::traced_icosa(); }

TEST(EmbedSubdivide, TheSameParametrizationOnFourTimesTheFaces) {
  const Model md = icosa();
  const SeamlessMesh& M = md.mesh;
  const embed::Subdivision s = embed::subdivide(M, md.t);
  ASSERT_EQ(s.mesh.num_faces(), 4 * M.num_faces());
  ASSERT_EQ(s.mesh.num_vertices(), M.num_vertices() + M.conn.num_edges());
  for (int v = 0; v < s.mesh.num_vertices(); ++v) {
    const VertexKind k = s.mesh.vertex_kind[v];
    if (v < M.num_vertices()) {
      EXPECT_EQ(k, M.vertex_kind[v]) << "vertex " << v;
      EXPECT_EQ(s.mesh.vertex_valence[v], M.vertex_valence[v]) << "vertex " << v;
    } else {
      EXPECT_NE(k, VertexKind::cone) << "midpoint vertex " << v;
    }
  }
  // every finer corner: its 3D point and chart position are the parent's barycentric mix
  for (int f = 0; f < s.mesh.num_faces(); ++f) {
    const int p = s.parent[f];
    EXPECT_EQ(p, f / 4);
    for (int k = 0; k < 3; ++k) {
      const auto& b = s.corner_bary[f][k];
      Vec3 x{0, 0, 0};
      Vec2 u{0, 0};
      for (int j = 0; j < 3; ++j) {
        x = x + b[j] * M.mesh.positions[M.mesh.faces[p][j]];
        u = u + b[j] * M.uv(3 * p + j);
      }
      EXPECT_LT(norm(x - s.mesh.mesh.positions[s.mesh.mesh.faces[f][k]]), 1e-12);
      EXPECT_EQ(u, s.mesh.uv(3 * f + k));  // exact: midpoints of dyadic UVs
      SurfacePoint q;
      q.face = f;
      q.bary = {0, 0, 0};
      q.bary[k] = 1;
      q.x = s.mesh.mesh.positions[s.mesh.mesh.faces[f][k]];
      const SurfacePoint back = embed::to_input(s, q);
      EXPECT_EQ(back.face, p);
      for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(back.bary[j], b[j]);
    }
  }
  // the T-mesh's start faces hold its nodes' vertices
  for (const TArc& a : s.tmesh.arcs) {
    const int v = s.tmesh.nodes[a.from].vertex;
    if (v >= 0) {
      EXPECT_GE(corner_of(s.mesh.mesh, a.face, v), 0);
    }
  }
}

TEST(EmbedSubdivide, TheLayoutOnTheFinerMeshIsTheSameLayoutBackOnTheInput) {
  const Model md = icosa();
  const embed::EmbedResult coarse = embed::embed_layout(md.t, md.mesh, {});
  const embed::Subdivision s = embed::subdivide(md.mesh, md.t);
  embed::EmbedResult fine = embed::embed_layout(s.tmesh, s.mesh, {});
  embed::layout_to_input(s, fine.layout);
  const Layout& A = coarse.layout;
  const Layout& B = fine.layout;
  test::expect_same_layout_on_input(A, B, md.mesh);
  ASSERT_EQ(A.nodes.size(), B.nodes.size());
  for (size_t n = 0; n < A.nodes.size(); ++n) {
    EXPECT_LT(norm(A.nodes[n].at.x - B.nodes[n].at.x), 1e-9) << "node " << n;
  }
  check_layout(B);
}

}  // namespace
}  // namespace tmq
