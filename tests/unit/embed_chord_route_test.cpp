// Unit tests of tmq-embed's chord route (chord_route.h) and of the finer mesh
// it embeds on (point_insertion.h): points made vertices with the same
// parametrization, exactly; the route forced on traced tmq-gen models (icosa
// with q = round(length): no bend; cones at alpha 45 quantized by the ILP:
// bends at grid points) gives the straight route's layout back on the input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/chord_route.h"
#include "tools/embed/embed.h"
#include "tools/embed/embed_run.h"
#include "tools/embed/patch_frames.h"
#include "tools/embed/point_insertion.h"
#include "tools/gen/generate.h"
#include "tools/quantize/quantize.h"
#include "tools/trace/motorcycle_graph.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

// every interior halfedge's transition maps both ends of its edge exactly
void expect_exact_transitions(const SeamlessMesh& F) {
  for (int h = 0; h < 3 * F.num_faces(); ++h) {
    const int g = F.conn.twin[h];
    if (g < 0) continue;
    const Vec2 a = F.uv(h), b = F.uv(3 * (h / 3) + (h % 3 + 1) % 3);
    const Vec2 ga = F.uv(3 * (g / 3) + (g % 3 + 1) % 3), gb = F.uv(g);
    EXPECT_EQ(F.transition[h].apply(a), ga) << "halfedge " << h;
    EXPECT_EQ(F.transition[h].apply(b), gb) << "halfedge " << h;
  }
}

TEST(EmbedPointInsertion, APointInsideAFaceAndOneOnAnEdgeBecomeVertices) {
  const test::TracedModel md = test::traced_icosa();
  const SeamlessMesh& M = md.mesh;
  const double g = M.report.grid;
  // inside face 0: its centroid on the grid; on an edge: the midpoint of face 1's first edge
  const Vec2 a = M.uv(0), b = M.uv(1), c = M.uv(2);
  auto snap = [&](Vec2 p) { return Vec2{std::round(p.u / g) * g, std::round(p.v / g) * g}; };
  const embed::FacePoint inside{0, snap(Vec2{(a.u + b.u + c.u) / 3, (a.v + b.v + c.v) / 3})};
  const embed::FacePoint on_edge{1, 0.5 * (M.uv(3) + M.uv(4))};
  const embed::PointInsertion s = embed::insert_points(M, md.t, {inside, on_edge, inside});
  const SeamlessMesh& F = s.finer.mesh;
  EXPECT_EQ(F.num_vertices(), M.num_vertices() + 2);  // the repeated point adds nothing
  EXPECT_EQ(F.num_faces(), M.num_faces() + 2 + 2);    // 1 -> 3, and both faces at the edge 1 -> 2
  for (int v = 0; v < M.num_vertices(); ++v) EXPECT_EQ(F.vertex_kind[v], M.vertex_kind[v]) << "vertex " << v;
  for (int v = M.num_vertices(); v < F.num_vertices(); ++v) EXPECT_EQ(F.vertex_kind[v], VertexKind::regular);
  expect_exact_transitions(F);
  int v0 = -1, f0 = -1, v1 = -1, f1 = -1;
  ASSERT_TRUE(embed::inserted_vertex(s, inside, &v0, &f0));
  ASSERT_TRUE(embed::inserted_vertex(s, on_edge, &v1, &f1));
  EXPECT_GE(v0, M.num_vertices());
  EXPECT_GE(v1, M.num_vertices());
  EXPECT_NE(v0, v1);
  EXPECT_EQ(s.finer.parent[f0], 0);
  EXPECT_EQ(s.finer.parent[f1], 1);
  // every finer corner: its chart position and 3D point are its parent's barycentric mix
  for (int f = 0; f < F.num_faces(); ++f) {
    const int p = s.finer.parent[f];
    for (int k = 0; k < 3; ++k) {
      const auto& w = s.finer.corner_bary[f][k];
      Vec3 x{0, 0, 0};
      Vec2 u{0, 0};
      for (int j = 0; j < 3; ++j) {
        x = x + w[j] * M.mesh.positions[M.mesh.faces[p][j]];
        u = u + w[j] * M.uv(3 * p + j);
      }
      EXPECT_LT(norm(x - F.mesh.positions[F.mesh.faces[f][k]]), 1e-12) << "face " << f;
      EXPECT_LT(norm(u - F.uv(3 * f + k)), 1e-12) << "face " << f;
    }
  }
  // a point outside its face is refused
  EXPECT_THROW(embed::insert_points(M, md.t, {{0, Vec2{1e6, 1e6}}}), AlgorithmError);
}

