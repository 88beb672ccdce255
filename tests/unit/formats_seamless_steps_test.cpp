// The steps of make_seamless_mesh (formats/seamless_steps.h) on their own:
// step 1 (rotations across a seam, the "not seamless" defect), step 3 (the
// forest of pivot edges from the sinks), step 5a (feature edges, alignment),
// the (vertex, axis) union-find of 5b and the integer solve of 5c.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "formats/connectivity.h"
#include "formats/seamless_steps.h"
#include "gen_models.h"
#include "test_util.h"

namespace tmq {
namespace {

using namespace seamless_steps;

// A mesh with what a SeamlessContext refers to.
struct Model {
  TriMesh mesh;
  Connectivity conn;
  Fans fans;
  std::vector<Vec2> uv_in;
  SeamlessOptions opt;
  std::vector<SeamlessDefect> defects;

  explicit Model(TriMesh m, SeamlessOptions o = {}) : mesh(std::move(m)), opt(o) {
    conn = build_connectivity(mesh);
    fans = build_fans(mesh, conn);
    uv_in = mesh.uvs;
  }
  SeamlessContext context(double extent = 4, double grid = std::ldexp(1.0, -28)) {
    return SeamlessContext{mesh, conn, fans, uv_in, opt, mesh.source, extent, grid, &defects};
  }
};

// The unit square (0,0),(1,0),(1,1),(0,1) as faces (0,1,2), (0,2,3); face 0
// in the identity chart, face 1 rotated by r quarter turns and translated by t.
TriMesh square(int r, Vec2 t) {
  TriMesh m;
  m.source = "square";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  const Vec2 p[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.uvs = {p[0], p[1], p[2]};
  for (int v : {0, 2, 3}) m.uvs.push_back(rotate(p[v], r) + t);
  return m;
}

// n x n cells of the plane, UVs = positions; periodic: the flat torus, whose
// wrap-around edges have translations +-n.
TriMesh grid(int n, bool periodic) {
  TriMesh m;
  m.source = periodic ? "torus" : "disk";
  const int w = periodic ? n : n + 1;
  for (int j = 0; j < w; ++j)
    for (int i = 0; i < w; ++i) m.positions.push_back({static_cast<double>(i), static_cast<double>(j), 0});
  auto id = [&](int i, int j) { return (j % w) * w + i % w; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 a{double(i), double(j)}, b{i + 1.0, double(j)}, c{i + 1.0, j + 1.0}, d{double(i), j + 1.0};
      m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.uvs.insert(m.uvs.end(), {a, b, c});
      m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      m.uvs.insert(m.uvs.end(), {a, c, d});
    }
  return m;
}

TEST(SeamlessSteps, RotationAcrossASeamIsTheChartsQuarterTurn) {
  for (int r = 0; r < 4; ++r) {
    SCOPED_TRACE(r);
    Model M(square(r, {0.25, -3.5}));
    SanitizeReport R;
    const std::vector<int> rot = find_rotations(M.context(), R);
    const int e = M.conn.edge_of[2];  // halfedge 2 runs 2 -> 0 in face 0
    const int h = M.conn.edge_halfedge[e], t = M.conn.twin[h];
    ASSERT_GE(t, 0);
    EXPECT_EQ(h, 2);
    EXPECT_EQ(rot[h], r);
    EXPECT_EQ(rot[t], (4 - r) % 4);
    EXPECT_EQ(R.num_cut_edges, 1);
    EXPECT_EQ(R.seam_residual_before, 0);
    EXPECT_EQ(R.seam_worst_edge, e);
    EXPECT_TRUE(M.defects.empty());
    for (int b = 0; b < 6; ++b) {
      if (M.conn.twin[b] < 0) {
        EXPECT_EQ(rot[b], 0) << "boundary halfedge " << b;
      }
    }
  }
}

TEST(SeamlessSteps, SeamResidualIsADefectNamingTheEdge) {
  TriMesh m = square(1, {2, 2});
  m.uvs[4].u += 0.01;  // corner of vertex 2 in face 1
  SeamlessOptions keep;
  keep.keep_going = true;
  Model M(m, keep);
  SanitizeReport R;
  find_rotations(M.context(), R);
  EXPECT_EQ(R.num_seam_edges_above_tolerance, 1);
  EXPECT_NEAR(R.seam_residual_before, 0.01, 1e-12);
  ASSERT_EQ(M.defects.size(), 1u);
  EXPECT_EQ(M.defects[0].code, ExitCode::parametrization);
  EXPECT_NE(M.defects[0].message.find("not seamless: 1 interior edge(s)"), std::string::npos) << M.defects[0].message;
  EXPECT_NE(M.defects[0].message.find("edge 2-0 (face 0 / face 1) residual 0.01"), std::string::npos)
      << M.defects[0].message;

  Model Strict(m);  // without keep_going the same defect is thrown
  const Error err = test::catch_error([&] { find_rotations(Strict.context(), R); });
  EXPECT_EQ(err.code(), ExitCode::parametrization);
  EXPECT_EQ(err.what(), M.defects[0].message);
}

// Every constrained vertex has a pivot edge to a vertex reached before it
// (a sink or an earlier one in the BFS order).
void expect_forest(const Model& M, const SinkForest& F) {
  const int nv = M.mesh.num_vertices();
  std::vector<int> rank(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (F.is_sink[v]) rank[v] = 0;
  for (int v : F.roots) rank[v] = 0;
  for (size_t i = 0; i < F.order.size(); ++i) rank[F.order[i]] = static_cast<int>(i) + 1;
  for (int v = 0; v < nv; ++v) {
    EXPECT_NE(F.is_sink[v], F.is_constrained[v]) << "vertex " << v;
    if (!F.is_constrained[v]) {
      EXPECT_EQ(F.pivot[v], -1) << "sink " << v;
      continue;
    }
    ASSERT_GE(rank[v], 0) << "vertex " << v << " not reached";
    if (std::find(F.roots.begin(), F.roots.end(), v) != F.roots.end()) {
      EXPECT_EQ(F.pivot[v], -1) << "root " << v;
      continue;
    }
    ASSERT_GE(F.pivot[v], 0) << "vertex " << v;
    const int h = M.conn.edge_halfedge[F.pivot[v]];
    const int a = vertex_at(M.mesh, h), b = vertex_at(M.mesh, next_halfedge(h));
    ASSERT_TRUE(a == v || b == v) << "pivot of " << v << " is edge " << a << "-" << b;
    const int w = a == v ? b : a;
    EXPECT_GE(rank[w], 0);
    EXPECT_LT(rank[w], rank[v]) << "parent " << w << " of " << v;
  }
}

TEST(SeamlessSteps, ForestOfADiskGrowsFromItsBoundary) {
  Model M(grid(3, false));
  const std::vector<int> rot(3 * M.mesh.num_faces(), 0);
  const SinkForest F = build_sink_forest(M.mesh, M.conn, M.fans, rot);
  int sinks = 0;
  for (char s : F.is_sink) sinks += s;
  EXPECT_EQ(sinks, 12);         // the boundary vertices of the 4 x 4 grid
  EXPECT_EQ(F.order.size(), 4u);  // the interior ones
  EXPECT_TRUE(F.roots.empty());
  for (int r : F.fan_rotation) EXPECT_EQ(r, 0);
  expect_forest(M, F);
}

TEST(SeamlessSteps, ForestOfATorusHasOneRootAndItsTranslationsClose) {
  Model M(grid(4, true));
  SeamlessContext cx = M.context();
  EdgeTransitions T;
  T.conn = &M.conn;
  SanitizeReport R;
  T.rot = find_rotations(cx, R);
  for (int r : T.rot) ASSERT_EQ(r, 0);
  const SinkForest F = solve_translations(cx, T, R);
  EXPECT_EQ(F.roots, std::vector<int>{0});
  EXPECT_EQ(R.sinkless_components, 1);
  EXPECT_EQ(F.order.size(), 15u);
  expect_forest(M, F);
  EXPECT_TRUE(M.defects.empty());
  // every fan closes exactly; the wrap-around edges translate by +-4
  for (int v = 0; v < M.mesh.num_vertices(); ++v) EXPECT_TRUE(fan_holonomy(M.fans, T, v).is_identity()) << v;
  for (int h = 0; h < 3 * M.mesh.num_faces(); ++h) {
    const Vec2 d = T(h).apply(M.uv_in[h]) - M.uv_in[next_halfedge(M.conn.twin[h])];
    EXPECT_EQ(d, Vec2{}) << "halfedge " << h;
  }
}

TEST(SeamlessSteps, ForestSinksAreTheConesOfAClosedMesh) {
  const SeamlessMesh S = test::generated_mesh(Family::cube, 2);
  const Fans fans = build_fans(S.mesh, S.conn);
  std::vector<int> rot(S.transition.size());
  for (size_t h = 0; h < rot.size(); ++h) rot[h] = S.transition[h].r;
  const SinkForest F = build_sink_forest(S.mesh, S.conn, fans, rot);
  Model M(S.mesh);
  expect_forest(M, F);
  int cones = 0;
  for (int v = 0; v < S.num_vertices(); ++v) {
    EXPECT_EQ(F.is_sink[v] != 0, S.vertex_kind[v] == VertexKind::cone) << "vertex " << v;
    EXPECT_EQ(F.fan_rotation[v], S.fan_rotation[v]) << "vertex " << v;
    cones += S.vertex_kind[v] == VertexKind::cone;
  }
  EXPECT_EQ(cones, 8);
  EXPECT_TRUE(F.roots.empty());
  EXPECT_EQ(static_cast<int>(F.order.size()), S.num_vertices() - 8);
}

TEST(SeamlessSteps, FeatureEdgeFlagsAndTheirError) {
  TriMesh m = square(0, {});
  m.feature_edges = {{2, 0}};
  Model M(m);
  const std::vector<char> f = feature_edge_flags(M.mesh, M.conn, "square");
  for (int e = 0; e < M.conn.num_edges(); ++e) EXPECT_EQ(f[e], e == M.conn.edge_of[2]) << "edge " << e;

  m.feature_edges = {{2, 0}, {1, 3}};
  m.feature_line = {7, 8};
  Model Bad(m);
  const Error err = test::catch_error([&] { feature_edge_flags(Bad.mesh, Bad.conn, "square"); });
  EXPECT_EQ(err.code(), ExitCode::parse);
  EXPECT_NE(std::string(err.what()).find("feature edge 1-3 (an `l` line) is not an edge of the mesh"),
            std::string::npos)
      << err.what();
  EXPECT_EQ(err.line(), 8);
}

TEST(SeamlessSteps, AlignmentTakesTheIsoAxisAndReportsTheOthers) {
  TriMesh m = square(0, {});
  Model M(m);
  SanitizeReport R;
  std::vector<char> no_features(M.conn.num_edges(), 0);
  const std::vector<AlignedEdge> a = check_alignment(M.context(), no_features, R);
  ASSERT_EQ(a.size(), 4u);  // the square's sides
  for (const AlignedEdge& al : a) {
    const Vec2 d = M.uv_in[next_halfedge(al.h)] - M.uv_in[al.h];
    EXPECT_EQ(d[al.axis], 0) << "halfedge " << al.h;
  }
  EXPECT_EQ(R.num_aligned_edges, 4);
  EXPECT_TRUE(R.unaligned_edges.empty());

  // vertex 2 moved off both of its sides' iso-lines (in face 0 and face 1 alike)
  m.uvs[2].u += 0.125;
  m.uvs[4].u += 0.125;
  SeamlessOptions allow;
  allow.allow_unaligned_boundary = true;
  Model U(m, allow);
  SanitizeReport RU;
  EXPECT_EQ(check_alignment(U.context(), no_features, RU).size(), 3u);
  EXPECT_EQ(RU.unaligned_edges.size(), 1u);  // 1-2; 2-3 keeps v = 1
  EXPECT_EQ(RU.max_boundary_misalignment, 0.125);
  EXPECT_TRUE(U.defects.empty());

  Model Strict(m);
  SanitizeReport RS;
  const Error err = test::catch_error([&] { check_alignment(Strict.context(), no_features, RS); });
  EXPECT_EQ(err.code(), ExitCode::parametrization);
  EXPECT_NE(std::string(err.what()).find("boundary not aligned to iso-lines: 1 boundary/feature edge(s) (1 boundary)"),
            std::string::npos)
      << err.what();
  EXPECT_NE(std::string(err.what()).find("boundary edge 1-2 (face 0) du 0.125 dv 1"), std::string::npos) << err.what();
}

TEST(SeamlessSteps, AxisUnionFindComposesRelationsAlongThePath) {
  AxisUnionFind uf(4);
  uf.parent[1] = 0, uf.sign[1] = -1, uf.off[1] = 2;  // x1 = -x0 + 2
  uf.parent[2] = 1, uf.sign[2] = -1, uf.off[2] = 1;  // x2 = -x1 + 1 = x0 - 1
  int s = 0;
  double o = 0;
  EXPECT_EQ(uf.find(2, s, o), 0);
  EXPECT_EQ(s, 1);
  EXPECT_EQ(o, -1);
  EXPECT_EQ(uf.parent[2], 0);  // compressed, with the composed relation
  EXPECT_EQ(uf.find(2, s, o), 0);
  EXPECT_EQ(s, 1);
  EXPECT_EQ(o, -1);
  EXPECT_EQ(uf.find(1, s, o), 0);
  EXPECT_EQ(s, -1);
  EXPECT_EQ(o, 2);
  EXPECT_EQ(uf.find(0, s, o), 0);
  EXPECT_EQ(s, 1);
  EXPECT_EQ(o, 0);
  EXPECT_EQ(uf.find(3, s, o), 3);
}

using Matrix = std::vector<std::vector<long long>>;

// A k == b, row by row (b: the last column).
void expect_solves(const Matrix& A, const std::vector<long long>& k) {
  for (const auto& row : A) {
    long long s = 0;
    for (size_t c = 0; c + 1 < row.size(); ++c) s += row[c] * k[c];
    EXPECT_EQ(s, row.back());
  }
}

TEST(SeamlessSteps, IntegerStepsSolveCoupledAndParityRows) {
  std::vector<long long> k;
  const Matrix unit{{1, 0, 3}, {0, 1, -2}};
  ASSERT_TRUE(solve_integer_steps(unit, 2, k));
  EXPECT_EQ(k, (std::vector<long long>{3, -2}));

  const Matrix coupled{{1, 1, 5}, {1, -1, 1}};  // k0 + k1 = 5, k0 - k1 = 1
  ASSERT_TRUE(solve_integer_steps(coupled, 2, k));
  EXPECT_EQ(k, (std::vector<long long>{3, 2}));

  // 2 k0 + k1 = 3: the free step k1 must be odd (a parity row over GF(2))
  const Matrix parity{{2, 1, 3}};
  ASSERT_TRUE(solve_integer_steps(parity, 2, k));
  expect_solves(parity, k);
  EXPECT_EQ(k[1] % 2 != 0, true);

  // dependent rows that agree, and an unused column
  const Matrix dependent{{1, 2, 0, 4}, {2, 4, 0, 8}};
  ASSERT_TRUE(solve_integer_steps(dependent, 3, k));
  expect_solves(dependent, k);
}

TEST(SeamlessSteps, IntegerStepsRefuseWhatHasNoSolutionFound) {
  std::vector<long long> k;
  EXPECT_FALSE(solve_integer_steps({{1, 1}, {1, 2}}, 1, k));  // inconsistent
  EXPECT_FALSE(solve_integer_steps({{2, 1}}, 1, k));          // half a grid step
  EXPECT_FALSE(solve_integer_steps({{3, 3}}, 1, k));          // pivot 3: not tried
  EXPECT_FALSE(solve_integer_steps({{3, 1LL << 62, 0}, {2, 1, 0}}, 2, k));  // overflow
}

}  // namespace
}  // namespace tmq
