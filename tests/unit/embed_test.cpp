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
#include "tools/embed/mesh_split.h"
#include "tools/embed/patch_param.h"
#include "tools/embed/outputs.h"
#include "tools/embed/patch_frames.h"
#include "tools/embed/quad_pipeline.h"
#include "tools/embed/zero_uv_edges.h"
#include "tools/embed/embed_run.h"
#include "tools/embed/strip_corners.h"
#include "tools/gen/generate.h"
#include "tests/unit/gen_models.h"
#include "tools/trace/motorcycle_graph.h"
#include "tests/unit/test_util.h"

namespace tmq {
namespace {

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
  SeamlessMesh m = test::generated_mesh(Family::cube, 2);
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
  SeamlessMesh m = test::generated_mesh(Family::cube, 2);
  TMesh t = quantize_by_length(trace(m, 15));
  for (TArc& a : t.arcs)
    if (a.q > 0) { a.q += 1; break; }
  const Error e = test::catch_error([&] { embed::build_patch_frames(t); });
  EXPECT_EQ(e.code(), ExitCode::algorithm) << e.what();
  EXPECT_NE(std::string(e.what()).find("inconsistent quantization"), std::string::npos) << e.what();
}

// Every arc quantized to 0: the singular nodes of `family` collapse onto one
// point, which the coarse quad mesh refuses ("coincide").
void expect_every_arc_zero_refused(Family family, int sub) {
  SeamlessMesh m = test::generated_mesh(family, sub);
  TMesh t = trace(m, 15);
  for (TArc& a : t.arcs) a.q = 0;
  embed::PatchFrames f = embed::build_patch_frames(t);
  const Error e = test::catch_error([&] { embed::build_coarse_quad_mesh(t, f); });
  EXPECT_EQ(e.code(), ExitCode::algorithm) << e.what();
  EXPECT_NE(std::string(e.what()).find("coincide"), std::string::npos) << e.what();
}

TEST(EmbedCoarseQuadMesh, RefusesMergedSingularities) { expect_every_arc_zero_refused(Family::cube, 2); }

TEST(EmbedCoarseQuadMesh, ValenceOneConeCellHasTwoCornersIdentified) {
  // tmq-gen fold: cones of valence 1, 2, 1. The one cell at a valence-1 cone has its two
  // edges there glued to each other, so the far ends of those edges (its corners 1 and 3
  // when corner 0 is at the cone) are one vertex: a cell complex, not a simplicial one.
  SeamlessMesh m = test::generated_mesh(Family::fold, 1);
  TMesh t = quantize_by_length(trace(m, 15));
  embed::PatchFrames f = embed::build_patch_frames(t);
  embed::CoarseQuadMesh cq = embed::build_coarse_quad_mesh(t, f);
  int valence1 = 0, identified = 0;
  for (int v = 0; v < cq.num_vertices; ++v) {
    if (cq.vertex_singular[v] < 0 || cq.valence[v] != 1) continue;
    ++valence1;
    const int h = cq.vertex_halfedge[v];
    const embed::CoarseQuadMesh::Cell& c = cq.cells[h / 4];
    const int k = h % 4;
    EXPECT_EQ(cq.twin[h], embed::CoarseQuadMesh::prev(h));  // its two edges at the cone are one edge
    identified += c.v[(k + 1) % 4] == c.v[(k + 3) % 4];
    EXPECT_NE(c.v[k], c.v[(k + 2) % 4]);
  }
  EXPECT_EQ(valence1, 2);
  EXPECT_EQ(identified, 2);
  for (int h = 0; h < 4 * cq.num_cells(); ++h) {
    ASSERT_GE(cq.twin[h], 0);
    EXPECT_EQ(cq.twin[cq.twin[h]], h);
    EXPECT_EQ(cq.from(h), cq.to(cq.twin[h]));
  }
  // the base complex: two patches (the two folded squares), each touching itself at one vertex
  embed::BaseComplex bc = embed::build_base_complex(cq);
  EXPECT_EQ(bc.patches.size(), 2u);
}

TEST(EmbedPatchParam, APatchTouchingItselfIsCutAlongItsArcs) {
  // The fold's two patches each have two corners at one node and an arc with the patch on
  // both sides (the separatrix of the valence-1 cone): the map onto the rectangle gives that
  // node one local vertex per corner and the arc's vertices one per side, so it is injective.
  SeamlessMesh m = test::generated_mesh(Family::fold, 1);
  TMesh t = quantize_by_length(trace(m, 15));
  embed::EmbedResult r = embed::embed_layout(t, m, {});
  ASSERT_EQ(r.layout.patches.size(), 2u);
  embed::SplitMesh split = embed::split_mesh(m, r.layout, r.arc_curves);
  embed::SplitCharts charts = embed::split_charts(m, split);
  for (int p = 0; p < 2; ++p) {
    SCOPED_TRACE("patch " + std::to_string(p));
    const LayoutPatch& P = r.layout.patches[p];
    std::set<int> corner_nodes(P.corners.begin(), P.corners.end());
    EXPECT_EQ(corner_nodes.size(), 3u);  // four corners, two of them one node
    embed::PatchParam pp = embed::parametrize_patch(split, charts, r.layout, p);
    EXPECT_EQ(pp.flipped, 0);
    std::set<int> locals(pp.corner_local.begin(), pp.corner_local.end());
    EXPECT_EQ(locals.size(), 4u);  // ... but four local vertices
    const double W = static_cast<double>(P.width), H = static_cast<double>(P.height);
    const Vec2 corner[4] = {{0, 0}, {W, 0}, {W, H}, {0, H}};
    for (int c = 0; c < 4; ++c) {
      ASSERT_GE(pp.corner_local[c], 0);
      EXPECT_EQ(pp.uv[pp.corner_local[c]], corner[c]);
    }
    double area = 0;
    for (const auto& tri : pp.tris) area += 0.5 * cross(pp.uv[tri[1]] - pp.uv[tri[0]], pp.uv[tri[2]] - pp.uv[tri[0]]);
    EXPECT_NEAR(area, W * H, 1e-9 * W * H);  // the triangles tile the rectangle once
  }
  // the quad mesh: the grid cell at a valence-1 cone would have its two edges there on one arc
  // (scaled Jacobian 0 whatever the map); a fold block replaces it (embed_fold_block_test.cpp)
  embed::QuadStats st;
  const embed::QuadOutputs q = embed::make_quad_mesh(m, r, {}, &st);
  EXPECT_EQ(st.fold_blocks, 2);
  EXPECT_GT(st.msj_min, 0);
}

TEST(EmbedCoarseQuadMesh, FoldWithEveryArcZeroIsStillRefused) {
  // Identified corners are allowed, merged cones are not: all arcs at 0 merge the fold's cones.
  expect_every_arc_zero_refused(Family::fold, 1);
}

TEST(EmbedLayout, CubeIsSixFacesWithStraightEdges) {
  SeamlessMesh m = test::generated_mesh(Family::cube, 2);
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
    SeamlessMesh m = test::generated_mesh(c.f, c.n);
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

TEST(EmbedZeroUvEdges, ClusterAtAConeOnAStripOfWidthZero) {
  // cube --zero-strips 2: a strip of width 0 runs past a cone, whose UV point is then shared
  // by the vertices across the strip (joined to it by edges of UV length 0)
  SeamlessMesh m = test::generated_mesh(Family::cube, 2, 2);
  int tested = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (m.vertex_kind[v] != VertexKind::cone || !embed::has_zero_uv_edge(m, v)) continue;
    const std::vector<int> cluster = embed::zero_uv_cluster(m, v);
    ASSERT_GE(cluster.size(), 2u);
    EXPECT_EQ(cluster.front(), v);
    for (int w : cluster) {
      if (w != v) {
        EXPECT_EQ(m.vertex_kind[w], VertexKind::regular) << w;
      }
      std::vector<embed::ZeroEdgeStep> path;
      ASSERT_TRUE(embed::zero_uv_path(m, v, w, &path));
      EXPECT_EQ(path.empty(), w == v);
      int at = v;
      for (const embed::ZeroEdgeStep& z : path) {
        EXPECT_EQ(m.mesh.faces[z.face][z.from_corner], at);
        EXPECT_EQ(z.to_corner, (z.from_corner + 1) % 3);  // the halfedge leaves the step's first vertex
        EXPECT_EQ(m.uv(3 * z.face + z.from_corner), m.uv(3 * z.face + z.to_corner));
        at = m.mesh.faces[z.face][z.to_corner];
      }
      EXPECT_EQ(at, w);
      // a face at w has a corner in v's cluster (w's, or v's own when the face has both)
      const int h = m.conn.vertex_halfedge[w];
      const int k = embed::cluster_corner(m, h / 3, v);
      ASSERT_GE(k, 0);
      EXPECT_NE(std::find(cluster.begin(), cluster.end(), m.mesh.faces[h / 3][k]), cluster.end());
    }
    // a vertex outside the cluster is not reached
    const int far = m.mesh.faces[m.conn.vertex_halfedge[v] / 3][(m.conn.vertex_halfedge[v] % 3 + 1) % 3];
    if (std::find(cluster.begin(), cluster.end(), far) == cluster.end()) {
      EXPECT_FALSE(embed::zero_uv_path(m, v, far, nullptr));
    }
    ++tested;
  }
  EXPECT_GT(tested, 0);
  // without zero strips every cluster is one vertex
  SeamlessMesh plain = test::generated_mesh(Family::cube, 2);
  for (int v = 0; v < plain.num_vertices(); ++v) EXPECT_EQ(embed::zero_uv_cluster(plain, v).size(), 1u);
}

TEST(EmbedLayout, SeparatricesAcrossStripsOfWidthZeroPassAllChecks) {
  // box --zero-strips: separatrices reach the UV point of a strip of width 0 at one vertex and
  // go on from the vertex across the strip (joined by an edge of UV length 0): the line walks
  // along that edge (was "cannot find its way around mesh vertex 8")
  // (--n 2 to 5 put a strip next to the box's cone, where two of its separatrices would walk
  // along one such edge: refused, "run along the same mesh edge")
  for (auto [n, zs] : std::vector<std::pair<int, int>>{{1, 2}, {6, 2}, {6, 5}}) {
    SCOPED_TRACE("box --n " + std::to_string(n) + " zero strips " + std::to_string(zs));
    SeamlessMesh m = test::generated_mesh(Family::box, n, zs);
    for (double alpha : {5.0, 35.0}) try {
      TMesh t = quantize_by_length(trace(m, alpha));
      embed::EmbedResult r = embed::embed_layout(t, m, {});
      EXPECT_EQ(r.layout.patches.size(), 5u);
      EXPECT_EQ(r.layout.d_max(), 0);
      int along_zero = 0;  // arc polyline steps between two points at one UV point (an edge of UV length 0)
      for (const LayoutArc& a : r.layout.arcs)
        for (size_t i = 1; i < a.polyline.size(); ++i) along_zero += norm(a.polyline[i].x - a.polyline[i - 1].x) > 0 &&
                                                                     a.polyline[i].face != a.polyline[i - 1].face;
      EXPECT_GT(along_zero, 0);
      embed::QuadStats qs;
      embed::make_quad_mesh(m, r, {}, &qs);
      EXPECT_GT(qs.quads, 0);
      EXPECT_GT(qs.msj_min, 0);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "alpha " << alpha << ": " << e.what();
    }
  }
}

TEST(EmbedZeroUvEdges, EdgesAlongADirectionAreTheRunRoundTheUvPoint) {
  // cube --zero-strips 2: along a strip of width 0 one direction of the charts is that of several
  // mesh edges round the strip's UV points (its two sides, its diagonals), at several vertices of
  // the cluster; without zero strips it is one edge
  SeamlessMesh m = test::generated_mesh(Family::cube, 2, 2);
  int runs = 0, corners = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const Vec2 d = m.uv(3 * f + (c + 1) % 3) - m.uv(3 * f + c);
      if (d == Vec2{}) continue;
      ++corners;
      const int v = m.mesh.faces[f][c];
      const std::vector<int> cluster = embed::zero_uv_cluster(m, v);
      const std::vector<embed::EdgeAlong> run = embed::edges_along(m, f, c, d);
      ASSERT_FALSE(run.empty());
      EXPECT_EQ(run[0].face, f);
      EXPECT_EQ(run[0].corner, c);
      EXPECT_TRUE(run[0].to_face.is_identity());
      std::set<std::pair<int, int>> seen;
      for (const embed::EdgeAlong& x : run) {
        EXPECT_TRUE(seen.insert({x.face, x.corner}).second) << "twice: face " << x.face;
        // at a vertex of v's cluster, at the same UV point, its first edge along d
        const int w = m.mesh.faces[x.face][x.corner];
        EXPECT_NE(std::find(cluster.begin(), cluster.end(), w), cluster.end()) << w;
        EXPECT_EQ(m.uv(3 * x.face + x.corner), x.to_face.apply(m.uv(3 * f + c)));
        const Vec2 dd = x.to_face.apply_vector(d);
        const Vec2 e1 = m.uv(3 * x.face + (x.corner + 1) % 3) - m.uv(3 * x.face + x.corner);
        EXPECT_EQ(cross(dd, e1), 0);
        EXPECT_GT(dot(dd, e1), 0);
      }
      runs += run.size() > 1;
    }
  EXPECT_GT(corners, 0);
  EXPECT_GT(runs, 0);
  SeamlessMesh plain = test::generated_mesh(Family::cube, 2);
  for (int f = 0; f < plain.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const Vec2 d = plain.uv(3 * f + (c + 1) % 3) - plain.uv(3 * f + c);
      EXPECT_EQ(embed::edges_along(plain, f, c, d).size(), 1u);
    }
}

