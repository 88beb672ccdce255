// make_seamless_mesh: exact sanitization of noisy seamless maps built in code
// (cube with 8 cones, flat torus without sinks, disk with a rotated seam,
// boundary and feature alignment) and each UV defect.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/validate.h"

namespace tmq {
namespace {

// A value as a file printed with `digits` significant digits would hold it.
double printed(double x, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return std::strtod(buf, nullptr);
}

// Rigid chart of a face: local (s, t) -> rotate by r quarter turns, translate.
struct Chart {
  int r = 0;
  Vec2 t{};
  Vec2 apply(Vec2 p) const { return rotate(p, r) + t; }
};

// Deterministic pseudo-random numbers (no std distributions: portable).
struct Lcg {
  uint64_t s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) / 9007199254740992.0;
  }
};

// Adds the two triangles of the cell with corners p00,p10,p11,p01 (ccw) and
// local UVs (s,t),(s+1,t),(s+1,t+1),(s,t+1) mapped through `chart`.
void add_cell(TriMesh& m, std::array<int, 4> v, double s, double t, const Chart& chart, int digits,
              double shear = 0) {
  Vec2 l[4] = {{s, t}, {s + 1, t}, {s + 1, t + 1}, {s, t + 1}};
  for (Vec2& p : l) p.u += shear * p.v;
  auto uv = [&](int k) {
    Vec2 p = chart.apply(l[k]);
    return digits > 0 ? Vec2{printed(p.u, digits), printed(p.v, digits)} : p;
  };
  m.faces.push_back({v[0], v[1], v[2]});
  m.uvs.insert(m.uvs.end(), {uv(0), uv(1), uv(2)});
  m.faces.push_back({v[0], v[2], v[3]});
  m.uvs.insert(m.uvs.end(), {uv(0), uv(2), uv(3)});
}

// Unit cube, n x n cells per face, each face with its own random rigid chart
// (quarter-turn rotation + non-dyadic translation), UVs printed with `digits`.
TriMesh noisy_cube(int n, int digits, uint64_t seed) {
  struct Side { Vec3 o, a, b; };
  const Side sides[6] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
                         {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
                         {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  TriMesh m;
  m.source = "cube";
  Lcg rng{seed};
  for (const Side& sd : sides) {
    const int base = m.num_vertices();
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.positions.push_back(sd.o + (static_cast<double>(i) / n) * sd.a + (static_cast<double>(j) / n) * sd.b);
    Chart c{static_cast<int>(rng.next() * 4), {10 * rng.next() - 5, 10 * rng.next() - 5}};
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto id = [&](int a, int b) { return base + b * (n + 1) + a; };
        add_cell(m, {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, i, j, c, digits);
      }
  }
  weld_equal_positions(m);
  return m;
}

// Flat torus n x k, each face its own random chart: no cone, no boundary.
TriMesh noisy_torus(int n, int k, int digits, uint64_t seed) {
  TriMesh m;
  m.source = "torus";
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / k;
      m.positions.push_back({(3 + std::cos(b)) * std::cos(a), (3 + std::cos(b)) * std::sin(a), std::sin(b)});
    }
  Lcg rng{seed};
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < n; ++i) {
      auto id = [&](int a, int b) { return ((b + k) % k) * n + (a + n) % n; };
      Chart c{static_cast<int>(rng.next() * 4), {6 * rng.next() - 3, 6 * rng.next() - 3}};
      add_cell(m, {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, i, j, c, digits);
    }
  return m;
}

// Open cylinder n around x k high, each face its own random chart, printed
// with `digits`: two boundary loops, each one closed iso-line.
TriMesh noisy_cylinder(int n, int k, int digits, uint64_t seed) {
  TriMesh m;
  m.source = "cylinder";
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      m.positions.push_back({std::cos(a), std::sin(a), static_cast<double>(j)});
    }
  Lcg rng{seed};
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < n; ++i) {
      auto id = [&](int a, int b) { return b * n + (a + n) % n; };
      Chart c{static_cast<int>(rng.next() * 4), {6 * rng.next() - 3, 6 * rng.next() - 3}};
      add_cell(m, {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, i, j, c, digits);
    }
  return m;
}