// A point nearer a vertex than the finer mesh can tell apart is put on it, but never on a cone:
// a separatrix through the point would pass through the cone (the shared MIQ duck after
// tmq-repair at alpha 25 had its chord route fail on such a point 0.9e-6 from a cone, with "the
// developed displacement does not match its target vertex").
TEST(EmbedPointInsertion, APointAHairFromAConeIsRefusedAndOneAHairFromAnotherVertexPutOnIt) {
  const test::TracedModel md = test::traced_icosa();
  const SeamlessMesh& M = md.mesh;
  const double hair = 1e-7 * M.report.uv_extent;  // below kSnap (1e-5) of the extent
  int cone_face = -1, cone_k = -1;
  for (int f = 0; f < M.num_faces() && cone_face < 0; ++f)
    for (int k = 0; k < 3 && cone_face < 0; ++k)
      if (M.vertex_kind[M.mesh.faces[f][k]] == VertexKind::cone) cone_face = f, cone_k = k;
  ASSERT_GE(cone_face, 0);
  // a hair from the cone towards the face's centroid
  const Vec2 c = M.uv(3 * cone_face + cone_k);
  const double g = M.report.grid;
  const Vec2 mean = (1.0 / 3) * (M.uv(3 * cone_face) + M.uv(3 * cone_face + 1) + M.uv(3 * cone_face + 2));
  const Vec2 centroid{std::round(mean.u / g) * g, std::round(mean.v / g) * g};
  const Vec2 near_cone = c + (hair / norm(centroid - c)) * (centroid - c);
  try {
    embed::insert_points(M, md.t, {{cone_face, near_cone}});
    ADD_FAILURE() << "a point a hair from a cone was put on it";
  } catch (const AlgorithmError& e) {
    EXPECT_NE(std::string(e.what()).find("from cone vertex " + std::to_string(M.mesh.faces[cone_face][cone_k])),
              std::string::npos) << e.what();
  }
  // the cone itself is a vertex already: nothing added
  const embed::PointInsertion at = embed::insert_points(M, md.t, {{cone_face, c}});
  EXPECT_EQ(at.finer.mesh.num_vertices(), M.num_vertices());
  // a hair from a point inserted before (a regular vertex of the finer mesh): put on it
  const Vec2 mid = centroid + (hair / norm(c - centroid)) * (c - centroid);
  std::vector<Vec2> placed;
  const embed::PointInsertion s = embed::insert_points(M, md.t, {{cone_face, centroid}, {cone_face, mid}}, &placed);
  EXPECT_EQ(s.finer.mesh.num_vertices(), M.num_vertices() + 1);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_EQ(placed[1], placed[0]);
}

TEST(EmbedChordRoute, ForcedOnTheIcosaItGivesTheStraightRoutesLayoutOnTheInput) {
  const test::TracedModel md = test::traced_icosa();
  const embed::EmbedResult straight = embed::embed_layout(md.t, md.mesh, {});
  embed::EmbedOptions opt;
  opt.chord_route_only = true;
  const embed::EmbedRun run = embed::run_embed(md.t, md.mesh, opt, nullptr);
  EXPECT_TRUE(run.chord_route);
  test::expect_same_layout_on_input(straight.layout, run.embedded.layout, md.mesh);
  check_layout(run.embedded.layout);
  // q = length: every separatrix runs along iso-lines (d = 0), its grid points on one straight
  // line, so none is a waypoint and the route is the straight one
  const embed::QuantizedLayout l = embed::build_quantized_layout(md.t);
  const embed::ChordRoutes chords = embed::chord_routes(md.t, l, md.mesh);
  ASSERT_EQ(chords.ways.size(), l.bc.separatrices.size());
  for (const auto& w : chords.ways) EXPECT_TRUE(w.empty());
  EXPECT_EQ(chords.points, 0);
}

