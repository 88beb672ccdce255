// tmq-gen: strips, widths, chart layout and the generated seamless maps
// (exactly seamless, flip-free, strip widths consistent, deterministic).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "formats/seamless.h"
#include "tools/gen/generate.h"
#include "tools/gen/quad_param.h"
#include "tools/gen/quad_strips.h"

namespace tmq {
namespace {

int strips_of(Family f, int n) {
  const QuadMesh m = build_family(f, {n, 1});
  return find_quad_strips(m, build_quad_topology(m)).num_strips;
}

TEST(GenStrips, CountsOfSimpleFamilies) {
  EXPECT_EQ(strips_of(Family::cube, 1), 3);
  EXPECT_EQ(strips_of(Family::cube, 5), 15);      // 3 directions x n loops
  EXPECT_EQ(strips_of(Family::torus, 8), 8 + 4);  // n around the ring + n/2 around the tube
  EXPECT_EQ(strips_of(Family::disk, 3), 4 * 3);   // L of 3 blocks: 4 families of n strips
  EXPECT_EQ(strips_of(Family::box, 2), 2 + 2 + 2);
}

TEST(GenStrips, WidthsUnitAndRandom) {
  const std::vector<double> u = strip_widths(50, WidthMode::unit, 3);
  for (double w : u) EXPECT_EQ(w, 1.0);
  const std::vector<double> a = strip_widths(200, WidthMode::random, 3);
  const std::vector<double> b = strip_widths(200, WidthMode::random, 3);
  const std::vector<double> c = strip_widths(200, WidthMode::random, 4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  bool low = false, high = false;
  for (double w : a) {
    EXPECT_GE(w, 0.5);
    EXPECT_LE(w, 2.0);
    EXPECT_EQ(w * 64, std::floor(w * 64));  // k/64 exactly
    low |= w < 0.75;
    high |= w > 1.75;
  }
  EXPECT_TRUE(low && high);  // the range is actually used
  // Portable: the values for seed 3 are pinned (computed independently with a
  // Python SplitMix64 + rejection sampling), whatever the standard library.
  EXPECT_EQ(strip_widths(5, WidthMode::random, 3),
            (std::vector<double>{1.34375, 1.125, 1.359375, 0.5, 0.984375}));
}

double signed_area(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a) / 2; }

// The corner of vertex v in face f.
// The halfedge (3f + corner) of face f starting at vertex v, or -1.
int halfedge_at(const TriMesh& m, int f, int v) {
  const int k = corner_of(m, f, v);
  return k < 0 ? -1 : 3 * f + k;
}

class GenMap : public ::testing::TestWithParam<std::tuple<Family, WidthMode>> {};

TEST_P(GenMap, ExactlySeamlessFlipFreeAndConsistentWidths) {
  const auto [family, widths] = GetParam();
  GenerateOptions o;
  o.family = family;
  o.params = size_params(family, Size::small);
  o.widths = widths;
  o.seed = 11;
  SCOPED_TRACE(describe_options(o));
  const GenerateResult r = generate(o);
  const TriMesh& m = r.mesh;
  ASSERT_EQ(m.uvs.size(), 3 * m.faces.size());
  const Connectivity conn = build_connectivity(m);

  // Flip-free: every UV triangle has positive area.
  for (int f = 0; f < m.num_faces(); ++f)
    EXPECT_GT(signed_area(m.uvs[3 * f], m.uvs[3 * f + 1], m.uvs[3 * f + 2]), 0) << "face " << f;

  // Exactly seamless: across every interior edge there is a quarter-turn
  // rotation r and a translation t mapping both ends exactly (== in double).
  int cut_edges = 0;
  for (int h = 0; h < 3 * m.num_faces(); ++h) {
    const int g = conn.twin[h];
    if (g < 0 || g < h) continue;
    const int a = m.faces[h / 3][h % 3], b = m.faces[h / 3][(h % 3 + 1) % 3];
    const Vec2 pa = m.uvs[halfedge_at(m, h / 3, a)], pb = m.uvs[halfedge_at(m, h / 3, b)];
    const Vec2 qa = m.uvs[halfedge_at(m, g / 3, a)], qb = m.uvs[halfedge_at(m, g / 3, b)];
    int rot = 0;
    while (rot < 4 && !(rotate(pb - pa, rot) == qb - qa)) ++rot;
    ASSERT_LT(rot, 4) << "edge " << a << "-" << b << " has no exact transition";
    EXPECT_EQ(qa - rotate(pa, rot), qb - rotate(pb, rot));
    if (!(pa == qa && pb == qb)) ++cut_edges;
    // Boundary and feature edges are iso-lines (checked below); every quad
    // edge is axis-aligned in its chart.
  }
  const bool has_cones = !r.stats.cones.interior_cones.empty();
  if (has_cones) {
    EXPECT_GT(cut_edges, 0);
  }

  // Strip width consistency, per quad (faces 2q, 2q+1 = (a,b,c), (a,c,d)).
  std::vector<double> strip_width;  // reconstructed from the UVs
  for (int q = 0; q < m.num_faces() / 2; ++q) {
    const Vec2 A = m.uvs[6 * q], B = m.uvs[6 * q + 1], C = m.uvs[6 * q + 2],
               D = m.uvs[6 * q + 5];
    EXPECT_EQ(m.uvs[6 * q + 3], A);
    EXPECT_EQ(m.uvs[6 * q + 4], C);
    // A rectangle: opposite sides equal, sides axis-aligned.
    EXPECT_EQ(B - A, C - D);
    EXPECT_EQ(D - A, C - B);
    EXPECT_TRUE((B - A).u == 0 || (B - A).v == 0);
    EXPECT_TRUE((D - A).u == 0 || (D - A).v == 0);
    EXPECT_EQ(dot(B - A, D - A), 0);
    const double w = norm(B - A), hgt = norm(D - A);
    if (widths == WidthMode::unit) {
      EXPECT_EQ(w, 1);
      EXPECT_EQ(hgt, 1);
    } else {
      EXPECT_GE(w, 0.5);
      EXPECT_LE(w, 2);
      EXPECT_EQ(w * 64, std::floor(w * 64));
    }
  }
  // Both sides of an edge see the same length (the strip's width).
  for (int h = 0; h < 3 * m.num_faces(); ++h) {
    const int g = conn.twin[h];
    if (g < 0) continue;
    const Vec2 d1 = m.uvs[next_halfedge(h)] - m.uvs[h];
    const Vec2 d2 = m.uvs[next_halfedge(g)] - m.uvs[g];
    EXPECT_EQ(dot(d1, d1), dot(d2, d2));
  }
  // Integer-grid map: every coordinate an integer.
  if (widths == WidthMode::unit)
    for (const Vec2& p : m.uvs) {
      EXPECT_EQ(p.u, std::round(p.u));
      EXPECT_EQ(p.v, std::round(p.v));
    }
  // Boundary edges and feature edges are iso-lines.
  for (int h = 0; h < 3 * m.num_faces(); ++h)
    if (conn.twin[h] < 0) {
      const Vec2 d = m.uvs[next_halfedge(h)] - m.uvs[h];
      EXPECT_TRUE(d.u == 0 || d.v == 0) << "boundary halfedge " << h;
    }
  for (const auto& fe : m.feature_edges) {
    bool found = false;
    for (int f = 0; f < m.num_faces() && !found; ++f) {
      const int ca = halfedge_at(m, f, fe[0]), cb = halfedge_at(m, f, fe[1]);
      if (ca < 0 || cb < 0) continue;
      found = true;
      const Vec2 d = m.uvs[cb] - m.uvs[ca];
      EXPECT_TRUE(d.u == 0 || d.v == 0) << "feature edge " << fe[0] << "-" << fe[1];
    }
    EXPECT_TRUE(found) << "feature edge " << fe[0] << "-" << fe[1] << " is not a mesh edge";
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, GenMap,
    ::testing::Combine(::testing::Values(Family::cube, Family::torus, Family::icosa,
                                         Family::genus2, Family::box, Family::disk,
                                         Family::feature, Family::sphere, Family::pillow,
                                         Family::slit, Family::cones),
                       ::testing::Values(WidthMode::unit, WidthMode::random)),
    [](const ::testing::TestParamInfo<GenMap::ParamType>& info) {
      return std::string(family_name(std::get<0>(info.param))) +
             (std::get<1>(info.param) == WidthMode::unit ? "_unit" : "_random");
    });

TEST(GenGenerate, DeterministicBySeed) {
  GenerateOptions o;
  o.family = Family::genus2;
  o.params = {2, 1};
  o.widths = WidthMode::random;
  o.seed = 5;
  const GenerateResult a = generate(o), b = generate(o);
  EXPECT_EQ(a.mesh.uvs, b.mesh.uvs);
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.faces, b.mesh.faces);
  o.seed = 6;
  const GenerateResult c = generate(o);
  EXPECT_EQ(a.mesh.faces, c.mesh.faces);
  EXPECT_NE(a.mesh.uvs, c.mesh.uvs);
}

TEST(GenGenerate, StatsAndDescriptions) {
  GenerateOptions o;
  o.family = Family::icosa;
  o.params = {1, 1};
  const GenerateResult r = generate(o);
  EXPECT_EQ(r.stats.num_quads, 60);
  EXPECT_EQ(r.stats.num_triangles, 120);
  EXPECT_EQ(r.stats.num_vertices, 62);
  EXPECT_EQ(r.stats.num_edges, 120);
  EXPECT_EQ(r.stats.euler_characteristic, 2);
  EXPECT_EQ(format_histogram(r.stats.cones.interior_cones), "3:20 5:12");
  EXPECT_EQ(describe_options(o), "icosa n=1 sub=1 widths=unit");
  EXPECT_NE(describe_stats(r.stats).find("cones by valence: 3:20 5:12"), std::string::npos);
}

// --zero-strips: strips of width 0 give zero-area (never folded) UV triangles,
// the map stays exactly seamless (make_seamless_mesh moves nothing) with the
// family's cones, and the choice is deterministic by seed.
TEST(GenGenerate, ZeroStrips) {
  for (Family f : {Family::cube, Family::icosa, Family::genus2, Family::sphere, Family::pillow}) {
    for (WidthMode w : {WidthMode::unit, WidthMode::random}) {
      GenerateOptions o;
      o.family = f;
      o.params = size_params(f, Size::small);
      o.widths = w;
      o.seed = 5;
      o.zero_strips = 3;
      SCOPED_TRACE(describe_options(o));
      const GenerateResult r = generate(o);
      EXPECT_GE(r.stats.num_zero_strips, 1);
      EXPECT_LE(r.stats.num_zero_strips, 3);
      EXPECT_EQ(r.stats.min_width, 0);
      int zero = 0;
      for (int k = 0; k < r.mesh.num_faces(); ++k) {
        const double a = signed_area(r.mesh.uvs[3 * k], r.mesh.uvs[3 * k + 1], r.mesh.uvs[3 * k + 2]);
        EXPECT_GE(a, 0) << "face " << k;
        zero += a == 0;
      }
      EXPECT_GT(zero, 0);
      TriMesh m = r.mesh;
      m.source = "gen";
      const SeamlessMesh S = make_seamless_mesh(std::move(m));
      EXPECT_EQ(S.report.num_degenerate_faces, zero);
      EXPECT_EQ(S.report.max_uv_displacement, 0);
      std::map<int, int> cones;
      for (int v = 0; v < S.num_vertices(); ++v)
        if (S.vertex_kind[v] == VertexKind::cone) ++cones[S.vertex_valence[v]];
      EXPECT_EQ(cones, r.stats.cones.interior_cones);
      GenerateOptions o2 = o;
      EXPECT_EQ(generate(o2).mesh.uvs, r.mesh.uvs);
    }
  }
  // the description names the option
  GenerateOptions o;
  o.zero_strips = 2;
  EXPECT_EQ(describe_options(o), "cube n=1 sub=1 widths=unit zero-strips=2 seed=1");
}

// --hair-strips: strips of width 2^-21 (cones a hair off each other's iso-lines, as float-rounded
// integer-grid maps have them): every UV triangle of positive area, exactly seamless, the family's
// cones, the hair strips where the zero strips would be; not together with --zero-strips.
TEST(GenGenerate, HairStrips) {
  for (Family f : {Family::cube, Family::icosa, Family::cones}) {
    GenerateOptions o;
    o.family = f;
    o.params = size_params(f, Size::small);
    o.seed = 3;
    o.hair_strips = 2;
    SCOPED_TRACE(describe_options(o));
    const GenerateResult r = generate(o);
    EXPECT_GE(r.stats.num_hair_strips, 1);
    EXPECT_LE(r.stats.num_hair_strips, 2);
    EXPECT_EQ(r.stats.num_zero_strips, 0);
    EXPECT_EQ(r.stats.min_width, kHairWidth);
    EXPECT_EQ(r.stats.max_width, 1);
    for (int k = 0; k < r.mesh.num_faces(); ++k)
      EXPECT_GT(signed_area(r.mesh.uvs[3 * k], r.mesh.uvs[3 * k + 1], r.mesh.uvs[3 * k + 2]), 0) << "face " << k;
    TriMesh m = r.mesh;
    m.source = "gen";
    const SeamlessMesh S = make_seamless_mesh(std::move(m));
    EXPECT_EQ(S.report.num_degenerate_faces, 0);
    EXPECT_EQ(S.report.max_uv_displacement, 0);
    std::map<int, int> cones;
    for (int v = 0; v < S.num_vertices(); ++v)
      if (S.vertex_kind[v] == VertexKind::cone) ++cones[S.vertex_valence[v]];
    EXPECT_EQ(cones, r.stats.cones.interior_cones);
    // the strips the zero strips take, with their hair width instead of 0
    GenerateOptions z = o;
    z.hair_strips = 0;
    z.zero_strips = 2;
    const GenerateResult rz = generate(z);
    EXPECT_EQ(rz.stats.num_zero_strips, r.stats.num_hair_strips);
    ASSERT_EQ(rz.mesh.uvs.size(), r.mesh.uvs.size());
    // both: a usage error
    GenerateOptions both = o;
    both.zero_strips = 1;
    EXPECT_THROW(generate(both), UsageError);
  }
  GenerateOptions o;
  o.hair_strips = 1;
  EXPECT_EQ(describe_options(o), "cube n=1 sub=1 widths=unit hair-strips=1 seed=1");
}

// fold: valence-1 and valence-2 cones (triangles, not quads), exact.
TEST(GenGenerate, FoldHasValenceOneAndTwoCones) {
  for (int n : {1, 2, 5}) {
    GenerateOptions o;
    o.family = Family::fold;
    o.params = {n, 1};
    SCOPED_TRACE(describe_options(o));
    const GenerateResult r = generate(o);
    EXPECT_EQ(r.stats.num_triangles, predicted_triangles(Family::fold, o.params));
    EXPECT_EQ(format_histogram(r.stats.cones.interior_cones), "1:2 2:1");
    EXPECT_EQ(r.stats.euler_characteristic, 2);
    for (int k = 0; k < r.mesh.num_faces(); ++k)
      EXPECT_GT(signed_area(r.mesh.uvs[3 * k], r.mesh.uvs[3 * k + 1], r.mesh.uvs[3 * k + 2]), 0);
    for (const Vec2& p : r.mesh.uvs) {
      EXPECT_EQ(p.u, std::round(p.u));
      EXPECT_EQ(p.v, std::round(p.v));
    }
  }
  GenerateOptions bad;
  bad.family = Family::fold;
  bad.params = {2, 2};
  EXPECT_THROW(generate(bad), UsageError);
  EXPECT_THROW(build_family(Family::fold, {2, 1}), UsageError);
}

TEST(GenLayout, RefusesNonRectangularLengths) {
  QuadMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.quads = {{0, 1, 2, 3}};
  const QuadTopology t = build_quad_topology(m);
  std::vector<double> len(t.num_edges(), 1.0);
  len[t.edge_of[0]] = 2.0;  // opposite edge keeps 1
  EXPECT_THROW(layout_quad_charts(m, t, len), AlgorithmError);
}

}  // namespace
}  // namespace tmq
