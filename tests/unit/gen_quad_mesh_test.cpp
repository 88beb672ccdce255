// tmq-gen: quad-mesh operations and the families' topology (Euler
// characteristic, cones by valence, Poincare-Hopf, distinct positions,
// outward orientation).
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "tools/gen/families.h"
#include "tools/gen/quad_mesh.h"
#include "tools/gen/quad_param.h"

namespace tmq {
namespace {

QuadMesh unit_square() {
  QuadMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.quads = {{0, 1, 2, 3}};
  return m;
}

TEST(GenQuadMesh, SubdivideSquare) {
  QuadMesh m = unit_square();
  m.feature_edges = {{0, 1}};
  QuadMesh s = subdivide_quads(m, 3);
  EXPECT_EQ(s.num_quads(), 9);
  EXPECT_EQ(s.num_vertices(), 16);
  ASSERT_EQ(s.feature_edges.size(), 3u);
  EXPECT_EQ(s.feature_edges.front()[0], 0);
  EXPECT_EQ(s.feature_edges.back()[1], 1);
  QuadTopology t = build_quad_topology(s);
  EXPECT_EQ(t.num_edges(), 24);
  EXPECT_EQ(t.num_boundary_edges, 12);
  EXPECT_EQ(t.num_boundary_loops, 1);
  EXPECT_EQ(t.euler_characteristic(), 1);
  ValenceHistogram h = valence_histogram(t);
  EXPECT_TRUE(h.interior_cones.empty());
  EXPECT_EQ(h.boundary_corners, (std::map<int, int>{{1, 4}}));
  EXPECT_EQ(h.index_sum, 4);
  // Positions are bilinear: vertex grid point (1,1) of the 3x3 split.
  bool found = false;
  for (const Vec3& p : s.positions)
    found |= std::abs(p.x - 1.0 / 3) < 1e-15 && std::abs(p.y - 1.0 / 3) < 1e-15;
  EXPECT_TRUE(found);
}

TEST(GenQuadMesh, CatmullClarkSplitOfTriangleAndPentagon) {
  PolyMesh p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.faces = {{0, 1, 2}};
  QuadMesh q = catmull_clark_split(p);
  EXPECT_EQ(q.num_quads(), 3);
  EXPECT_EQ(q.num_vertices(), 3 + 3 + 1);
  QuadTopology t = build_quad_topology(q);
  // The centre has valence 3 (interior cone); original corners valence 1.
  ValenceHistogram h = valence_histogram(t);
  EXPECT_EQ(h.interior_cones, (std::map<int, int>{{3, 1}}));
  EXPECT_EQ(h.boundary_corners, (std::map<int, int>{{1, 3}}));
  EXPECT_EQ(h.index_sum, 4 * t.euler_characteristic());

  PolyMesh pent;
  pent.positions = {{1, 0, 0}, {0.3, 0.95, 0}, {-0.8, 0.6, 0}, {-0.8, -0.6, 0}, {0.3, -0.95, 0}};
  pent.faces = {{0, 1, 2, 3, 4}};
  QuadMesh qp = catmull_clark_split(pent);
  EXPECT_EQ(qp.num_quads(), 5);
  EXPECT_EQ(valence_histogram(build_quad_topology(qp)).interior_cones,
            (std::map<int, int>{{5, 1}}));
}

TEST(GenQuadMesh, SubdivideTrianglesCounts) {
  PolyMesh p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  p.faces = {{0, 1, 2}, {1, 3, 2}};
  p.feature_edges = {{1, 2}};
  PolyMesh s = subdivide_triangles(p, 4);
  EXPECT_EQ(s.faces.size(), 32u);
  EXPECT_EQ(s.positions.size(), 25u);  // a 5x5 lattice
  EXPECT_EQ(s.feature_edges.size(), 4u);
  // Still a consistently oriented manifold: its split is a valid quad mesh.
  QuadTopology t = build_quad_topology(catmull_clark_split(s));
  EXPECT_EQ(t.euler_characteristic(), 1);
}


// A feature edge that is no edge of the mesh is refused by every split (the
// triangle split used to give it made-up vertex indices instead).
TEST(GenQuadMesh, SplitsRefuseAFeatureEdgeThatIsNoEdge) {
  PolyMesh p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  p.faces = {{0, 1, 2}, {1, 3, 2}};
  p.feature_edges = {{0, 3}};  // the other diagonal
  EXPECT_THROW(subdivide_triangles(p, 3), AlgorithmError);
  EXPECT_THROW(catmull_clark_split(p), AlgorithmError);
  QuadMesh q = unit_square();
  q.feature_edges = {{0, 2}};
  EXPECT_THROW(subdivide_quads(q, 2), AlgorithmError);
}
TEST(GenQuadMesh, TopologyRefusesInconsistentOrientation) {
  QuadMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  m.quads = {{0, 1, 2, 3}, {1, 2, 5, 4}};  // second quad uses 1->2 as well
  EXPECT_THROW(build_quad_topology(m), AlgorithmError);
}

TEST(GenQuadMesh, TopologyRefusesNonManifoldVertex) {
  QuadMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}};
  m.quads = {{0, 1, 2, 3}, {2, 4, 5, 6}};  // touching only at vertex 2
  EXPECT_THROW(build_quad_topology(m), AlgorithmError);
}

TEST(GenQuadMesh, TopologyRefusesRepeatedVertex) {
  QuadMesh m = unit_square();
  m.quads = {{0, 1, 1, 3}};
  EXPECT_THROW(build_quad_topology(m), AlgorithmError);
}

// Every family, a few resolutions.
class GenFamily : public ::testing::TestWithParam<std::tuple<Family, int, int>> {};