// tmq-gen cones (3-5 cone pairs on a torus) at alpha 45, quantized by the ILP: separatrices
// deviate (d up to 23 degrees), so the route bends at grid points; forced, it gives the straight
// route's layout (the same separatrices and d), with quads, every waypoint a vertex of the finer
// mesh off the input's vertices.
TEST(EmbedChordRoute, ForcedOnTmqGenConesAtAlpha45ItBendsAtGridPointsAndGivesTheSameLayout) {
  const SeamlessMesh M = test::generated_mesh(Family::cones, 3);  // tmq-gen cones: 3 blocks, 6 cone pairs
  bool ok = false;
  TMesh t = test::ilp_quantized(M, 45, &ok);
  ASSERT_TRUE(ok);
  embed::EmbedOptions straight_opt;
  straight_opt.split_corners = true;
  const embed::QuadOptions quads;
  const embed::EmbedRun straight = embed::run_embed(t, M, straight_opt, &quads);
  ASSERT_FALSE(straight.chord_route);
  embed::EmbedOptions opt = straight_opt;
  opt.chord_route_only = true;
  const embed::EmbedRun run = embed::run_embed(t, M, opt, &quads);
  ASSERT_TRUE(run.chord_route);
  EXPECT_GT(run.chord_points, 0);
  const Layout& A = straight.embedded.layout;
  const Layout& B = run.embedded.layout;
  EXPECT_EQ(B.mesh_faces, M.num_faces());
  ASSERT_EQ(A.patches.size(), B.patches.size());
  ASSERT_EQ(A.separatrices.size(), B.separatrices.size());
  double d_max = 0;
  for (size_t i = 0; i < A.separatrices.size(); ++i) {
    EXPECT_DOUBLE_EQ(A.separatrices[i].d, B.separatrices[i].d);
    EXPECT_EQ(A.separatrices[i].arcs, B.separatrices[i].arcs);
    d_max = std::max(d_max, B.separatrices[i].d);
  }
  EXPECT_GT(d_max, 1);
  check_layout(B);
  EXPECT_GT(run.quad_stats.quads, 0);
  const embed::QuantizedLayout l = embed::build_quantized_layout(t);
  const embed::ChordRoutes chords = embed::chord_routes(t, l, M);
  long ways = 0;
  for (const auto& w : chords.ways)
    for (const embed::Waypoint& x : w) {
      ++ways;
      EXPECT_GE(corner_of(chords.finer.finer.mesh.mesh, x.face, x.vertex), 0);
    }
  EXPECT_GT(ways, 0);
  EXPECT_GT(chords.finer.finer.mesh.num_vertices(), M.num_vertices());
}