// Square disk n x n: the left half in one chart, the right half rotated by a
// quarter turn and translated (a seam down the middle).
// `shear` shears the local grid (u += shear * v) before the charts: still
// seamless, but the vertical boundary edges leave their iso-lines.
TriMesh seam_disk(int n, int digits, double shear = 0) {
  TriMesh m;
  m.source = "disk";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back({static_cast<double>(i), static_cast<double>(j), 0});
  const Chart left{0, {0.1234567891, -0.987654321}}, right{1, {3.14159265, 2.718281828}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      auto id = [&](int a, int b) { return b * (n + 1) + a; };
      add_cell(m, {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, i, j, 2 * i < n ? left : right, digits, shear);
    }
  return m;
}

bool on_grid(double x, double g) {
  const double q = x / (g / 2);
  return q == std::nearbyint(q) && std::fabs(x) <= std::ldexp(g, 31);
}

void expect_exact(const SeamlessMesh& S) {
  EXPECT_EQ(check_seamless_contract(S), "");
  EXPECT_EQ(S.report.seam_residual_after, 0);
  for (const Vec2& p : S.mesh.uvs) {
    ASSERT_TRUE(on_grid(p.u, S.report.grid)) << p.u;
    ASSERT_TRUE(on_grid(p.v, S.report.grid)) << p.v;
  }
  // holonomy at every interior vertex, composed here from the transitions
  const Connectivity& c = S.conn;
  for (int v = 0; v < S.num_vertices(); ++v) {
    if (c.vertex_halfedge[v] < 0 || c.vertex_on_boundary[v]) continue;
    const int start = c.vertex_halfedge[v];
    Transition H;
    int h = start;
    do {
      H = H.then(S.transition[prev_halfedge(h)]);
      h = c.twin[prev_halfedge(h)];
    } while (h != start);
    if (S.vertex_kind[v] == VertexKind::regular) {
      EXPECT_TRUE(H.is_identity()) << "vertex " << v;
    } else {
      EXPECT_NE(H.r, 0);
      EXPECT_EQ(S.uv(start), fixed_point(H)) << "cone " << v << " not at its fixed point";
    }
  }
}

TEST(Seamless, NoisyCubeBecomesExact) {
  TriMesh m = noisy_cube(2, 6, 42);
  ASSERT_EQ(m.num_vertices(), 26);
  SeamlessMesh S = make_seamless_mesh(m);
  const SanitizeReport& R = S.report;
  EXPECT_GT(R.seam_residual_before, 0);
  EXPECT_LT(R.seam_residual_before, 1e-5 * R.uv_extent);
  EXPECT_LT(R.max_uv_displacement, 1e-4);
  EXPECT_EQ(R.grid, std::ldexp(1.0, static_cast<int>(std::ceil(std::log2(R.uv_extent))) - 30));
  expect_exact(S);
  int cones = 0;
  for (int v = 0; v < S.num_vertices(); ++v)
    if (S.vertex_kind[v] == VertexKind::cone) {
      ++cones;
      EXPECT_EQ(S.vertex_valence[v], 3);
    }
  EXPECT_EQ(cones, 8);
  EXPECT_EQ(R.poincare_hopf_sum, 8);
  EXPECT_EQ(R.poincare_hopf_expected, 8);
  EXPECT_TRUE(S.folded_faces.empty());
  // sanitizing the sanitized mesh changes nothing
  SeamlessMesh S2 = make_seamless_mesh(S.mesh);
  EXPECT_EQ(S2.mesh.uvs, S.mesh.uvs);
  EXPECT_EQ(S2.report.seam_residual_before, 0);
  EXPECT_EQ(S2.report.max_uv_displacement, 0);
}

TEST(Seamless, DeterministicAndSameAfterObjRoundTrip) {
  TriMesh m = noisy_cube(3, 6, 7);
  SeamlessMesh a = make_seamless_mesh(m), b = make_seamless_mesh(m);
  EXPECT_EQ(a.mesh.uvs, b.mesh.uvs);
  std::ostringstream o;
  write_obj(o, a.mesh);
  TriMesh back = read_obj(o.str(), "back.obj", ObjReadOptions{false});
  EXPECT_EQ(back.uvs, a.mesh.uvs);  // format_double round trip is exact
  SeamlessMesh c = make_seamless_mesh(back);
  EXPECT_EQ(c.report.seam_residual_before, 0);
  EXPECT_EQ(c.mesh.uvs, a.mesh.uvs);
}

TEST(Seamless, TorusWithoutSinksSolvesFromRoot) {
  SeamlessMesh S = make_seamless_mesh(noisy_torus(8, 6, 6, 3));
  EXPECT_EQ(S.report.sinkless_components, 1);
  expect_exact(S);
  for (int v = 0; v < S.num_vertices(); ++v) EXPECT_EQ(S.vertex_kind[v], VertexKind::regular);
  EXPECT_EQ(S.report.poincare_hopf_expected, 0);
}

TEST(Seamless, DiskWithRotatedSeamAndFeature) {
  TriMesh m = seam_disk(6, 6);
  Lcg rng{5};
  for (Vec2& p : m.uvs) p = p + Vec2{1e-7 * (rng.next() - 0.5), 1e-7 * (rng.next() - 0.5)};
  // a feature line along row j = 3 (vertices 3*7 .. 3*7+6)
  for (int i = 0; i < 6; ++i) m.feature_edges.push_back({21 + i, 22 + i});
  SeamlessMesh S = make_seamless_mesh(m);
  EXPECT_GT(S.report.seam_residual_before, 0);
  EXPECT_GT(S.report.max_boundary_misalignment, 0);  // printing moved the iso-lines a little
  EXPECT_EQ(S.report.num_aligned_edges, 24 + 6);
  EXPECT_TRUE(S.report.unaligned_edges.empty());
  expect_exact(S);
  int corners = 0;
  for (int v = 0; v < S.num_vertices(); ++v)
    if (S.vertex_kind[v] == VertexKind::boundary_corner) {
      ++corners;
      EXPECT_EQ(S.vertex_valence[v], 1);
    }
  EXPECT_EQ(corners, 4);
  int features = 0;
  for (char f : S.edge_is_feature) features += f;
  EXPECT_EQ(features, 6);
  // the seam edges' transitions rotate by a quarter turn
  int rotated = 0;
  for (int h = 0; h < 3 * S.num_faces(); ++h)
    if (S.conn.twin[h] >= 0 && S.transition[h].r != 0) ++rotated;
  EXPECT_EQ(rotated, 2 * 6);
}

TEST(Seamless, LargerNoisyMeshes) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    expect_exact(make_seamless_mesh(noisy_cube(9, 7, seed)));
    expect_exact(make_seamless_mesh(noisy_torus(20, 11, 7, seed)));
    SeamlessMesh C = make_seamless_mesh(noisy_cylinder(16, 9, 7, seed));
    expect_exact(C);
    EXPECT_EQ(C.report.num_aligned_edges, 32);
  }
}