TEST(EmbedZeroUvEdges, DistanceCountsTheEdgesOfUvLengthZeroWalked) {
  SeamlessMesh m = test::generated_mesh(Family::cube, 2, 2);
  int tested = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int w : embed::zero_uv_cluster(m, v)) {
      std::vector<embed::ZeroEdgeStep> path;
      ASSERT_TRUE(embed::zero_uv_path(m, v, w, &path));
      EXPECT_EQ(embed::zero_uv_distance(m, v, w), static_cast<int>(path.size()));
      tested += w != v;
    }
  EXPECT_GT(tested, 0);
  const int h = m.conn.vertex_halfedge[0];
  const int far = m.mesh.faces[h / 3][(h % 3 + 1) % 3];
  if (m.uv(h) != m.uv(3 * (h / 3) + (h % 3 + 1) % 3)) {
    EXPECT_EQ(embed::zero_uv_distance(m, 0, far), -1);
  }
}

TEST(EmbedLineTracer, LeavesAStripOfWidthZeroByTheEdgeWithFewestEdgesOfUvLengthZero) {
  // From a cone on a strip of width 0 along the first edge of a corner of a vertex w of its
  // cluster (at the cone's UV point): of the mesh edges along that direction round the point (the
  // strip's sides and diagonals), the line takes the one it reaches with the fewest edges of UV
  // length 0 walked (from the cone, and at the target's UV point to the target), never more than
  // the walk to w; it ends at the target, along edges only, and back the same way.
  SeamlessMesh m = test::generated_mesh(Family::cube, 2, 2);
  int tested = 0, from_the_cone = 0;
  auto zero_steps = [&](const embed::TracedLine& l) {
    int n = 0;
    for (const embed::CurveSegment& g : l.segments)
      n += g.along_edge && m.uv(3 * g.face + g.from_corner) == m.uv(3 * g.face + g.to_corner);
    return n;
  };
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (m.vertex_kind[v] != VertexKind::cone || !embed::has_zero_uv_edge(m, v)) continue;
    for (int w : embed::zero_uv_cluster(m, v)) {
      if (w == v) continue;
      const int h = m.conn.vertex_halfedge[w];
      const int f = h / 3, c = h % 3;
      const Vec2 e1 = m.uv(3 * f + (c + 1) % 3) - m.uv(h);
      if (e1 == Vec2{}) continue;
      embed::LineStart st;
      st.vertex = v;
      st.halfedge = h;
      st.direction = e1;
      st.rotate = 1;
      st.target = m.mesh.faces[f][(c + 1) % 3];
      const embed::TracedLine l = embed::trace_line(m, st, "test line");
      EXPECT_EQ(l.points.front().vertex, v);
      EXPECT_EQ(l.points.back().vertex, st.target);
      for (const embed::CurveSegment& g : l.segments) EXPECT_TRUE(g.along_edge);
      // the fewest: over the edges along e1 round the point, zero edges before and (twice) after
      int best = -1;
      for (const embed::EdgeAlong& x : embed::edges_along(m, f, c, e1)) {
        const int a = m.mesh.faces[x.face][x.corner], b = m.mesh.faces[x.face][(x.corner + 1) % 3];
        const int before = embed::zero_uv_distance(m, v, a), after = embed::zero_uv_distance(m, b, st.target);
        if (before < 0 || after < 0) continue;
        if (best < 0 || before + 2 * after < best) best = before + 2 * after;
      }
      EXPECT_GE(best, 0);
      EXPECT_LE(zero_steps(l), embed::zero_uv_distance(m, v, w));
      from_the_cone += m.uv(3 * l.segments.front().face + l.segments.front().from_corner) !=
                       m.uv(3 * l.segments.front().face + l.segments.front().to_corner);
      // and back: to the cone as its target from w's neighbour
      embed::LineStart back;
      back.vertex = st.target;
      back.halfedge = 3 * f + (c + 1) % 3;  // its corner in face f
      back.direction = -1.0 * e1;
      back.rotate = 1;
      back.target = v;
      const embed::TracedLine b = embed::trace_line(m, back, "test line back");
      EXPECT_EQ(b.points.back().vertex, v);
      for (const embed::CurveSegment& g : b.segments) EXPECT_TRUE(g.along_edge);
      EXPECT_LE(zero_steps(b), embed::zero_uv_distance(m, v, w));
      ++tested;
    }
  }
  EXPECT_GT(tested, 0);
  EXPECT_GT(from_the_cone, 0);  // the cone has an edge along some of those directions itself
}