// tmq-gen belt (feature curves round it) and disk (a boundary) at alpha 5, quantized to twice their
// unit grid (QGP, edge length 0.5): every grid point inside a
// feature or boundary arc is on one of the arc's mesh edges, exactly in its face's chart (or at a
// vertex of it), the same point of the input from the patches on both sides of the arc, and the
// chart of its face maps it to its place on the patch's side: k * l / q along the arc (within the
// sanitization grid).
TEST(EmbedChordRoute, GridPointsOnFeatureAndBoundaryArcsAreOnTheirMeshEdges) {
  for (Family fam : {Family::belt, Family::disk}) {
    GenerateOptions g;
    g.family = fam;
    g.params = size_params(fam, parse_size("small"));  // as tmq-gen makes it
    const SeamlessMesh M = test::generated_mesh(g);
    trace::TraceOptions to;
    to.alpha = 5;
    TMesh t = trace::build_tmesh(M, to);
    QuantizeOptions qo;
    qo.max_rounds = 0;
    qo.ilp.objective = Objective::qgp;  // arcs of length 3 and 6 quantized to 6 and 12: grid points inside them
    qo.ilp.edge_length = 0.5;
    ASSERT_TRUE(run_quantize(t, "test", qo).report.ok());
    const embed::QuantizedLayout l = embed::build_quantized_layout(t);
    const embed::PatchFrames& fr = l.frames;
    const double tol = M.report.grid;  // the rounding onto the sanitization grid: a quarter of it
    long checked = 0;
    for (int P = 0; P < static_cast<int>(t.patches.size()); ++P) {
      const TPatch& patch = t.patches[P];
      for (int s = 0; s < 4; ++s) {
        long qoff = 0;
        double loff = 0;
        for (const HalfArc& ha : patch.sides[s]) {
          const TArc& a = t.arcs[ha.arc];
          const TraceKind kind = t.traces[a.trace].kind;
          for (long k = 1; k < a.q && kind != TraceKind::motorcycle && a.length > 0; ++k) {
            const long o = qoff + k;  // along side s, from its corner
            const long I = s == 0 ? o : s == 1 ? fr.wq[P] : s == 2 ? fr.wq[P] - o : 0;
            const long J = s == 0 ? 0 : s == 1 ? o : s == 2 ? fr.hq[P] : fr.hq[P] - o;
            const embed::GridPoint x = embed::chord_grid_point(t, l, M, P, I, J);
            // on a mesh edge of its face along the arc
            bool on_edge = false;
            for (int c = 0; c < 3; ++c) {
              const int h = 3 * x.at.face + c;
              const Vec2 A = M.uv(h), B = M.uv(3 * x.at.face + (c + 1) % 3);
              const bool arc_edge = kind == TraceKind::boundary ? M.conn.twin[h] < 0 : M.edge_is_feature[M.conn.edge_of[h]] != 0;
              if (arc_edge && orient2d(A, B, x.at.uv) == 0 && dot(x.at.uv - A, x.at.uv - B) <= 0) on_edge = true;
            }
            EXPECT_TRUE(on_edge) << "patch " << P << " side " << s << " arc " << ha.arc << " k " << k;
            // its place on the side, in the patch's chart
            const double along = loff + static_cast<double>(k) * a.length / static_cast<double>(a.q);
            const Vec2 c0 = embed::patch_corner(patch, s), c1 = embed::patch_corner(patch, (s + 1) % 4);
            const Vec2 want = c0 + (along / norm(c1 - c0)) * (c1 - c0);
            EXPECT_LT(norm(x.face_to_patch.apply(x.at.uv) - want), tol) << "patch " << P << " arc " << ha.arc << " k " << k;
            // the same point from the other side (a boundary arc has none)
            const embed::ArcSide other = ha.forward ? fr.right[ha.arc] : fr.left[ha.arc];
            if (kind == TraceKind::feature && other.patch >= 0) {
              const long ko = other.qoffset + a.q - k;
              const int so = other.side;
              const long Io = so == 0 ? ko : so == 1 ? fr.wq[other.patch] : so == 2 ? fr.wq[other.patch] - ko : 0;
              const long Jo = so == 0 ? 0 : so == 1 ? ko : so == 2 ? fr.hq[other.patch] : fr.hq[other.patch] - ko;
              const embed::GridPoint y = embed::chord_grid_point(t, l, M, other.patch, Io, Jo);
              EXPECT_EQ(y.at.face, x.at.face);
              EXPECT_EQ(y.at.uv, x.at.uv);
            }
            ++checked;
          }
          qoff += a.q;
          loff += a.length;
        }
      }
    }
    EXPECT_GT(checked, 0) << "family " << static_cast<int>(fam);
  }
}

// tmq-gen cones --n 17 at alpha 45, quantized by the ILP alone: two consecutive layout nodes of
// separatrix 45 each merge a T-mesh node of one point of the input (coinciding traces). The
// chord route used to pick that point for both, so that the cells between them had no width on
// the surface, and refused ("layout node 2108 and layout node 1313 are one point of the input");
// the choice of the nodes' points (node_points.h) now takes other candidates there: no waypoint
// of any separatrix is on the point of the one before it (chord_routes threw before).
TEST(EmbedChordRoute, ConsecutiveLayoutNodesTakeDifferentPointsWhereTracesCoincide) {
  const SeamlessMesh M = test::generated_mesh(Family::cones, 17);
  bool ok = false;
  TMesh t = test::ilp_quantized(M, 45, &ok);
  ASSERT_TRUE(ok);
  const embed::QuantizedLayout l = embed::build_quantized_layout(t);
  const embed::ChordRoutes routes = embed::chord_routes(t, l, M);
  ASSERT_EQ(routes.ways.size(), l.bc.separatrices.size());
  long waypoints = 0;
  for (size_t s = 0; s < routes.ways.size(); ++s) {
    const auto& w = routes.ways[s];
    for (size_t i = 1; i < w.size(); ++i) EXPECT_FALSE(w[i].dev == w[i - 1].dev) << "separatrix " << s << " waypoint " << i;
    for (size_t i = 0; i < w.size(); ++i) EXPECT_GE(w[i].vertex, 0) << "separatrix " << s << " waypoint " << i;
    waypoints += static_cast<long>(w.size());
  }
  EXPECT_GT(waypoints, 0);
  EXPECT_GT(routes.points, 0);
}

}  // namespace
}  // namespace tmq