TEST_P(GenFamily, TopologyConesAndEmbedding) {
  const auto [family, n, sub] = GetParam();
  const FamilyParams params{n, sub};
  const QuadMesh m = build_family(family, params);
  const QuadTopology t = build_quad_topology(m);
  SCOPED_TRACE(family_name(family));

  EXPECT_EQ(2LL * m.num_quads(), predicted_triangles(family, params));
  EXPECT_EQ(t.num_used_vertices, m.num_vertices());
  EXPECT_EQ(t.euler_characteristic(), family_euler_characteristic(family));
  const ValenceHistogram h = valence_histogram(t);
  const ExpectedCones want = expected_cones(family, params);
  EXPECT_EQ(h.interior_cones, want.interior);
  EXPECT_EQ(h.boundary_corners, want.boundary);
  // Poincare-Hopf: sum (4 - valence) + boundary sum (2 - valence) = 4 chi.
  EXPECT_EQ(h.index_sum, 4 * t.euler_characteristic());
  const int loops = (family == Family::box || family == Family::disk) ? 1 : 0;
  EXPECT_EQ(t.num_boundary_loops, loops);
  if (family == Family::feature) EXPECT_EQ(m.feature_edges.size(), 12u * n * sub);
  else EXPECT_TRUE(m.feature_edges.empty());

  // Readers weld exactly equal positions: every vertex must have its own.
  std::set<std::tuple<double, double, double>> seen;
  for (const Vec3& p : m.positions) EXPECT_TRUE(seen.emplace(p.x, p.y, p.z).second);

  // The triangulation is a valid mesh for formats/ (manifold, oriented).
  const TriMesh tri = triangulate_quads(m, {});
  const Connectivity conn = build_connectivity(tri);
  EXPECT_EQ(tri.num_vertices() - conn.num_edges() + tri.num_faces(),
            family_euler_characteristic(family));

  // Closed families are oriented outward: positive enclosed volume.
  if (loops == 0) {
    double volume = 0;
    for (const auto& f : tri.faces)
      volume += dot(tri.positions[f[0]], cross(tri.positions[f[1]], tri.positions[f[2]])) / 6;
    EXPECT_GT(volume, 0);
  }
  // No degenerate 3D triangle.
  for (const auto& f : tri.faces) {
    const Vec3 a = tri.positions[f[0]], b = tri.positions[f[1]], c = tri.positions[f[2]];
    EXPECT_GT(norm(cross(b - a, c - a)), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, GenFamily,
    ::testing::Values(std::make_tuple(Family::cube, 1, 1), std::make_tuple(Family::cube, 3, 2),
                      std::make_tuple(Family::torus, 3, 1), std::make_tuple(Family::torus, 7, 2),
                      std::make_tuple(Family::icosa, 1, 1), std::make_tuple(Family::icosa, 3, 1),
                      std::make_tuple(Family::genus2, 1, 1), std::make_tuple(Family::genus2, 2, 2),
                      std::make_tuple(Family::box, 1, 1), std::make_tuple(Family::box, 4, 1),
                      std::make_tuple(Family::disk, 1, 1), std::make_tuple(Family::disk, 3, 2),
                      std::make_tuple(Family::feature, 2, 1),
                      std::make_tuple(Family::feature, 3, 2),
                      std::make_tuple(Family::sphere, 1, 1), std::make_tuple(Family::sphere, 2, 1),
                      std::make_tuple(Family::sphere, 5, 1),
                      std::make_tuple(Family::sphere, 3, 2), std::make_tuple(Family::cones, 1, 1),
                      std::make_tuple(Family::cones, 4, 1), std::make_tuple(Family::cones, 3, 2)),
    [](const ::testing::TestParamInfo<GenFamily::ParamType>& info) {
      return std::string(family_name(std::get<0>(info.param))) + "_n" +
             std::to_string(std::get<1>(info.param)) + "_sub" +
             std::to_string(std::get<2>(info.param));
    });

TEST(GenFamilies, SizesAreInTheirRanges) {
  for (Family f : all_families()) {
    SCOPED_TRACE(family_name(f));
    const long long s = predicted_triangles(f, size_params(f, Size::small));
    const long long m = predicted_triangles(f, size_params(f, Size::medium));
    const long long l = predicted_triangles(f, size_params(f, Size::large));
    EXPECT_GE(s, 100);
    EXPECT_LE(s, 1000);
    EXPECT_GE(m, 8000);
    EXPECT_LE(m, 13000);
    EXPECT_GE(l, 180000);
    EXPECT_LE(l, 240000);
  }
}

TEST(GenFamilies, NamesRoundTripAndBadInputIsAUsageError) {
  for (Family f : all_families()) EXPECT_EQ(parse_family(family_name(f)), f);
  EXPECT_THROW(parse_family("dodecahedron"), UsageError);
  EXPECT_THROW(parse_size("huge"), UsageError);
  EXPECT_THROW(build_family(Family::torus, {2, 1}), UsageError);
  EXPECT_THROW(build_family(Family::cube, {0, 1}), UsageError);
  EXPECT_THROW(build_family(Family::cube, {100000, 1}), UsageError);
  EXPECT_THROW(build_family(Family::sphere, {1000000, 1000000}), UsageError);  // no overflow
}

TEST(GenFamilies, SphereConeCountGrowsWithFrequency) {
  for (int f : {2, 5, 11}) {
    const ExpectedCones c = expected_cones(Family::sphere, {f, 1});
    int total = 0;
    for (auto [valence, count] : c.interior) total += count;
    EXPECT_EQ(total, 30 * f * f + 2);
  }
}

}  // namespace
}  // namespace tmq
