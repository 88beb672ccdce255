// tmq-gen inputs of the unit tests, as seamless meshes (source "test"), the
// traced icosa of the embed tests (tmq-gen icosa --n 3, traced at alpha 15,
// quantized by q = round(arc length): an integer-grid map, a valid, consistent
// quantization), and a check that two layouts are the same layout on one input.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/gen/generate.h"
#include "tools/quantize/quantize.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq::test {

inline SeamlessMesh generated_mesh(const GenerateOptions& o) {
  TriMesh m = generate(o).mesh;
  m.source = "test";
  return make_seamless_mesh(std::move(m));
}

inline SeamlessMesh generated_mesh(Family f, int n, int zero_strips = 0, std::uint64_t seed = 1) {
  GenerateOptions o;
  o.family = f;
  o.params.n = n;
  o.zero_strips = zero_strips;
  o.seed = seed;
  return generated_mesh(o);
}

struct TracedModel {
  SeamlessMesh mesh;
  TMesh t;
};

// m traced at alpha and quantized by q = round(arc length): for an
// integer-grid map a valid, consistent quantization.
inline TMesh igm_quantized(const SeamlessMesh& m, double alpha = 15) {
  trace::TraceOptions to;
  to.alpha = alpha;
  TMesh t = trace::build_tmesh(m, to);
  for (TArc& a : t.arcs) a.q = std::lround(a.length);
  return t;
}

// m traced at alpha and quantized by the ILP alone (no separation rounds); *ok: the solve's report
// is ok.
inline TMesh ilp_quantized(const SeamlessMesh& m, double alpha, bool* ok) {
  trace::TraceOptions to;
  to.alpha = alpha;
  TMesh t = trace::build_tmesh(m, to);
  QuantizeOptions qo;
  qo.max_rounds = 0;
  *ok = run_quantize(t, "test", qo).report.ok();
  return t;
}

inline TracedModel traced_icosa() {
  TracedModel r{generated_mesh(Family::icosa, 3), {}};
  r.t = igm_quantized(r.mesh);
  return r;
}

// B, a layout written back on `mesh` from a finer one, is layout A: the same mesh counts,
// patches, separatrices (with their d) and nodes (with their vertices), every node's point on
// the input face it names.
inline void expect_same_layout_on_input(const Layout& A, const Layout& B, const SeamlessMesh& mesh) {
  EXPECT_EQ(B.mesh_faces, mesh.num_faces());
  EXPECT_EQ(B.mesh_vertices, mesh.num_vertices());
  ASSERT_EQ(A.patches.size(), B.patches.size());
  ASSERT_EQ(A.separatrices.size(), B.separatrices.size());
  for (size_t i = 0; i < A.separatrices.size(); ++i) EXPECT_DOUBLE_EQ(A.separatrices[i].d, B.separatrices[i].d);
  ASSERT_EQ(A.nodes.size(), B.nodes.size());
  for (size_t n = 0; n < A.nodes.size(); ++n) {
    EXPECT_EQ(A.nodes[n].vertex, B.nodes[n].vertex);
    const SurfacePoint& p = B.nodes[n].at;
    Vec3 x{0, 0, 0};
    for (int j = 0; j < 3; ++j) x = x + p.bary[j] * mesh.mesh.positions[mesh.mesh.faces[p.face][j]];
    EXPECT_LT(norm(x - p.x), 1e-9) << "node " << n;
  }
}

}  // namespace tmq::test
