// Unit tests of tmq-embed: coarse quad mesh, base complex, straight separatrices,
// mesh split, patch maps, quad sampling, and the layout file, on exact
// synthetic inputs (tmq-gen) quantized by hand (q = arc length on integer-grid
// maps: a valid, consistent quantization) and by the ILP of tmq-quantize.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "formats/errors.h"
#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/embed.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/outputs.h"
#include "tools/embed/patch_frames.h"
#include "tools/embed/quad_pipeline.h"
#include "tools/gen/generate.h"
#include "tools/trace/motorcycle_graph.h"
#include "tests/unit/test_util.h"

namespace tmq {
namespace {

SeamlessMesh make_input(Family f, int n) {
  GenerateOptions o;
  o.family = f;
  o.params.n = n;
  TriMesh m = generate(o).mesh;
  m.source = "test";
  return make_seamless_mesh(std::move(m));
}

TMesh trace(const SeamlessMesh& m, double alpha) {
  trace::TraceOptions o;
  o.alpha = alpha;
  return trace::build_tmesh(m, o);
}

// q = arc length (integer on integer-grid maps).
TMesh quantize_by_length(TMesh t) {
  for (TArc& a : t.arcs) {
    EXPECT_EQ(a.length, std::floor(a.length));
    a.q = static_cast<long>(a.length);
  }
  return t;
}

std::string layout_text(const Layout& l) {
  std::ostringstream os;
  write_layout(os, l);
  return os.str();
}

TEST(EmbedCoarseQuadMesh, CubeHasCellsOfTheQuantizationAndItsCones) {
  SeamlessMesh m = make_input(Family::cube, 2);
  TMesh t = quantize_by_length(trace(m, 15));
  embed::PatchFrames f = embed::build_patch_frames(t);
  embed::CoarseQuadMesh cq = embed::build_coarse_quad_mesh(t, f);
  EXPECT_EQ(cq.num_cells(), 24);  // 6 faces of 2 x 2
  EXPECT_EQ(cq.num_vertices - std::count(cq.vertex_halfedge.begin(), cq.vertex_halfedge.end(), -1), 26);
  int cones = 0;
  for (int v = 0; v < cq.num_vertices; ++v)
    if (cq.vertex_singular[v] >= 0) {
      ++cones;
      EXPECT_EQ(cq.valence[v], 3);
    } else if (cq.vertex_halfedge[v] >= 0) {
      EXPECT_EQ(cq.valence[v], 4);
    }
  EXPECT_EQ(cones, 8);
  for (int h = 0; h < 4 * cq.num_cells(); ++h) {
    ASSERT_GE(cq.twin[h], 0);  // closed surface
    EXPECT_EQ(cq.twin[cq.twin[h]], h);
    EXPECT_EQ(cq.transition[cq.twin[h]], cq.transition[h].inverse());
  }
  embed::BaseComplex bc = embed::build_base_complex(cq);
  EXPECT_EQ(bc.patches.size(), 6u);
  EXPECT_EQ(bc.separatrices.size(), 12u);
  for (const LayoutPatch& p : bc.patches) EXPECT_EQ(p.width * p.height, 4);
}

TEST(EmbedCoarseQuadMesh, RefusesAnInconsistentQuantization) {
  SeamlessMesh m = make_input(Family::cube, 2);
  TMesh t = quantize_by_length(trace(m, 15));
  for (TArc& a : t.arcs)
    if (a.q > 0) { a.q += 1; break; }
  try {
    embed::build_patch_frames(t);
    FAIL() << "accepted";
  } catch (const AlgorithmError& e) {
    EXPECT_NE(std::string(e.what()).find("inconsistent quantization"), std::string::npos) << e.what();
  }
}

TEST(EmbedCoarseQuadMesh, RefusesMergedSingularities) {
  // Everything quantized to 0 except nothing: all nodes collapse onto one point.
  SeamlessMesh m = make_input(Family::cube, 2);
  TMesh t = trace(m, 15);
  for (TArc& a : t.arcs) a.q = 0;
  embed::PatchFrames f = embed::build_patch_frames(t);
  try {
    embed::build_coarse_quad_mesh(t, f);
    FAIL() << "accepted";
  } catch (const AlgorithmError& e) {
    EXPECT_NE(std::string(e.what()).find("coincide"), std::string::npos) << e.what();
  }
}

TEST(EmbedLayout, CubeIsSixFacesWithStraightEdges) {
  SeamlessMesh m = make_input(Family::cube, 2);
  TMesh t = quantize_by_length(trace(m, 15));
  embed::EmbedStats st;
  embed::EmbedResult r = embed::embed_layout(t, m, {}, &st);
  const Layout& l = r.layout;
  EXPECT_EQ(l.patches.size(), 6u);
  EXPECT_EQ(l.nodes.size(), 8u);
  EXPECT_EQ(l.arcs.size(), 12u);
  EXPECT_EQ(l.d_max(), 0);
  for (const LayoutNode& n : l.nodes) {
    EXPECT_EQ(n.kind, LayoutNodeKind::cone);
    EXPECT_EQ(n.valence, 3);
    EXPECT_GE(n.vertex, 0);
  }
  // every arc is a cube edge: straight in 3D, from corner to corner (length 2 of the +-1 cube)
  for (const LayoutArc& a : l.arcs) {
    ASSERT_GE(a.polyline.size(), 2u);
    const Vec3 d = a.polyline.back().x - a.polyline.front().x;
    EXPECT_DOUBLE_EQ(norm(d), 2.0);
    for (const SurfacePoint& p : a.polyline) {
      const Vec3 e = p.x - a.polyline.front().x;
      EXPECT_NEAR(norm(cross(d, e)), 0, 1e-12);
    }
  }
}

TEST(EmbedLayout, EveryIntegerGridFamilyPassesAllChecks) {
  struct Case {
    Family f;
    int n;
    size_t patches;
  };
  for (const Case& c : std::vector<Case>{{Family::icosa, 1, 60},
                                         {Family::genus2, 1, 50},
                                         {Family::box, 3, 5},
                                         {Family::disk, 2, 3},
                                         {Family::feature, 3, 6},
                                         {Family::sphere, 1, 60}}) {
    SCOPED_TRACE(family_name(c.f));
    SeamlessMesh m = make_input(c.f, c.n);
    for (double alpha : {5.0, 35.0}) try {
      TMesh t = quantize_by_length(trace(m, alpha));
      embed::EmbedResult r = embed::embed_layout(t, m, {});
      EXPECT_EQ(r.layout.patches.size(), c.patches);
      EXPECT_EQ(r.layout.d_max(), 0);
      int singular = 0, cones = 0;
      for (const LayoutNode& n : r.layout.nodes) singular += n.vertex >= 0;
      for (int v = 0; v < m.num_vertices(); ++v)
        cones += m.vertex_kind[v] == VertexKind::cone || m.vertex_kind[v] == VertexKind::boundary_corner;
      EXPECT_EQ(singular, cones);  // every cone / corner is a node, no other irregular node
      embed::QuadStats qs;
      embed::QuadOutputs q = embed::make_quad_mesh(m, r, {}, &qs);
      EXPECT_GT(qs.quads, 0);
      EXPECT_GT(qs.msj_min, 0);
      EXPECT_EQ(qs.flipped_triangles, 0);
      std::set<int> patches(q.split.face_patch.begin(), q.split.face_patch.end());
      EXPECT_EQ(patches.size(), c.patches);
    } catch (const std::exception& e) {
      ADD_FAILURE() << family_name(c.f) << " --n " << c.n << " alpha " << alpha << ": " << e.what();
    }
  }
}

TEST(EmbedLayout, DeviationAboveAlphaIsRefusedNamingTheSeparatrix) {
  // Inflate a zero-width strip of the cube: q = 1 on the length-0 arcs and
  // 0 on their long neighbours separates neighbouring cones diagonally (45 degrees).
  SeamlessMesh m = make_input(Family::cube, 2);
  TMesh t = trace(m, 15);
  for (TArc& a : t.arcs) a.q = a.length == 0 ? 1 : 0;
  const Error e = test::catch_error([&] { embed::embed_layout(t, m, {}); });
  EXPECT_EQ(e.code(), ExitCode::algorithm);
  const std::string w = e.what();
  EXPECT_NE(w.find("separatrix"), std::string::npos) << w;
  EXPECT_NE(w.find("more than alpha = 15"), std::string::npos) << w;
}

TEST(EmbedLayout, FileRoundTripAndDeterminism) {
  SeamlessMesh m = make_input(Family::disk, 2);
  TMesh t = quantize_by_length(trace(m, 15));
  embed::EmbedResult r1 = embed::embed_layout(t, m, {});
  embed::EmbedResult r2 = embed::embed_layout(t, m, {});
  const std::string a = layout_text(r1.layout);
  EXPECT_EQ(a, layout_text(r2.layout));
  Layout back = read_layout(a, "test.layout");
  EXPECT_EQ(layout_text(back), a);
  EXPECT_EQ(back.patches.size(), 3u);
  // corner nodes and boundary T-points
  int corners = 0, tpoints = 0;
  for (const LayoutNode& n : back.nodes) corners += n.kind == LayoutNodeKind::corner, tpoints += n.kind == LayoutNodeKind::boundary;
  EXPECT_EQ(corners, 6);
  EXPECT_GT(tpoints, 0);
}

TEST(EmbedLayout, ReaderNamesTheLine) {
  SeamlessMesh m = make_input(Family::cube, 2);
  TMesh t = quantize_by_length(trace(m, 15));
  std::string s = layout_text(embed::embed_layout(t, m, {}).layout);
  EXPECT_THROW(read_layout("layout 2\n", "x"), ParseError);
  // break an arc's end node: its separatrix no longer chains
  std::string broken = s;
  const size_t at = broken.find("\narcs ");
  const size_t line = broken.find('\n', broken.find('\n', at + 1) + 1) + 1;  // first arc record
  broken.replace(line, broken.find(' ', line) - line, "0");
  broken.replace(broken.find(' ', line) + 1, 1, "5");
  try {
    read_layout(broken, "x.layout");
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "x.layout");
  }
}

// The cone vertex at 3D position x (cube of tmq-gen: exact coordinates).
int vertex_at(const SeamlessMesh& m, Vec3 x) {
  for (int v = 0; v < m.num_vertices(); ++v)
    if (norm(m.mesh.positions[v] - x) < 1e-12) return v;
  return -1;
}

TEST(EmbedLineTracer, RunsAlongEdgesAndThroughVerticesToItsTarget) {
  // Integer-grid cube, 2 x 2 quads per face: from a cone, twice an axis-aligned
  // mesh edge reaches the next cone along mesh edges; twice a quad diagonal
  // reaches the opposite cone of the face through the face's centre vertex.
  SeamlessMesh m = make_input(Family::cube, 2);
  int cone = -1;
  for (int v = 0; v < m.num_vertices() && cone < 0; ++v)
    if (m.vertex_kind[v] == VertexKind::cone) cone = v;
  int tested_axis = 0, tested_diagonal = 0;
  int h = m.conn.vertex_halfedge[cone];
  for (int step = 0; step < 12; ++step, h = m.conn.twin[prev_halfedge(h)]) {
    const int f = h / 3, c = h % 3;
    const Vec2 e = m.uv(3 * f + (c + 1) % 3) - m.uv(h);
    const Vec3 x0 = m.mesh.positions[cone];
    const Vec3 x1 = m.mesh.positions[m.mesh.faces[f][(c + 1) % 3]];
    const bool axis = e.u == 0 || e.v == 0;
    embed::LineStart st;
    st.vertex = cone;
    st.halfedge = h;
    st.direction = 2.0 * e;
    st.rotate = 1;
    st.target = vertex_at(m, x0 + 2.0 * (x1 - x0));
    if (st.target < 0) continue;  // the diagonal on a cube face: the far corner is not at 2x in 3D
    embed::TracedLine L = embed::trace_line(m, st, "test line");
    ASSERT_EQ(L.points.size(), 3u);
    EXPECT_EQ(L.points[0].vertex, cone);
    EXPECT_EQ(L.points[1].kind, embed::CurvePoint::Kind::vertex);
    EXPECT_EQ(L.points[2].vertex, st.target);
    for (const auto& g : L.segments) EXPECT_TRUE(g.along_edge);
    (axis ? tested_axis : tested_diagonal)++;
  }
  EXPECT_GT(tested_axis, 0);
  EXPECT_GT(tested_diagonal, 0);
}

TEST(EmbedLineTracer, RefusesAWrongTarget) {
  SeamlessMesh m = make_input(Family::cube, 2);
  int cone = -1;
  for (int v = 0; v < m.num_vertices() && cone < 0; ++v)
    if (m.vertex_kind[v] == VertexKind::cone) cone = v;
  const int h = m.conn.vertex_halfedge[cone];
  const Vec2 e = m.uv(3 * (h / 3) + (h % 3 + 1) % 3) - m.uv(h);
  embed::LineStart st;
  st.vertex = cone, st.halfedge = h, st.rotate = 1;
  st.direction = 1.5 * e;  // ends inside a face or on an edge, not at a vertex
  st.target = cone;
  EXPECT_THROW(embed::trace_line(m, st, "test line"), AlgorithmError);
  st.direction = 2.0 * e;  // ends at a cone, but not the one asked for
  EXPECT_THROW(embed::trace_line(m, st, "test line"), AlgorithmError);
  st.target = -1;  // no boundary on a closed surface: it runs into a cone
  EXPECT_THROW(embed::trace_line(m, st, "test line"), AlgorithmError);
}

}  // namespace
}  // namespace tmq