// The unit cube, n x n cells per face, with its 12 edges as feature lines.
TriMesh cube_with_features(int n, int digits, uint64_t seed) {
  TriMesh m = noisy_cube(n, digits, seed);
  auto count01 = [](Vec3 p) {
    int k = 0;
    for (double x : {p.x, p.y, p.z}) k += x == 0 || x == 1;
    return k;
  };
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      const Vec3 pa = m.positions[a], pb = m.positions[b];
      // both ends and the midpoint on a cube edge: the mesh edge runs along it
      if (a < b && count01(pa) >= 2 && count01(pb) >= 2 && count01(pa + 0.5 * (pb - pa)) >= 2)
        m.feature_edges.push_back({a, b});
    }
  return m;
}

// Every feature segment runs between two cones (fixed points). With an exact
// (dyadic) input nothing moves.
TEST(Seamless, ExactCubeWithFeatureEdgesBetweenCones) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    TriMesh m = cube_with_features(4, 0, seed);
    for (Vec2& p : m.uvs) p = Vec2{std::round(p.u * 64) / 64, std::round(p.v * 64) / 64};
    ASSERT_EQ(m.feature_edges.size(), 48u);
    SeamlessMesh S = make_seamless_mesh(m);
    expect_exact(S);
    EXPECT_EQ(S.report.num_aligned_edges, 48);
    EXPECT_EQ(S.report.max_uv_displacement, 0);
    EXPECT_EQ(S.mesh.uvs, m.uvs);
  }
}

