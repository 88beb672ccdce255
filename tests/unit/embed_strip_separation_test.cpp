// Unit tests of separatrix ends moved off a cone's shared edge of UV length 0
// (strip_separation.h), on exact tmq-gen inputs with strips of width 0.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "formats/errors.h"
#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tests/unit/test_util.h"
#include "tools/embed/embed.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/quad_pipeline.h"
#include "tools/embed/strip_separation.h"
#include "tools/embed/zero_uv_edges.h"
#include "tools/gen/generate.h"
#include "tests/unit/gen_models.h"
#include "tests/unit/zero_strip_lines.h"
#include "tools/quantize/quantize.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq {
namespace {

// tmq-gen icosa --zero-strips 3 --seed 2 quantized by the ILP at alpha 35 (and 45): at the cones on
// the strips, the three separatrices of a valence-3 cone all leave it into the corners of the
// vertex across the strip, along the one edge of UV length 0 between them ("run along the same
// mesh edge" before); moved apart, the layout embeds, every patch corner convex on the surface.
TEST(EmbedStripSeparation, SharedEdgesOfUvLengthZeroAtConesAreSeparated) {
  const SeamlessMesh m = test::generated_mesh(Family::icosa, 2, 3, 2);
  for (double alpha : {35.0, 45.0}) {
    SCOPED_TRACE(alpha);
    trace::TraceOptions to;
    to.alpha = alpha;
    TMesh t = trace::build_tmesh(m, to);
    QuantizeOptions qo;
    qo.max_rounds = 0;
    ASSERT_TRUE(run_quantize(t, "test", qo).report.ok());
    // (the straight embedding, without the corner split and these moves, refuses it)
    EXPECT_THROW(embed::embed_layout(t, m, {}), AlgorithmError);
    embed::EmbedOptions eo;
    eo.split_corners = true;
    embed::EmbedStats stats;
    embed::EmbedResult r;
    try {
      r = embed::embed_layout(t, m, eo, &stats);
    } catch (const std::exception& x) {
      FAIL() << x.what();
    }
    EXPECT_GT(stats.split_ends, 0);
    EXPECT_LE(r.layout.d_max(), alpha);
    embed::QuadStats qs;
    embed::make_quad_mesh(m, r, {}, &qs);
    EXPECT_GT(qs.msj_min, 0);
    // the same bytes again (determinism)
    std::ostringstream a, b;
    write_layout(a, r.layout);
    write_layout(b, embed::embed_layout(t, m, eo).layout);
    EXPECT_EQ(a.str(), b.str());
  }
}

// The moves themselves, on the lines of that embedding: none but at cones on strips of width 0,
// every moved end leaves its cone by another mesh edge or face than the shared edge, and no two
// lines then share an edge there.
TEST(EmbedStripSeparation, MovedEndsLeaveTheConeApartAndKeepTheirFarEnds) {
  const SeamlessMesh plain = test::generated_mesh(Family::icosa, 2);
  std::vector<embed::TracedLine> none;
  for (int v = 0; v < plain.num_vertices(); ++v)
    EXPECT_TRUE(embed::separate_shared_zero_edges(plain, v, none, {}, "test line").empty());
  const SeamlessMesh m = test::generated_mesh(Family::icosa, 2, 3, 2);
  // a cone on a strip, and lines from it through the vertices across: each from the cone along its
  // edge of UV length 0 to w, then straight to a vertex two faces on
  int moved_cones = 0;
  for (int v = 0; v < m.num_vertices() && moved_cones < 3; ++v) {
    if (m.vertex_kind[v] != VertexKind::cone || !embed::has_zero_uv_edge(m, v)) continue;
    const std::vector<int> cluster = embed::zero_uv_cluster(m, v);
    if (cluster.size() != 2) continue;
    const int w = cluster[1];
    // two lines from v through two corners of w (directions into the faces of w with an area)
    std::vector<embed::TracedLine> lines = test::lines_through_strip(m, v, w, 2);
    if (lines.size() < 2) continue;
    const std::vector<char> movable(lines.size(), 1);
    const std::vector<embed::SharedEdgeMove> moves = embed::separate_shared_zero_edges(m, v, lines, movable, "test line");
    if (moves.empty()) continue;
    ++moved_cones;
    std::vector<embed::TracedLine> now = lines;
    for (const embed::SharedEdgeMove& x : moves) {
      EXPECT_TRUE(x.at_start);
      const embed::TracedLine& l = x.moved;
      EXPECT_EQ(l.points.front().vertex, v);
      // off the edge of UV length 0: the first segment is a chord or along an edge with a UV length
      const embed::CurveSegment& g = l.segments.front();
      if (g.along_edge) {
        EXPECT_FALSE(m.uv(3 * g.face + g.from_corner) == m.uv(3 * g.face + g.to_corner));
      }
      // the same far end
      EXPECT_EQ(l.points.back().vertex, lines[x.line].points.back().vertex);
      now[x.line] = l;
    }
    // no edge shared any more
    std::set<int> along;
    bool shared = false;
    for (const embed::TracedLine& l : now)
      for (const embed::CurveSegment& g : l.segments)
        if (g.along_edge) {
          const int h = g.to_corner == (g.from_corner + 1) % 3 ? 3 * g.face + g.from_corner : 3 * g.face + g.to_corner;
          shared = shared || !along.insert(m.conn.edge_of[h]).second;
        }
    EXPECT_FALSE(shared);
  }
  EXPECT_GT(moved_cones, 0);
}

}  // namespace
}  // namespace tmq
