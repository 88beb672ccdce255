// Unit tests of separatrix ends moved off a cone's shared edge of UV length 0 that go back onto
// their old lines right after the strip (strip_rejoin.h), on exact tmq-gen inputs with strips of
// width 0.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "formats/errors.h"
#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tests/unit/gen_models.h"
#include "tests/unit/zero_strip_lines.h"
#include "tools/embed/embed.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/quad_pipeline.h"
#include "tools/embed/strip_separation.h"
#include "tools/embed/zero_uv_edges.h"
#include "tools/gen/generate.h"
#include "tools/quantize/quantize.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq {
namespace {

bool same_segment(const embed::CurveSegment& a, const embed::CurveSegment& b) {
  return a.face == b.face && a.along_edge == b.along_edge && a.from_corner == b.from_corner &&
         a.to_corner == b.to_corner && a.p0 == b.p0 && a.p1 == b.p1;
}

// Lines from a cone on a strip of width 0 along its edge of UV length 0 to the vertex w across,
// then through a face of w with an area to the vertex beyond that face's far edge (as in
// EmbedStripSeparation.MovedEndsLeaveTheConeApartAndKeepTheirFarEnds): every moved end leaves the
// old line only up to where the old line leaves its first face at w. From there on it is the old
// line (the same segments, so the same direction at its far end), and the new chords from the
// strip's side to there run through faces at w.
void expect_moves_rejoin(const SeamlessMesh& m, int* moved_cones) {
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (m.vertex_kind[v] != VertexKind::cone || !embed::has_zero_uv_edge(m, v)) continue;
    const std::vector<int> cluster = embed::zero_uv_cluster(m, v);
    if (cluster.size() != 2) continue;
    const int w = cluster[1];
    std::vector<embed::TracedLine> lines = test::lines_through_strip(m, v, w, 3);
    if (lines.size() < 2) continue;
    const std::vector<char> movable(lines.size(), 1);
    const std::vector<embed::SharedEdgeMove> moves = embed::separate_shared_zero_edges(m, v, lines, movable, "test line");
    if (moves.empty()) continue;
    ++*moved_cones;
    for (const embed::SharedEdgeMove& x : moves) {
      SCOPED_TRACE("cone vertex " + std::to_string(v) + ", line " + std::to_string(x.line));
      const embed::TracedLine& old = lines[x.line];
      const embed::TracedLine& l = x.moved;
      ASSERT_TRUE(x.at_start);
      // the old line from its point 2 (where it leaves its first face at w) on, unchanged
      const size_t tail = old.segments.size() - 2;
      ASSERT_GT(l.segments.size(), tail + 1);
      const size_t k0 = l.segments.size() - tail;
      for (size_t i = 0; i < tail; ++i) EXPECT_TRUE(same_segment(l.segments[k0 + i], old.segments[2 + i])) << i;
      EXPECT_EQ(l.points[k0].kind, old.points[2].kind);
      EXPECT_EQ(l.points[k0].halfedge, old.points[2].halfedge);
      EXPECT_EQ(l.points.back().vertex, old.points.back().vertex);
      // the chord into that point runs through a face at w (with an area in the charts)
      const embed::CurveSegment& g = l.segments[k0 - 1];
      EXPECT_FALSE(g.along_edge);
      EXPECT_GE(corner_of(m.mesh, g.face, w), 0);
      EXPECT_NE(cross(m.uv(3 * g.face + 1) - m.uv(3 * g.face), m.uv(3 * g.face + 2) - m.uv(3 * g.face)), 0);
      // and the line no longer passes w
      for (size_t j = 1; j + 1 < l.points.size(); ++j)
        if (l.points[j].kind == embed::CurvePoint::Kind::vertex) {
          EXPECT_NE(l.points[j].vertex, w);
        }
    }
  }
}

TEST(EmbedStripRejoin, MovedEndsGoBackOntoTheOldLineAfterTheirFirstFaceAtTheVertexAcross) {
  int moved_cones = 0;
  expect_moves_rejoin(test::generated_mesh(Family::icosa, 2, 3, 2), &moved_cones);
  GenerateOptions o;
  o.family = Family::icosa;
  o.params.n = 2;
  o.widths = WidthMode::random;
  o.zero_strips = 2;
  o.seed = 5;
  expect_moves_rejoin(test::generated_mesh(o), &moved_cones);
  EXPECT_GT(moved_cones, 1);
}

// tmq-gen icosa --widths random --zero-strips 2 --seed 5, the ILP's first solution at alpha 35 and
// 45: two separatrices into cone vertex 49 (one quad off a strip of width 0) start at cones on the
// strip and share their edge of UV length 0 there with another separatrix. Moved apart, each ran
// straight from the strip's side to cone 49, 10-11 degrees off its old direction there, and a patch
// corner at 49 widened from 163.5 to 185.1 degrees on the surface ("no convex quad fits there": 6
// and 4 embedding rows). Going back onto their old lines right after the strip, they arrive at 49
// as before: the layout embeds with every corner convex.
TEST(EmbedStripRejoin, AConeOneQuadOffAZeroStripKeepsItsCornersWhenTheEndsAtTheStripMove) {
  GenerateOptions o;
  o.family = Family::icosa;
  o.params.n = 2;
  o.widths = WidthMode::random;
  o.zero_strips = 2;
  o.seed = 5;
  const SeamlessMesh m = test::generated_mesh(o);
  for (double alpha : {35.0, 45.0}) {
    SCOPED_TRACE(alpha);
    trace::TraceOptions to;
    to.alpha = alpha;
    TMesh t = trace::build_tmesh(m, to);
    QuantizeOptions qo;
    qo.max_rounds = 0;
    ASSERT_TRUE(run_quantize(t, "test", qo).report.ok());
    embed::EmbedOptions eo;
    eo.split_corners = true;
    embed::EmbedStats stats;
    embed::EmbedResult r;
    try {
      r = embed::embed_layout(t, m, eo, &stats);
    } catch (const std::exception& x) {
      FAIL() << x.what();
    }
    EXPECT_EQ(r.layout.patches.size(), 50u);
    EXPECT_LE(r.layout.d_max(), alpha);
    embed::QuadStats qs;
    embed::make_quad_mesh(m, r, {}, &qs);
    EXPECT_GT(qs.msj_min, 0);
    std::ostringstream a, b;
    write_layout(a, r.layout);
    write_layout(b, embed::embed_layout(t, m, eo).layout);
    EXPECT_EQ(a.str(), b.str());
  }
}

}  // namespace
}  // namespace tmq