// With noisy UVs, rounding leaves the cones a few grid steps off their
// common iso-lines; the coupled slides must bring them back exactly.
TEST(Seamless, NoisyCubeWithFeatureEdgesBetweenCones) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    for (int digits : {6, 7, 9}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " digits " << digits);
      TriMesh m = cube_with_features(5, digits, seed);
      ASSERT_EQ(m.feature_edges.size(), 60u);
      SeamlessMesh S = make_seamless_mesh(m);
      expect_exact(S);
      EXPECT_EQ(S.report.num_aligned_edges, 60);
      EXPECT_LT(S.report.max_uv_displacement, 1e-4);
    }
  }
}

TEST(Seamless, ContractCheckerDetectsViolations) {
  SeamlessMesh S = make_seamless_mesh(noisy_cube(2, 6, 1));
  ASSERT_EQ(check_seamless_contract(S), "");
  SeamlessMesh a = S;
  a.mesh.uvs[7].u += a.report.grid;  // still on the grid, but no longer matched across edges
  EXPECT_NE(check_seamless_contract(a), "");
  SeamlessMesh b = S;
  b.mesh.uvs[7].u += a.report.grid / 4;  // off the grid
  EXPECT_NE(check_seamless_contract(b).find("multiple of grid/2"), std::string::npos);
}

