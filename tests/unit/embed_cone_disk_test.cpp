#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/gen_models.h"
#include "tools/embed/cone_disk.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/vertex_wedges.h"

namespace tmq::embed {
namespace {

// Straight walks from a cone of tmq-gen cube --n 4 --sub 4 (an integer-grid map: a valence-3 cone,
// flat) along a cube edge and along a diagonal of a cube face: both pass mesh vertices exactly
// (the grid's), where the walk goes on into the face whose corner holds its direction; each ends
// at the chart distance asked, as far from the cone in 3D (the map is a scaled isometry there).
TEST(EmbedConeDisk, AWalkAlongGridLinesPassesMeshVertices) {
  GenerateOptions o;
  o.family = Family::cube;
  o.params.n = 4;
  o.params.sub = 4;
  const SeamlessMesh M = test::generated_mesh(o);
  int v = -1;
  for (int w = 0; w < M.num_vertices() && v < 0; ++w)
    if (M.vertex_kind[w] == VertexKind::cone) v = w;
  ASSERT_GE(v, 0);
  const ConeDisk D(M, v);
  double axis = -1, h = 0, scale = 0;
  for (const FanFace& F : D.fan())
    if (F.e1.u == 0 || F.e1.v == 0) {
      axis = F.chart0, h = std::hypot(F.e1.u, F.e1.v), scale = norm(F.E1) / h;
      break;
    }
  ASSERT_GE(axis, 0);
  for (const double phi : {axis, axis + M_PI / 4, axis + M_PI / 2 + M_PI / 4})
    for (const double r : {2.5 * h, 3 * h, 5.25 * h}) {
      ConeSample s;
      ASSERT_TRUE(D.walk(phi, r, s)) << phi << " " << r;
      EXPECT_NEAR(norm(face_point(M, s.face, s.uv).x - M.mesh.positions[v]), r * scale, 1e-9 * scale) << phi << " " << r;
    }
}

}  // namespace
}  // namespace tmq::embed