TEST(EmbedLineTracer, ReversedIsTheSameCurveTheOtherWay) {
  // lines from the cones of cube --zero-strips 2 along their edges (some across edges of UV
  // length 0, some through faces): reversed, the same points and segments backwards; every
  // point at a face of the segment arriving at it; twice reversed, the line itself
  SeamlessMesh m = test::generated_mesh(Family::cube, 2, 2);
  int tested = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (m.vertex_kind[v] != VertexKind::cone) continue;
    const int h = m.conn.vertex_halfedge[v];
    const Vec2 e1 = m.uv(3 * (h / 3) + (h % 3 + 1) % 3) - m.uv(h), e2 = m.uv(3 * (h / 3) + (h % 3 + 2) % 3) - m.uv(h);
    if (e1 == Vec2{} || e2 == Vec2{}) continue;
    // to the vertex across the quad of the corner's first two edges, through its faces
    const int g = m.conn.twin[3 * (h / 3) + (h % 3 + 1) % 3];
    if (g < 0) continue;
    const int k3 = 3 * (g / 3) + (g % 3 + 2) % 3;  // the far corner of the face across
    embed::LineStart st;
    st.vertex = v;
    st.halfedge = h;
    st.direction = m.transition[g].apply(m.uv(k3)) - m.uv(h);
    st.rotate = 1;
    st.target = m.mesh.faces[g / 3][k3 % 3];
    embed::TracedLine l;
    try {
      l = embed::trace_line(m, st, "test line");
    } catch (const AlgorithmError&) {
      continue;  // that way runs into a cone
    }
    if (l.points.size() < 3) continue;
    const embed::TracedLine r = embed::reversed(m, l);
    ASSERT_EQ(r.points.size(), l.points.size());
    ASSERT_EQ(r.segments.size(), l.segments.size());
    const size_t n = l.points.size();
    for (size_t i = 0; i < n; ++i) {
      const embed::CurvePoint &a = l.points[i], &b = r.points[n - 1 - i];
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_EQ(a.vertex, b.vertex);
      EXPECT_EQ(norm(a.at.x - b.at.x), 0);
      if (a.kind == embed::CurvePoint::Kind::edge && m.conn.twin[a.halfedge] >= 0) {
        EXPECT_EQ(b.halfedge, m.conn.twin[a.halfedge]);
        EXPECT_EQ(b.lambda, 1 - a.lambda);
      }
      if (i > 0) {  // at a face of the segment arriving at it
        const int f = r.segments[i - 1].face;
        EXPECT_EQ(r.points[i].at.face, f) << i;
      }
    }
    for (size_t i = 0; i < l.segments.size(); ++i) {
      const embed::CurveSegment &a = l.segments[i], &b = r.segments[l.segments.size() - 1 - i];
      EXPECT_EQ(a.face, b.face);
      EXPECT_EQ(a.along_edge, b.along_edge);
      EXPECT_EQ(a.p0, b.p1);
      EXPECT_EQ(a.p1, b.p0);
      if (a.along_edge) {
        EXPECT_EQ(a.from_corner, b.to_corner);
        EXPECT_EQ(a.to_corner, b.from_corner);
      }
    }
    const embed::TracedLine rr = embed::reversed(m, r);
    for (size_t i = 0; i < n; ++i) {
      EXPECT_EQ(rr.points[i].vertex, l.points[i].vertex);
      EXPECT_EQ(rr.points[i].halfedge, l.points[i].halfedge);
      EXPECT_EQ(rr.points[i].lambda, l.points[i].lambda);
    }
    ++tested;
  }
  EXPECT_GT(tested, 0);
}

