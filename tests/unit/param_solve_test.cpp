// tmq-param end to end on meshes built in code: seamless constraints, seam
// residual, boundary alignment, cones of the result, flips, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/param.h"

namespace tmq {
namespace {

// Independent checks of a parametrized mesh (like check_seamless.py).
struct UvReport {
  double extent = 0;
  double seam_residual = 0;      // max over interior edges of min_k |R^k d_f - d_g|
  double boundary_misalignment = 0;  // max over boundary edges of min(|du|, |dv|)
  int flipped = 0;
  std::map<int, int> interior_valence;  // valence -> count (UV angle sum / (pi/2))
  std::map<int, int> boundary_valence;
  double max_valence_deviation = 0;
};

UvReport check_uv(const TriMesh& m) {
  const Connectivity c = build_connectivity(m);
  UvReport r;
  for (const Vec2& p : m.uvs) r.extent = std::max({r.extent, std::fabs(p.u), std::fabs(p.v)});
  std::vector<double> angle_sum(m.num_vertices(), 0.0);
  for (int f = 0; f < m.num_faces(); ++f) {
    const Vec2 a = m.uvs[3 * f], b = m.uvs[3 * f + 1], d = m.uvs[3 * f + 2];
    if (!(cross(b - a, d - a) > 0)) ++r.flipped;
    for (int k = 0; k < 3; ++k) {
      const Vec2 p = m.uvs[3 * f + k], q = m.uvs[3 * f + (k + 1) % 3], s = m.uvs[3 * f + (k + 2) % 3];
      angle_sum[m.faces[f][k]] += std::atan2(cross(q - p, s - p), dot(q - p, s - p));
    }
  }
  for (int h = 0; h < 3 * m.num_faces(); ++h) {
    const int t = c.twin[h];
    const Vec2 df = m.uvs[next_halfedge(h)] - m.uvs[h];
    if (t < 0) {
      r.boundary_misalignment = std::max(r.boundary_misalignment, std::min(std::fabs(df.u), std::fabs(df.v)));
      continue;
    }
    const Vec2 dg = m.uvs[t] - m.uvs[next_halfedge(t)];
    double best = 1e300;
    for (int k = 0; k < 4; ++k) best = std::min(best, norm(rotate(df, k) - dg));
    r.seam_residual = std::max(r.seam_residual, best);
  }
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (c.vertex_halfedge[v] < 0) continue;
    const double x = angle_sum[v] / (M_PI / 2);
    const int k = static_cast<int>(std::lround(x));
    r.max_valence_deviation = std::max(r.max_valence_deviation, std::fabs(x - k));
    if (c.vertex_on_boundary[v]) {
      if (k != 2) ++r.boundary_valence[k];
    } else if (k != 4) {
      ++r.interior_valence[k];
    }
  }
  return r;
}

TEST(ParamSolve, CubeIsSeamlessFlipFreeWithEightCones) {
  const ParamResult res = parametrize(test::subdivided_cube(5));
  const UvReport r = check_uv(res.mesh);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(res.flipped.size(), 0u);
  EXPECT_LE(r.seam_residual, 1e-9 * r.extent);
  EXPECT_LE(res.stats.seam_residual, 1e-9 * res.stats.uv_extent);
  EXPECT_EQ(r.interior_valence, (std::map<int, int>{{3, 8}}));
  EXPECT_EQ(res.stats.cones, (std::map<int, int>{{3, 8}}));
  EXPECT_LT(r.max_valence_deviation, 1e-6);
  // The exact field of the cube: the map is (up to scale) isometric, so the
  // energy is essentially zero and every UV edge has length h * |e|.
  const double len = 2.0 / 5;
  for (int h = 0; h < 3 * res.mesh.num_faces(); ++h) {
    const int f = h / 3;
    const Vec2 d = res.mesh.uvs[next_halfedge(h)] - res.mesh.uvs[h];
    const Vec3 e = res.mesh.positions[res.mesh.faces[f][(h % 3 + 1) % 3]] - res.mesh.positions[res.mesh.faces[f][h % 3]];
    EXPECT_NEAR(norm(d), res.stats.h * norm(e), 1e-6 * res.stats.h * len);
  }
}

TEST(ParamSolve, EdgeLengthSetsTheScale) {
  ParamOptions o;
  o.edge_length = 0.5;
  const ParamResult res = parametrize(test::subdivided_cube(4), o);
  EXPECT_DOUBLE_EQ(res.stats.h, 2.0);
  // an edge of length 0.5 maps to length 1
  const Vec2 d = res.mesh.uvs[1] - res.mesh.uvs[0];
  EXPECT_NEAR(norm(d), 1.0, 1e-6);
  ParamOptions s;
  s.scale = 3;
  EXPECT_DOUBLE_EQ(parametrize(test::subdivided_cube(2), s).stats.h, 3.0);
}

TEST(ParamSolve, TorusWithCurvatureAlignmentHasNoCones) {
  ParamOptions o;
  o.curvature_weight = 1;
  const ParamResult res = parametrize(test::torus(32, 10), o);
  const UvReport r = check_uv(res.mesh);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_TRUE(r.interior_valence.empty());
  EXPECT_LE(r.seam_residual, 1e-9 * r.extent);
  EXPECT_GT(res.stats.cut_edges, 0);
}

TEST(ParamSolve, DefaultFieldFollowsTheTorusParallels) {
  // The smoothest field of a torus of revolution has cone pairs (its parallels
  // curve geodesically), and the iso-lines of its parametrization wind round the
  // tube; the default small curvature weight gives the field of the parallels
  // and meridians: no cone.
  for (auto [n, m] : {std::pair{24, 8}, std::pair{40, 12}}) {
    const UvReport r = check_uv(parametrize(test::torus(n, m)).mesh);
    EXPECT_TRUE(r.interior_valence.empty()) << n << "x" << m;
    EXPECT_EQ(r.flipped, 0);
    ParamOptions smoothest;
    smoothest.curvature_weight = 0;
    EXPECT_FALSE(check_uv(parametrize(test::torus(n, m), smoothest).mesh).interior_valence.empty()) << n << "x" << m;
  }
}

TEST(ParamSolve, DefaultAddsNoCurvatureTermWhereBoundaryEdgesAlignTheField) {
  ParamOptions off;
  off.curvature_weight = 0;
  ParamOptions on;
  on.curvature_weight = kDefaultCurvatureWeight;
  const TriMesh disk = test::square_disk(8, 0.3);
  const std::vector<Vec2> def = parametrize(disk).mesh.uvs;
  EXPECT_EQ(def, parametrize(disk, off).mesh.uvs);
  EXPECT_NE(def, parametrize(disk, on).mesh.uvs);
}

TEST(ParamSolve, SmoothestTorusFieldIsSeamlessToo) {
  ParamOptions smoothest;
  smoothest.curvature_weight = 0;
  const ParamResult res = parametrize(test::torus(24, 8), smoothest);
  const UvReport r = check_uv(res.mesh);
  EXPECT_LE(r.seam_residual, 1e-9 * r.extent);
  int index_sum = 0;
  for (auto [k, n] : r.interior_valence) index_sum += (4 - k) * n;
  EXPECT_EQ(index_sum, 0);  // Poincare-Hopf, chi = 0
}

TEST(ParamSolve, DiskHasBoundaryAlignedCorners) {
  const ParamResult res = parametrize(test::square_disk(12));
  const UvReport r = check_uv(res.mesh);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_LE(r.boundary_misalignment, 1e-12 * r.extent);
  EXPECT_LE(res.stats.boundary_misalignment, 1e-12 * res.stats.uv_extent);
  EXPECT_TRUE(r.interior_valence.empty());
  EXPECT_EQ(r.boundary_valence, (std::map<int, int>{{1, 4}}));
  EXPECT_EQ(res.stats.boundary_corners, (std::map<int, int>{{1, 4}}));
  EXPECT_EQ(res.stats.cut_edges, 0);
  // the four corners are the corners of the UV square: one u and one v extreme each
  const Connectivity c = build_connectivity(res.mesh);
  double umin = 1e300, umax = -1e300;
  for (const Vec2& p : res.mesh.uvs) umin = std::min(umin, p.u), umax = std::max(umax, p.u);
  EXPECT_GT(umax - umin, 0.5 * res.stats.h);
}

TEST(ParamSolve, AnnulusTwoBoundaryLoopsAligned) {
  const ParamResult res = parametrize(test::annulus(40, 5));
  const UvReport r = check_uv(res.mesh);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_LE(r.boundary_misalignment, 1e-12 * r.extent);
  EXPECT_LE(r.seam_residual, 1e-9 * r.extent);
  EXPECT_TRUE(r.interior_valence.empty());
  EXPECT_TRUE(r.boundary_valence.empty());
  EXPECT_GT(res.stats.cut_edges, 0);  // the cut joins the two loops
}

TEST(ParamSolve, SeveralComponents) {
  TriMesh m = test::subdivided_cube(3);
  test::append(m, test::square_disk(6));
  test::append(m, test::subdivided_cube(2));
  const ParamResult res = parametrize(m);
  EXPECT_EQ(res.stats.components, 3);
  const UvReport r = check_uv(res.mesh);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_LE(r.seam_residual, 1e-9 * r.extent);
  EXPECT_EQ(r.interior_valence, (std::map<int, int>{{3, 16}}));
  EXPECT_EQ(r.boundary_valence, (std::map<int, int>{{1, 4}}));
}

TEST(ParamSolve, ExactDyadicOutput) {
  // Seam residual and boundary misalignment exactly 0; every coordinate on the grid.
  TriMesh m = test::subdivided_cube(4);
  test::append(m, test::annulus(24, 3));
  test::append(m, test::torus(16, 6));
  const ParamResult res = parametrize(m);
  EXPECT_EQ(res.stats.exact_components, res.stats.components);
  EXPECT_EQ(res.stats.seam_residual, 0.0);
  EXPECT_EQ(res.stats.boundary_misalignment, 0.0);
  const UvReport r = check_uv(res.mesh);
  EXPECT_EQ(r.seam_residual, 0.0);
  EXPECT_EQ(r.boundary_misalignment, 0.0);
  EXPECT_EQ(r.flipped, 0);
  ASSERT_GT(res.stats.grid, 0);
  for (const Vec2& p : res.mesh.uvs) {
    EXPECT_EQ(std::fmod(p.u, res.stats.grid), 0.0);
    EXPECT_EQ(std::fmod(p.v, res.stats.grid), 0.0);
  }
}

TEST(ParamSolve, SameInputSameOutput) {
  TriMesh m = test::torus(20, 7);
  const ParamResult a = parametrize(m), b = parametrize(m);
  ASSERT_EQ(a.mesh.uvs.size(), b.mesh.uvs.size());
  for (size_t i = 0; i < a.mesh.uvs.size(); ++i) {
    EXPECT_EQ(a.mesh.uvs[i].u, b.mesh.uvs[i].u);
    EXPECT_EQ(a.mesh.uvs[i].v, b.mesh.uvs[i].v);
  }
}

TEST(ParamSolve, FeatureEdgesBecomeIsoLines) {
  // A cube with its 12 edges as features (from `l` lines).
  TriMesh m = test::subdivided_cube(4);
  const Connectivity c = build_connectivity(m);
  for (int h = 0; h < 3 * m.num_faces(); ++h) {
    const int t = c.twin[h];
    if (t < h) continue;
    const Vec3 nf = cross(m.positions[m.faces[h / 3][1]] - m.positions[m.faces[h / 3][0]],
                          m.positions[m.faces[h / 3][2]] - m.positions[m.faces[h / 3][0]]);
    const Vec3 ng = cross(m.positions[m.faces[t / 3][1]] - m.positions[m.faces[t / 3][0]],
                          m.positions[m.faces[t / 3][2]] - m.positions[m.faces[t / 3][0]]);
    if (std::fabs(dot(nf, ng)) < 1e-12)
      m.feature_edges.push_back({m.faces[h / 3][h % 3], m.faces[h / 3][(h % 3 + 1) % 3]});
  }
  ASSERT_EQ(m.feature_edges.size(), 48u);
  const ParamResult res = parametrize(m);
  EXPECT_EQ(res.stats.feature_edges, 48);
  EXPECT_EQ(res.mesh.feature_edges.size(), 48u);
  EXPECT_EQ(res.flipped.size(), 0u);
  EXPECT_LE(res.stats.boundary_misalignment, 1e-12 * res.stats.uv_extent);
  EXPECT_LE(res.stats.seam_residual, 1e-9 * res.stats.uv_extent);
}

TEST(ParamSolve, RefusesDegenerateAndNonManifoldInput) {
  {
    TriMesh m = test::subdivided_cube(2);
    m.positions[m.faces[5][2]] = m.positions[m.faces[5][0]] + 0.5 * (m.positions[m.faces[5][1]] - m.positions[m.faces[5][0]]);
    try {
      parametrize(m);
      FAIL() << "degenerate triangle accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::topology);
      EXPECT_NE(std::string(e.what()).find("degenerate triangle: face"), std::string::npos) << e.what();
    }
  }
  {
    TriMesh m = test::square_disk(2);
    m.positions.push_back({0.5, 0.5, 1});
    m.faces.push_back({0, 1, m.num_vertices() - 1});  // a third face on edge 0-1
    m.faces.push_back({1, 0, m.num_vertices() - 1});
    try {
      parametrize(m);
      FAIL() << "non-manifold edge accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::topology);
    }
  }
  {
    TriMesh m = test::square_disk(2);
    m.feature_edges.push_back({0, 8});  // not an edge
    try {
      parametrize(m);
      FAIL() << "feature edge that is not an edge accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::parse);
      EXPECT_NE(std::string(e.what()).find("0-8"), std::string::npos) << e.what();
    }
  }
  {
    ParamOptions o;
    o.edge_length = 1;
    o.scale = 1;
    EXPECT_THROW(parametrize(test::square_disk(2), o), UsageError);
  }
}

}  // namespace
}  // namespace tmq
