// tmq-param: frames, power cross field, cones, cut graph (tools/param/).
#include <gtest/gtest.h>

#include <cmath>

#include "formats/connectivity.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/comb.h"
#include "tools/param/cones.h"
#include "tools/param/cross_field.h"
#include "tools/param/cut_graph.h"
#include "tools/param/features.h"
#include "tools/param/frames.h"
#include "tools/param/iso_lines.h"

namespace tmq {
namespace {

struct FieldRun {
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  std::vector<char> feature;
  FieldConstraints constraints;
  CrossField field;
  ConeSet cones;
};

FieldRun run_field(TriMesh mesh, const FeatureOptions& fo = {}, double curvature_weight = 0) {
  FieldRun r;
  r.mesh = std::move(mesh);
  r.conn = build_connectivity(r.mesh);
  r.frames = compute_face_frames(r.mesh);
  r.feature = detect_feature_edges(r.mesh, r.conn, r.frames, fo);
  r.constraints = alignment_constraints(r.mesh, r.conn, r.frames, r.feature);
  CrossFieldOptions cfo;
  cfo.curvature_weight = curvature_weight;
  r.field = compute_cross_field(r.mesh, r.conn, r.frames, r.constraints, cfo);
  r.cones = compute_cones(r.mesh, r.conn, r.frames, r.field.angle);
  return r;
}

double total_edge_weight(const FieldRun& r) {
  // sum of w_e = 3|e|^2 / (A_f + A_g) over interior edges: the energy scale
  double s = 0;
  for (int h = 0; h < 3 * r.mesh.num_faces(); ++h) {
    const int t = r.conn.twin[h];
    if (t < h) continue;
    const int f = face_of(h);
    const Vec2 d = r.frames.corner_xy[f][(h % 3 + 1) % 3] - r.frames.corner_xy[f][h % 3];
    s += 3 * dot(d, d) / (r.frames.area[f] + r.frames.area[face_of(t)]);
  }
  return s;
}

TEST(ParamFrames, OrthonormalAndTransportMatchesSharedEdge) {
  const TriMesh m = test::subdivided_cube(2);
  const Connectivity c = build_connectivity(m);
  const FaceFrames fr = compute_face_frames(m);
  for (int f = 0; f < m.num_faces(); ++f) {
    EXPECT_NEAR(dot(fr.e1[f], fr.e2[f]), 0, 1e-12);
    EXPECT_NEAR(norm(fr.e2[f]), 1, 1e-12);
    EXPECT_NEAR(dot(fr.normal[f], fr.e1[f]), 0, 1e-12);
  }
  // Transporting the direction of the shared edge gives its direction in the other face.
  for (int h = 0; h < 3 * m.num_faces(); ++h) {
    const int t = c.twin[h];
    const double moved = fr.edge_angle[h] + fr.transport_angle(h, c.twin);
    EXPECT_NEAR(wrap_angle(moved - (fr.edge_angle[t] + M_PI)), 0, 1e-12);
  }
}

TEST(ParamCrossField, SubdividedCubeHasEightValence3ConesAndNearZeroEnergy) {
  for (int n : {1, 3, 6}) {
    const FieldRun r = run_field(test::subdivided_cube(n));
    EXPECT_TRUE(r.field.eigen);
    EXPECT_EQ(r.cones.num_cones, 8) << "n = " << n;
    int valence3 = 0;
    for (int v = 0; v < r.mesh.num_vertices(); ++v) valence3 += r.cones.is_cone[v] && r.cones.valence[v] == 3;
    EXPECT_EQ(valence3, 8);
    // Exactly the cube corners.
    for (int v = 0; v < r.mesh.num_vertices(); ++v) {
      const Vec3 p = r.mesh.positions[v];
      const bool corner = std::fabs(std::fabs(p.x) - 1) < 1e-12 && std::fabs(std::fabs(p.y) - 1) < 1e-12 &&
                          std::fabs(std::fabs(p.z) - 1) < 1e-12;
      EXPECT_EQ(static_cast<bool>(r.cones.is_cone[v]), corner) << "vertex " << v;
    }
    // A wrong transport sign gives an energy of the order of the weights.
    EXPECT_LT(r.field.energy, 1e-8 * total_edge_weight(r)) << "n = " << n;
    EXPECT_EQ(r.cones.index_sum, 4 * 2);
    EXPECT_LT(r.cones.max_index_deviation, 1e-9);
  }
}

TEST(ParamCrossField, CurvatureAlignedTorusHasNoCones) {
  // The smoothest field of a torus of revolution has cone pairs (its parallels
  // curve geodesically); aligned to the principal directions it has none.
  for (auto [n, m] : {std::pair{24, 8}, std::pair{40, 12}}) {
    const FieldRun r = run_field(test::torus(n, m), {}, 1.0);
    EXPECT_FALSE(r.field.eigen);
    EXPECT_EQ(r.cones.num_cones, 0) << n << "x" << m;
    EXPECT_EQ(r.cones.euler_characteristic, 0);
    EXPECT_EQ(r.cones.index_sum, 0);
    // the field follows the parallels / meridians: the direction of the ring
    // edges (i -> i+1) is on a field axis
    double worst = 0;
    for (int f = 0; f < r.mesh.num_faces(); f += 2) {
      const double rel = r.frames.edge_angle[3 * f] - r.field.angle[f];
      worst = std::max(worst, std::fabs(rel - M_PI / 2 * std::round(rel / (M_PI / 2))));
    }
    EXPECT_LT(worst, 0.2) << n << "x" << m;
  }
}

TEST(ParamCrossField, FlatMeshIgnoresTheCurvatureTerm) {
  // No principal directions on a flat disk: the field is the one without the
  // term (the term would otherwise pull every face towards q = 0).
  const FieldRun a = run_field(test::square_disk(8, 0.0), {}, 0.0);
  const FieldRun b = run_field(test::square_disk(8, 0.0), {}, 0.5);
  ASSERT_EQ(a.field.angle.size(), b.field.angle.size());
  for (size_t f = 0; f < a.field.angle.size(); ++f) EXPECT_EQ(a.field.angle[f], b.field.angle[f]) << f;
  // A curved one does feel it.
  const FieldRun c = run_field(test::square_disk(8, 0.3), {}, 0.0);
  const FieldRun d = run_field(test::square_disk(8, 0.3), {}, 0.5);
  double diff = 0;
  for (size_t f = 0; f < c.field.angle.size(); ++f) diff = std::max(diff, std::fabs(c.field.angle[f] - d.field.angle[f]));
  EXPECT_GT(diff, 1e-6);
}

TEST(ParamCrossField, SmoothestTorusFieldSatisfiesPoincareHopf) {
  const FieldRun r = run_field(test::torus(24, 8));
  EXPECT_TRUE(r.field.eigen);
  EXPECT_EQ(r.cones.index_sum, 0);
  int below = 0, above = 0;
  for (int v = 0; v < r.mesh.num_vertices(); ++v) {
    if (!r.cones.is_cone[v]) continue;
    (r.cones.valence[v] < 4 ? below : above) += 1;
  }
  EXPECT_GT(below, 0);
  EXPECT_GT(above, 0);
}

TEST(ParamCrossField, DeterministicAndSeedFree) {
  const FieldRun a = run_field(test::torus(20, 7));
  const FieldRun b = run_field(test::torus(20, 7));
  ASSERT_EQ(a.field.angle.size(), b.field.angle.size());
  for (size_t i = 0; i < a.field.angle.size(); ++i) EXPECT_EQ(a.field.angle[i], b.field.angle[i]);
}

TEST(ParamCrossField, DiskIsBoundaryAlignedWithFourCorners) {
  const FieldRun r = run_field(test::square_disk(10));
  EXPECT_FALSE(r.field.eigen);
  EXPECT_GT(r.constraints.num_fixed, 0);
  EXPECT_EQ(r.cones.num_cones, 0);
  EXPECT_EQ(r.cones.num_boundary_corners, 4);
  for (int v = 0; v < r.mesh.num_vertices(); ++v) {
    if (!r.conn.vertex_on_boundary[v]) continue;
    const Vec3 p = r.mesh.positions[v];
    const bool corner = (p.x == 0 || p.x == 1) && (p.y == 0 || p.y == 1);
    EXPECT_EQ(r.cones.valence[v], corner ? 1 : 2) << "vertex " << v;
  }
  EXPECT_EQ(r.cones.index_sum, 4 * 1);
  // Boundary faces follow their boundary edge.
  for (int h = 0; h < 3 * r.mesh.num_faces(); ++h) {
    if (r.conn.twin[h] >= 0) continue;
    const double rel = r.frames.edge_angle[h] - r.field.angle[face_of(h)];
    EXPECT_NEAR(rel - M_PI / 2 * std::round(rel / (M_PI / 2)), 0, 1e-9);
  }
}

TEST(ParamCrossField, AnnulusPoincareHopf) {
  const FieldRun r = run_field(test::annulus(32, 4));
  EXPECT_EQ(r.cones.euler_characteristic, 0);
  EXPECT_EQ(r.cones.index_sum, 0);
  EXPECT_EQ(r.cones.num_cones, 0);
  EXPECT_EQ(r.cones.num_boundary_corners, 0);
}

TEST(ParamCrossField, FeatureLinesFixTheirFaces) {
  TriMesh m = test::subdivided_cube(3);
  // every cube edge (dihedral 90 degrees) becomes a feature
  FeatureOptions fo;
  fo.feature_angle_deg = 45;
  const FieldRun r = run_field(m, fo);
  int features = 0;
  for (char f : r.feature) features += f;
  EXPECT_EQ(features, 12 * 3);
  EXPECT_FALSE(r.field.eigen);
  EXPECT_EQ(r.cones.num_cones, 8);
}

TEST(ParamIsoLines, CubeFeatureSectorsAreRightAngles) {
  FeatureOptions fo;
  fo.feature_angle_deg = 45;
  const FieldRun r = run_field(test::subdivided_cube(3), fo);
  const std::vector<long> snaps = iso_snaps(r.conn, r.frames, r.field.angle, r.constraints);
  for (int v = 0; v < r.mesh.num_vertices(); ++v) {
    const std::vector<int> s = sector_valences(r.conn, r.frames, r.field.angle, snaps, r.feature, v);
    if (s.empty()) continue;
    if (r.cones.is_cone[v])
      EXPECT_EQ(s, (std::vector<int>{1, 1, 1})) << "corner " << v;
    else
      EXPECT_EQ(s, (std::vector<int>{2, 2})) << "edge vertex " << v;
  }
  const IsoRelaxation rel = relax_iso_edges(r.mesh, r.conn, r.frames, r.field.angle, r.constraints, r.feature);
  EXPECT_TRUE(rel.released.empty());
  EXPECT_EQ(rel.cusps, 0);
}

TEST(ParamIsoLines, NarrowSectorReleasesAFeature) {
  // A flat fan of 8 triangles around the origin, two feature edges 30 degrees
  // apart: the sector between them cannot stay a wedge of two iso-lines.
  TriMesh m;
  m.positions.push_back({0, 0, 0});
  const double a[8] = {0, 30, 80, 130, 180, 230, 280, 320};
  for (double d : a) m.positions.push_back({std::cos(d * M_PI / 180), std::sin(d * M_PI / 180), 0});
  for (int i = 0; i < 8; ++i) m.faces.push_back({0, 1 + i, 1 + (i + 1) % 8});
  m.feature_edges = {{0, 1}, {0, 2}};
  const FieldRun r = run_field(m);
  const IsoRelaxation rel = relax_iso_edges(r.mesh, r.conn, r.frames, r.field.angle, r.constraints, r.feature);
  EXPECT_EQ(rel.released.size(), 1u);
  const std::vector<int> s = sector_valences(r.conn, r.frames, r.field.angle, rel.snaps, rel.edge_is_iso, 0);
  for (int k : s) EXPECT_GT(k, 0);
}

TEST(ParamIsoLines, BoundaryCuspIsTurnedToARightAngle) {
  // A flat pentagon around vertex 0 whose boundary has a 19-degree spike at vertex 1.
  TriMesh m;
  m.positions = {{0, 0, 0}, {4, 0, 0}, {1, 0.5, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -0.5, 0}};
  for (int i = 1; i <= 5; ++i) m.faces.push_back({0, i, i % 5 + 1});
  {
    const FieldRun before = run_field(m);
    auto snaps = iso_snaps(before.conn, before.frames, before.field.angle, before.constraints);
    std::vector<char> bnd(before.conn.num_edges());
    for (int e = 0; e < before.conn.num_edges(); ++e) bnd[e] = before.conn.twin[before.conn.edge_halfedge[e]] < 0;
    EXPECT_EQ(sector_valences(before.conn, before.frames, before.field.angle, snaps, bnd, 1),
              (std::vector<int>{0}));  // a cusp before the turn
  }
  const FieldRun r = run_field(m);
  const IsoRelaxation rel = relax_iso_edges(r.mesh, r.conn, r.frames, r.field.angle, r.constraints, r.feature);
  EXPECT_EQ(rel.cusps, 0);
  int index_sum = 0;
  EXPECT_EQ(rel.turned.size(), 1u);
  for (int v = 1; v < 6; ++v) {
    const std::vector<int> s = sector_valences(r.conn, r.frames, r.field.angle, rel.snaps, rel.edge_is_iso, v);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_GE(s[0], 1) << "vertex " << v;
    index_sum += 2 - s[0];
  }
  EXPECT_EQ(index_sum, 4);  // Poincare-Hopf of a disk (no interior cone)
}

// A flat disk (centre, 3 rings of 8) with a 8-degree spike: an ear triangle
// on the outer edge A -> B (A = 17, B = 18, tip T = 25), B pushed out by 30%.
// The ear's tip must be one quarter turn (a triangle corner), so A or B gives
// a quarter turn up: B spans 191.8 degrees on the surface (2 quarter turns
// before), A 232.5 (3 before). The field would take it from B: a 90-degree
// chart corner spanning 191.8 degrees (the lion's kind), which no convex quad
// fills; from A, A is 180 in the chart for 232.5 (two quads of 116).
TriMesh jagged_disk() {
  TriMesh m;
  const int n = 8, rings = 3;
  auto ring = [&](int k, int i) { return 1 + k * n + (i % n); };
  m.positions.push_back({0, 0, 0});
  for (int k = 0; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n - M_PI / 2 - M_PI / n;
      const double r = (k + 1.0) / rings * (i == 1 ? 1 + 0.3 * (k + 1.0) / rings : 1.0);
      m.positions.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
  for (int i = 0; i < n; ++i) m.faces.push_back({0, ring(0, i), ring(0, i + 1)});
  for (int k = 0; k + 1 < rings; ++k)
    for (int i = 0; i < n; ++i) {
      m.faces.push_back({ring(k, i), ring(k + 1, i), ring(k + 1, i + 1)});
      m.faces.push_back({ring(k, i), ring(k + 1, i + 1), ring(k, i + 1)});
    }
  const Vec3 A = m.positions[ring(rings - 1, 0)], B = m.positions[ring(rings - 1, 1)];
  const Vec3 d = B - A;
  const double len = norm(d), t = 80 * M_PI / 180;
  const Vec3 u = (1 / len) * d, out = {u.y, -u.x, 0};
  m.positions.push_back(A + (7 * len) * (std::cos(t) * u + std::sin(t) * out));
  m.faces.push_back({ring(rings - 1, 1), ring(rings - 1, 0), static_cast<int>(m.positions.size()) - 1});
  return m;
}

TEST(ParamIsoLines, CuspTakesItsQuarterTurnWhereConvexQuadsCanFillTheCorner) {
  const FieldRun r = run_field(jagged_disk());
  ASSERT_EQ(r.mesh.num_vertices(), 26);
  const IsoRelaxation rel = relax_iso_edges(r.mesh, r.conn, r.frames, r.field.angle, r.constraints, r.feature);
  EXPECT_EQ(rel.cusps, 0);
  EXPECT_EQ(rel.turned.size(), 1u);
  std::vector<double> surface(r.mesh.num_vertices(), 0.0);
  for (int c = 0; c < 3 * r.mesh.num_faces(); ++c)
    surface[r.mesh.faces[face_of(c)][c % 3]] += r.frames.corner_angle[c];
  auto valence = [&](int v) {
    const std::vector<int> s = sector_valences(r.conn, r.frames, r.field.angle, rel.snaps, rel.edge_is_iso, v);
    EXPECT_EQ(s.size(), 1u) << "vertex " << v;
    return s.empty() ? 0 : s[0];
  };
  EXPECT_NEAR(surface[18] * 180 / M_PI, 191.8, 0.05);
  EXPECT_NEAR(surface[17] * 180 / M_PI, 232.5, 0.05);
  EXPECT_EQ(valence(25), 1);  // the tip: one triangle corner
  EXPECT_EQ(valence(18), 2);  // not a 90-degree corner over 191.8 degrees
  EXPECT_EQ(valence(17), 2);
  // every boundary vertex's chart angle is within a quarter turn of its surface angle
  int index_sum = 0;
  for (int v = 0; v < r.mesh.num_vertices(); ++v) {
    if (!r.conn.vertex_on_boundary[v]) continue;
    const int k = valence(v);
    EXPECT_LT(std::fabs(k - surface[v] / (M_PI / 2)), 1.0) << "vertex " << v;
    index_sum += 2 - k;
  }
  EXPECT_EQ(index_sum, 4);  // Poincare-Hopf of a disk without interior cones
}

TEST(ParamCutGraph, CubeCutConnectsTheConesAndOpensADisk) {
  const FieldRun r = run_field(test::subdivided_cube(4));
  const CutGraph cut = compute_cut_graph(r.mesh, r.conn, r.cones.is_cone);
  const Wedges w = compute_wedges(r.mesh, r.conn, cut);
  EXPECT_NO_THROW(check_cut_mesh_is_disk(r.mesh, r.conn, cut, w));
  // no dangling branch at a regular vertex
  for (int v = 0; v < r.mesh.num_vertices(); ++v)
    if (cut.cut_degree[v] == 1) {
      EXPECT_TRUE(r.cones.is_cone[v]) << "vertex " << v;
    }
  // every cone is on the cut (a tree through the 8 cones)
  for (int v = 0; v < r.mesh.num_vertices(); ++v)
    if (r.cones.is_cone[v]) {
      EXPECT_GE(cut.cut_degree[v], 1);
    }
  const CombedField comb = comb_field(r.mesh, r.conn, r.frames, r.field.angle, cut);
  for (int h = 0; h < 3 * r.mesh.num_faces(); ++h)
    if (!cut.edge_is_cut[r.conn.edge_of[h]]) {
      EXPECT_EQ(comb.rotation[h], 0);
    }
}

TEST(ParamCutGraph, DiskNeedsNoCutTorusNeedsTwoLoops) {
  {
    const FieldRun r = run_field(test::square_disk(6));
    const CutGraph cut = compute_cut_graph(r.mesh, r.conn, r.cones.is_cone);
    EXPECT_EQ(cut.num_cut_edges, 0);
  }
  {
    const FieldRun r = run_field(test::torus(12, 6), {}, 1.0);
    const CutGraph cut = compute_cut_graph(r.mesh, r.conn, r.cones.is_cone);
    const Wedges w = compute_wedges(r.mesh, r.conn, cut);
    EXPECT_NO_THROW(check_cut_mesh_is_disk(r.mesh, r.conn, cut, w));
    EXPECT_GT(cut.num_cut_edges, 0);
    for (int v = 0; v < r.mesh.num_vertices(); ++v) EXPECT_NE(cut.cut_degree[v], 1);
  }
}

}  // namespace
}  // namespace tmq