TEST(EmbedStripCorners, WideCornersAtConesOnStripsOfWidthZeroAreSplitAcrossTheStrip) {
  // tmq-gen sphere --zero-strips 3 --seed 2: at a valence-3 cone next to a strip the two ends
  // along the strip took the cone's own edges, leaving a patch corner of 242.6 degrees on the
  // surface (90 in the charts: the strip's faces have no area there) and an inverted quad. The
  // ends move onto the strip's other edges along their directions (strip_corners.h): every quad
  // valid, the same #P.
  GenerateOptions o;
  o.family = Family::sphere;
  o.params.n = 2;
  o.zero_strips = 3;
  o.seed = 2;
  TriMesh tm = generate(o).mesh;
  tm.source = "test";
  SeamlessMesh m = make_seamless_mesh(std::move(tm));
  TMesh t = quantize_by_length(trace(m, 5));
  embed::EmbedOptions opt;
  opt.split_corners = true;
  embed::QuadOptions qo;
  try {
    const embed::EmbedRun r = embed::run_embed(t, m, opt, &qo);
    EXPECT_EQ(r.embedded.layout.patches.size(), 204u);
    EXPECT_GT(r.stats.split_ends, 0);
    EXPECT_GT(r.quad_stats.msj_min, 0);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  // nothing is moved where no corner is that wide
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (m.vertex_kind[v] != VertexKind::cone || !embed::has_zero_uv_edge(m, v)) continue;
    EXPECT_TRUE(embed::split_strip_cone_corners(m, v, {}, 170, "test").empty());
  }
}