std::string seamless_error(const TriMesh& m, ExitCode code, SeamlessOptions opt = {}) {
  try {
    make_seamless_mesh(m, opt);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

TEST(Seamless, SeamResidualTooLarge) {
  TriMesh m = seam_disk(4, 0);
  m.uvs[3 * 5 + 1].u += 0.01;  // move one corner of face 5
  std::string s = seamless_error(m, ExitCode::parametrization);
  EXPECT_NE(s.find("not seamless"), std::string::npos) << s;
  EXPECT_NE(s.find("residual 0.01"), std::string::npos) << s;
  EXPECT_NE(s.find("face 5"), std::string::npos) << s;
  SeamlessOptions loose;
  loose.seam_tolerance = 1e-2;
  EXPECT_NO_THROW(make_seamless_mesh(m, loose));
}

TEST(Seamless, BoundaryNotAligned) {
  TriMesh m = seam_disk(4, 0, 0.05);  // the vertical boundary edges leave their iso-lines
  std::string s = seamless_error(m, ExitCode::parametrization);
  EXPECT_NE(s.find("boundary not aligned to iso-lines"), std::string::npos) << s;
  EXPECT_NE(s.find("boundary edge"), std::string::npos) << s;
  EXPECT_NE(s.find("tmq-param"), std::string::npos) << s;
  SeamlessOptions allow;
  allow.allow_unaligned_boundary = true;
  SeamlessMesh S = make_seamless_mesh(m, allow);
  EXPECT_FALSE(S.report.unaligned_edges.empty());
  EXPECT_EQ(check_seamless_contract(S), "");  // unaligned edges are exempt, the rest holds
}

TEST(Seamless, FoldedAndDegenerateTriangles) {
  TriMesh m = seam_disk(4, 0);
  // fold: push an interior vertex (1,1) across its neighbours in all its corners
  const int v = 1 * 5 + 1;
  for (int c = 0; c < 3 * m.num_faces(); ++c)
    if (m.faces[c / 3][c % 3] == v) m.uvs[c] = m.uvs[c] + Vec2{1.5, 1.5};
  std::string s = seamless_error(m, ExitCode::parametrization);
  EXPECT_NE(s.find("folded UV triangles"), std::string::npos) << s;
  SeamlessOptions allow;
  allow.allow_folds = true;
  SeamlessMesh S = make_seamless_mesh(m, allow);
  EXPECT_GT(S.report.num_folded_faces, 0);
  ASSERT_FALSE(S.folded_faces.empty());
  EXPECT_NE(s.find("face " + std::to_string(S.folded_faces[0])), std::string::npos) << s;

  // collapsed to a point: vertex (1,1) and its neighbours (1,0), (0,1)... onto
  // one UV point is refused (undetermined angles), naming a face
  TriMesh d = seam_disk(4, 0);
  for (int c = 0; c < 3 * d.num_faces(); ++c) {
    const int w = d.faces[c / 3][c % 3];
    if (w == v || w == 1 * 5 + 2 || w == 2 * 5 + 2) d.uvs[c] = {1, 1};
  }
  s = seamless_error(d, ExitCode::parametrization);
  EXPECT_NE(s.find("collapsed to a point"), std::string::npos) << s;
}

// A strip of width 0 (the middle column of cells of a 4 x 3 disk squeezed to
// zero width): zero-area UV triangles that are segments are accepted, the
// zero-length edges across the strip get their rotation from the collapsed
// triangles, every interior vertex stays regular and the contract holds.
TriMesh zero_strip_disk(int r) {
  // cells (i, j), i in 0..3, j in 0..2; column 1 has width 0; the top row has
  // its own chart, rotated by r: the seam crosses the strip at a zero-length
  // edge, whose rotation only the collapsed triangles tell
  TriMesh m;
  auto id = [](int i, int j) { return j * 5 + i; };
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 4; ++i) m.positions.push_back({double(i), double(j), 0});
  const double x[5] = {0, 1, 1, 2, 3};
  const Chart top{r, {5, -2}};
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const Chart ch = j == 2 ? top : Chart{};
      const Vec2 l[4] = {{x[i], double(j)}, {x[i + 1], double(j)}, {x[i + 1], double(j + 1)}, {x[i], double(j + 1)}};
      const std::array<int, 4> c{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      m.faces.push_back({c[0], c[1], c[2]});
      m.uvs.insert(m.uvs.end(), {ch.apply(l[0]), ch.apply(l[1]), ch.apply(l[2])});
      m.faces.push_back({c[0], c[2], c[3]});
      m.uvs.insert(m.uvs.end(), {ch.apply(l[0]), ch.apply(l[2]), ch.apply(l[3])});
    }
  m.source = "zero-strip";
  return m;
}

TEST(Seamless, ZeroWidthStripIsAccepted) {
  for (int r = 0; r < 4; ++r) {
    SCOPED_TRACE(r);
    SeamlessMesh S = make_seamless_mesh(zero_strip_disk(r));
    EXPECT_EQ(S.report.num_degenerate_faces, 6);  // the 3 cells of column 1
    EXPECT_EQ(S.degenerate_faces.size(), 6u);
    EXPECT_EQ(S.report.num_folded_faces, 0);
    EXPECT_EQ(S.report.max_uv_displacement, 0);
    EXPECT_EQ(check_seamless_contract(S), "");
    EXPECT_EQ(S.report.holonomy_valence_mismatches, 0);
    for (int v = 0; v < S.num_vertices(); ++v) {
      if (S.conn.vertex_on_boundary[v]) continue;
      EXPECT_EQ(S.vertex_kind[v], VertexKind::regular) << "vertex " << v;
      EXPECT_EQ(S.vertex_valence[v], 4) << "vertex " << v;
    }
    // the boundary corners of the disk are exactly its 4 corners
    int corners = 0;
    for (int v = 0; v < S.num_vertices(); ++v) corners += S.vertex_kind[v] == VertexKind::boundary_corner;
    EXPECT_EQ(corners, 4);
  }
}

TEST(Seamless, MissingUvsAndKeepGoing) {
  TriMesh m = seam_disk(2, 0);
  m.uvs.clear();
  std::string s = seamless_error(m, ExitCode::parametrization);
  EXPECT_NE(s.find("missing UVs"), std::string::npos) << s;

  TriMesh bad = seam_disk(4, 0, 0.05);
  bad.uvs[3 * 5 + 1].u += 0.01;
  SeamlessOptions keep;
  keep.keep_going = true;
  SeamlessMesh K = make_seamless_mesh(bad, keep);
  ASSERT_GE(K.defects.size(), 2u);
  EXPECT_NE(K.defects[0].message.find("not seamless"), std::string::npos);
  EXPECT_NE(K.defects[1].message.find("boundary not aligned"), std::string::npos);
}

TEST(Seamless, FeatureEdgeMustBeAnEdge) {
  TriMesh m = seam_disk(2, 0);
  m.feature_edges.push_back({0, 8});
  m.feature_line.push_back(17);
  try {
    make_seamless_mesh(m);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 17);
    EXPECT_NE(std::string(e.what()).find("feature edge 0-8"), std::string::npos);
  }
}

}  // namespace
}  // namespace tmq