TEST(EmbedLayout, ConesNextToStripsOfWidthZeroEmbedWithoutSharingEdges) {
  // tmq-gen {cube, genus2, icosa} --zero-strips 3 --seed 2: a strip of width 0 runs past cones; a separatrix along the strip
  // could leave the cone across it (along an edge of UV length 0) as well as along its near side,
  // and one perpendicular to it has to cross it there: they walked the same edge of UV length 0
  // ("run along the same mesh edge", at every alpha), now the along one leaves by the cone's own
  // edge
  struct Case {
    Family f;
    int n, zero;
    std::uint64_t seed;
    WidthMode widths;
    size_t patches;
  };
  for (const Case& c : {Case{Family::cube, 6, 3, 2, WidthMode::unit, 6}, Case{Family::genus2, 2, 3, 2, WidthMode::unit, 50},
                        Case{Family::icosa, 2, 3, 2, WidthMode::unit, 60}}) {
    SCOPED_TRACE(family_name(c.f));
    GenerateOptions o;
    o.family = c.f;
    o.params.n = c.n;
    o.zero_strips = c.zero;
    o.seed = c.seed;
    o.widths = c.widths;
    TriMesh tm = generate(o).mesh;
    tm.source = "test";
    SeamlessMesh m = make_seamless_mesh(std::move(tm));
    for (double alpha : {5.0, 25.0}) try {
      TMesh t = quantize_by_length(trace(m, alpha));
      embed::EmbedResult r = embed::embed_layout(t, m, {});
      EXPECT_EQ(r.layout.patches.size(), c.patches) << "alpha " << alpha;
      EXPECT_EQ(r.layout.d_max(), 0);
      embed::QuadStats qs;
      embed::make_quad_mesh(m, r, {}, &qs);
      EXPECT_GT(qs.msj_min, 0);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "alpha " << alpha << ": " << e.what();
    }
  }
}

TEST(EmbedLayout, DeviationAboveAlphaIsRefusedNamingTheSeparatrix) {
  // Inflate a zero-width strip of the cube: q = 1 on the length-0 arcs and
  // 0 on their long neighbours separates neighbouring cones diagonally (45 degrees).
  SeamlessMesh m = test::generated_mesh(Family::cube, 2);
  TMesh t = trace(m, 15);
  for (TArc& a : t.arcs) a.q = a.length == 0 ? 1 : 0;
  const Error e = test::catch_error([&] { embed::embed_layout(t, m, {}); });
  EXPECT_EQ(e.code(), ExitCode::algorithm);
  const std::string w = e.what();
  EXPECT_NE(w.find("separatrix"), std::string::npos) << w;
  EXPECT_NE(w.find("more than alpha = 15"), std::string::npos) << w;
}

TEST(EmbedLayout, FileRoundTripAndDeterminism) {
  SeamlessMesh m = test::generated_mesh(Family::disk, 2);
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
  SeamlessMesh m = test::generated_mesh(Family::cube, 2);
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
  SeamlessMesh m = test::generated_mesh(Family::cube, 2);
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
  SeamlessMesh m = test::generated_mesh(Family::cube, 2);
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
