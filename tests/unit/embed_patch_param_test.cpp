// Unit tests of tmq-embed's patch maps and quad check (patch_param,
// quad_layout_param, quad_sampling, quad_pipeline) on hand-made one-patch disks: a rectangle of
// the parametrization embedded in 3D by a curved, non-isometric map, and one
// folded along a sharp crease.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/embed.h"
#include "tools/embed/patch_param.h"
#include "tools/embed/quad_layout_param.h"
#include "tools/embed/quad_mend.h"
#include "tools/embed/quad_pipeline.h"
#include "tools/metrics/quad_quality.h"
#include "tests/unit/gen_models.h"
#include "tests/unit/test_util.h"

namespace tmq {
namespace {

// The UV rectangle [0, W] x [0, H] on a grid of step 1/n (squares split along
// alternating diagonals; parity 1: the square at the origin along (0,0)-(1,1)),
// each vertex placed in 3D at f(u, v).
SeamlessMesh rectangle(int W, int H, int n, const std::function<Vec3(double, double)>& f, int parity = 0) {
  TriMesh m;
  m.source = "test";
  const int nu = W * n + 1, nv = H * n + 1;
  auto id = [&](int i, int j) { return i * nv + j; };
  std::vector<Vec2> uv;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const Vec2 p{static_cast<double>(i) / n, static_cast<double>(j) / n};
      uv.push_back(p);
      m.positions.push_back(f(p.u, p.v));
    }
  auto tri = [&](int a, int b, int c) {
    m.faces.push_back({a, b, c});
    for (int v : {a, b, c}) m.uvs.push_back(uv[v]);
  };
  for (int i = 0; i + 1 < nu; ++i)
    for (int j = 0; j + 1 < nv; ++j) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j + parity) % 2) tri(a, b, c), tri(a, c, d);
      else tri(a, b, d), tri(b, c, d);
    }
  return make_seamless_mesh(std::move(m));
}

embed::EmbedResult one_patch_layout(const SeamlessMesh& m) {
  TMesh t = test::igm_quantized(m);
  embed::EmbedResult r = embed::embed_layout(t, m, {});
  EXPECT_EQ(r.layout.patches.size(), 1u);
  return r;
}

TEST(EmbedPatchParam, AChartRectangleMapsAffinelyHoweverCurvedItsEmbedding) {
  // strongly non-isometric (stretch 1..4 along u, 1..2.5 along v) and curved
  SeamlessMesh m = rectangle(3, 1, 4, [](double u, double v) {
    return Vec3{u + 0.5 * u * u, v * (1 + 0.5 * u), 0.6 * std::sin(2 * u) * (1 + v)};
  });
  embed::EmbedResult r = one_patch_layout(m);
  ASSERT_EQ(r.layout.patches.size(), 1u);
  const auto& P = r.layout.patches[0];
  ASSERT_EQ(P.width * P.height, 3);
  // 4 samples per unit: every sample of the map that is the chart's affine map
  // is a mesh vertex (a map by 3D lengths and angles puts them elsewhere)
  embed::QuadOptions qo;
  qo.target_quads = 48;
  qo.optimize_param = false;  // the patch's own map (the optimized one is not the chart's: below)
  embed::QuadStats st;
  embed::QuadOutputs q = embed::make_quad_mesh(m, r, qo, &st);
  ASSERT_EQ(st.k, 4);
  double worst = 0;
  for (const Vec3& x : q.quads.positions) {
    double best = 1e300;
    for (const Vec3& y : m.mesh.positions) best = std::min(best, norm(x - y));
    worst = std::max(worst, best);
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(st.msj_min, 0);
  EXPECT_EQ(st.flipped_triangles, 0);
  // and directly: the patch map is the chart's position (up to the translation
  // putting the patch's first corner at the origin)
  embed::SplitCharts charts = embed::split_charts(m, q.split);
  embed::PatchParam pp = embed::parametrize_patch(q.split, charts, r.layout, 0);
  Vec2 o{1e300, 1e300};
  for (const auto& c : pp.tri_chart)
    for (const Vec2& x : c) o = {std::min(o.u, x.u), std::min(o.v, x.v)};
  for (size_t t = 0; t < pp.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec2 d = pp.uv[pp.tris[t][k]] - (pp.tri_chart[t][k] - o);
      EXPECT_LT(std::hypot(d.u, d.v), 1e-9) << "triangle " << t << " corner " << k;
    }
}

TEST(EmbedPatchParam, AFlatQuadNextToASharpCreaseIsNotInverted) {
  // folded by 120 degrees along u = 1.5 (a 60 degree wedge), quad samples on the crease
  const double th = 2 * M_PI / 3;
  SeamlessMesh m = rectangle(3, 1, 2, [&](double u, double v) {
    if (u <= 1.5) return Vec3{u, v, 0};
    return Vec3{1.5 + (u - 1.5) * std::cos(th), v, (u - 1.5) * std::sin(th)};
  });
  embed::EmbedResult r = one_patch_layout(m);
  for (long target : {12L, 48L}) {
    embed::QuadOptions qo;
    qo.target_quads = target;
    embed::QuadStats st;
    try {
      embed::QuadOutputs q = embed::make_quad_mesh(m, r, qo, &st);
      // every quad is a planar rectangle on one side of the crease
      EXPECT_NEAR(st.msj_min, 1, 1e-9) << "k " << st.k;
      EXPECT_NEAR(st.msj_avg, 1, 1e-9) << "k " << st.k;
    } catch (const AlgorithmError& e) {
      ADD_FAILURE() << "target " << target << ": " << e.what();
    }
  }
}

TEST(EmbedPatchParam, AnInvertedCoarseQuadRaisesTheResolution) {
  // a unit square rolled into 300 degrees of a cylinder: its one quad at one
  // sample per unit is the chord rectangle, facing against the surface under
  // its corners; at two per unit each quad spans 150 degrees and is fine
  const double phi = 300 * M_PI / 180, R = 1 / phi;
  SeamlessMesh m = rectangle(1, 1, 12, [&](double u, double v) {
    return Vec3{R * std::sin(phi * u), v, R * (1 - std::cos(phi * u))};
  });
  embed::EmbedResult r = one_patch_layout(m);
  ASSERT_EQ(r.layout.patches[0].width * r.layout.patches[0].height, 1);
  embed::QuadOptions qo;
  qo.target_quads = 1;
  embed::QuadStats st;
  embed::QuadOutputs q = embed::make_quad_mesh(m, r, qo, &st);
  EXPECT_EQ(st.k_asked, 1);
  EXPECT_EQ(st.k, 2);
  EXPECT_EQ(q.quads.quads.size(), 4u);
  EXPECT_GT(st.msj_min, 0);
  EXPECT_NE(st.raised_because.find("quad 0 of patch 0 (cell (0, 0) of its 1 x 1 grid) is inverted"), std::string::npos)
      << st.raised_because;
  // asked for directly, no raise
  qo.target_quads = 4;
  embed::make_quad_mesh(m, r, qo, &st);
  EXPECT_EQ(st.k_asked, 2);
  EXPECT_EQ(st.k, 2);
  EXPECT_TRUE(st.raised_because.empty());
}

TEST(EmbedPatchParam, AReflexCornerIsRefusedNamingItsAngle) {
  // a corner of 270 degrees on the surface: a cone-free disk whose corner at
  // the origin is opened up to 3/2 pi (the chart's angles times 3; two
  // triangles of 135 degrees there)
  SeamlessMesh m = rectangle(2, 2, 4, [](double u, double v) {
    const double r = std::hypot(u, v), a = std::atan2(v, u) * 3;
    return Vec3{r * std::cos(a), r * std::sin(a), 0};
  }, 1);
  embed::EmbedResult r = one_patch_layout(m);
  const Error e = test::catch_error([&] { embed::make_quad_mesh(m, r, {}); });
  EXPECT_EQ(e.code(), ExitCode::algorithm);
  const std::string w = e.what();
  EXPECT_NE(w.find("is inverted"), std::string::npos) << w;
  EXPECT_NE(w.find("node 0 (corner, valence 1) spans 270 degrees on the surface (90 in the parametrization)"),
            std::string::npos) << w;
  EXPECT_NE(w.find("the parametrization's distortion"), std::string::npos) << w;
}

// The unit square folded by phi along the line x - y = c (mesh edges for n = 10, c = 0.3: the
// squares there are split along (0,0)-(1,1)): the part x - y > c turned about the line.
Vec3 folded_square(double u, double v, double c, double phi) {
  const Vec3 p{u, v, 0}, o{c, 0, 0}, d{M_SQRT1_2, M_SQRT1_2, 0};
  if (u - v <= c) return p;
  const Vec3 r = p - o;
  const Vec3 rot = std::cos(phi) * r + std::sin(phi) * cross(d, r) + (dot(d, r) * (1 - std::cos(phi))) * d;
  return o + rot;
}

// distance of x from the folded square (its two flat halves)
double off_folded_square(Vec3 x, double c, double phi) {
  const Vec3 o{c, 0, 0}, d{M_SQRT1_2, M_SQRT1_2, 0};
  // flat half: z = 0, x - y <= c; the other: the image of the half x - y >= c
  const double flat = std::fabs(x.z) + std::max(0.0, (x.x - x.y) - c);
  const Vec3 r = x - o;  // turn back by -phi
  const Vec3 back = std::cos(-phi) * r + std::sin(-phi) * cross(d, r) + (dot(d, r) * (1 - std::cos(-phi))) * d;
  const Vec3 y = o + back;
  const double other = std::fabs(y.z) + std::max(0.0, c - (y.x - y.y));
  return std::min(flat, other);
}

TEST(EmbedQuadMend, AQuadWhoseCornerASharpCreaseCutsOffIsMendedOnTheSurface) {
  // folded by 160 degrees (a 20 degree wedge) along x - y = 0.3, oblique to the quad grid: at two
  // quads per unit the crease cuts the corner (1, 0) off quad (1, 0), which is inverted as
  // sampled (a crease cutting a corner off is inverted at every resolution, see quad_mend.h)
  const double c = 0.3, phi = 160 * M_PI / 180;
  SeamlessMesh m = rectangle(1, 1, 10, [&](double u, double v) { return folded_square(u, v, c, phi); });
  embed::EmbedResult r = one_patch_layout(m);
  ASSERT_EQ(r.layout.patches[0].width * r.layout.patches[0].height, 1);
  embed::SplitMesh split = embed::split_mesh(m, r.layout, r.arc_curves);
  embed::SplitCharts charts = embed::split_charts(m, split);
  std::vector<embed::PatchParam> params{embed::parametrize_patch(split, charts, r.layout, 0)};
  embed::QuadMesh q = embed::sample_quads(m, r.layout, split, charts, params, 2);
  ASSERT_EQ(q.quads.size(), 4u);
  int inverted = 0;
  for (double s : q.min_scaled_jacobian) inverted += s > 0 ? 0 : 1;
  EXPECT_GE(inverted, 1);
  const std::vector<Vec3> before = q.positions;
  const embed::MendStats ms = embed::mend_quads(q, m, r.layout, split, charts, params);
  EXPECT_EQ(ms.inverted_before, inverted);
  EXPECT_GE(ms.moved_vertices, 1);
  for (size_t i = 0; i < q.quads.size(); ++i) {
    EXPECT_GT(q.min_scaled_jacobian[i], 0) << "quad " << i;
    // and as tmq-metrics measures it, from the positions alone
    std::array<Vec3, 4> x;
    for (int k = 0; k < 4; ++k) x[k] = q.positions[q.quads[i][k]];
    EXPECT_GT(quad_min_scaled_jacobian(x), 0) << "quad " << i;
  }
  // nodes stay; every vertex is on the surface; the connectivity is the sampled one
  for (size_t n = 0; n < r.layout.nodes.size(); ++n) EXPECT_EQ(norm(q.positions[n] - before[n]), 0) << "node " << n;
  for (const Vec3& x : q.positions) EXPECT_LT(off_folded_square(x, c, phi), 1e-9);
  // the whole step (sample, mend, check) at the asked resolution, deterministic
  embed::QuadOptions qo;
  qo.target_quads = 4;
  embed::QuadStats st;
  embed::QuadOutputs a = embed::make_quad_mesh(m, r, qo, &st);
  EXPECT_EQ(st.k, 2);
  EXPECT_EQ(st.inverted_sampled, inverted);
  EXPECT_GE(st.mended_vertices, 1);
  EXPECT_GT(st.msj_min, 0);
  embed::QuadOutputs b = embed::make_quad_mesh(m, r, qo, nullptr);
  ASSERT_EQ(a.quads.positions.size(), b.quads.positions.size());
  for (size_t i = 0; i < a.quads.positions.size(); ++i) EXPECT_EQ(norm(a.quads.positions[i] - b.quads.positions[i]), 0);
}

TEST(EmbedQuadMend, NodesNeverMoveSoAOneQuadPatchOverTheCreaseRaisesTheResolution) {
  // the same fold at one quad per unit: its one quad has only nodes for corners
  const double c = 0.3, phi = 160 * M_PI / 180;
  SeamlessMesh m = rectangle(1, 1, 10, [&](double u, double v) { return folded_square(u, v, c, phi); });
  embed::EmbedResult r = one_patch_layout(m);
  embed::QuadOptions qo;
  qo.target_quads = 1;
  embed::QuadStats st;
  embed::make_quad_mesh(m, r, qo, &st);
  EXPECT_EQ(st.k_asked, 1);
  EXPECT_EQ(st.k, 2);
  EXPECT_NE(st.raised_because.find("the surface under it folds"), std::string::npos) << st.raised_because;
  EXPECT_GT(st.msj_min, 0);
}

// A flat 2 x 1 rectangle of the surface whose chart spreads its lower side
// unevenly: the chart's map bends the quads, the optimized one is the surface's
// own (conformal, Dirichlet energy 2 W H, the least any map onto the rectangle
// has), so its quads are the surface's squares.
SeamlessMesh uneven_chart_rectangle() {
  return rectangle(2, 1, 6, [](double u, double v) { return Vec3{u + 0.3 * std::sin(M_PI * u) * (1 - v), v, 0}; });
}

TEST(EmbedLayoutParam, AnUnevenChartOnAFlatRectangleGivesItsSquares) {
  SeamlessMesh m = uneven_chart_rectangle();
  embed::EmbedResult r = one_patch_layout(m);
  ASSERT_EQ(r.layout.patches.size(), 1u);
  embed::QuadOptions qo;
  qo.target_quads = 32;  // k = 4
  embed::QuadStats chart, layout;
  qo.optimize_param = false;
  embed::make_quad_mesh(m, r, qo, &chart);
  qo.optimize_param = true;
  embed::QuadOutputs q = embed::make_quad_mesh(m, r, qo, &layout);
  ASSERT_EQ(layout.k, 4);
  EXPECT_LT(chart.msj_avg, 0.97) << chart.msj_min;
  EXPECT_GT(layout.msj_min, 1 - 1e-6);
  EXPECT_EQ(layout.flipped_triangles, 0);
  EXPECT_EQ(layout.param_arcs_blended, 0);
  // every quad vertex where the surface's grid of step 1/4 has it
  for (const Vec3& x : q.quads.positions) {
    EXPECT_NEAR(x.x * 4, std::round(x.x * 4), 1e-6);
    EXPECT_NEAR(x.y * 4, std::round(x.y * 4), 1e-6);
  }
}

TEST(EmbedLayoutParam, NoTriangleFlipsAndEveryArcKeepsItsOrder) {
  // curved, strongly non-isometric, with an uneven chart: the cotangent weights of its
  // triangles are far from the chart's
  SeamlessMesh m = rectangle(3, 2, 4, [](double u, double v) {
    const double x = u + 0.25 * std::sin(M_PI * u) * (2 - v);
    return Vec3{x + 0.4 * x * x, v * (1 + 0.6 * u), 0.8 * std::sin(2 * u) * (1 + v)};
  }, 1);
  embed::EmbedResult r = one_patch_layout(m);
  ASSERT_EQ(r.layout.patches.size(), 1u);
  embed::QuadOptions qo;
  qo.target_quads = 200;
  embed::QuadStats st;
  embed::QuadOutputs q = embed::make_quad_mesh(m, r, qo, &st);
  EXPECT_GT(st.msj_min, 0);
  EXPECT_EQ(st.flipped_triangles, 0);
  EXPECT_GT(st.param_unknowns, 0);
  // the maps themselves: every triangle positive, every arc's parameter increasing
  embed::SplitCharts charts = embed::split_charts(m, q.split);
  std::vector<embed::PatchParam> params{embed::parametrize_patch(q.split, charts, r.layout, 0, false)};
  embed::LayoutParamStats ls;
  embed::optimize_layout_param(q.split, charts, r.layout, params, &ls);
  for (const auto& t : params[0].tris)
    EXPECT_GT(cross(params[0].uv[t[1]] - params[0].uv[t[0]], params[0].uv[t[2]] - params[0].uv[t[0]]), 0);
  for (size_t a = 0; a < charts.arc_length.size(); ++a) {
    const auto& acc = charts.arc_length[a];
    const auto& vs = q.split.arc_vertices[a];
    EXPECT_EQ(acc.front(), 0);
    EXPECT_EQ(acc.back(), 1);
    for (size_t j = 1; j < acc.size(); ++j)
      if (vs[j] != vs[j - 1]) {
        EXPECT_GT(acc[j], acc[j - 1]) << "arc " << a << " point " << j;
      }
  }
}

TEST(EmbedLayoutParam, ATriangleTheSolveWouldFlipIsNeverFlipped) {
  // a flat band sheared hard back and forth: obtuse triangles, negative cotangent weights, and
  // the solve's map folds there; the patch is mapped again and moved only as far as it stays positive
  SeamlessMesh m = rectangle(2, 2, 5, [](double u, double v) {
    const double b = std::clamp(v - 0.8, 0.0, 0.4);
    return Vec3{u + (b < 0.2 ? 4 * b : 4 * (0.4 - b)), v, 0};
  });
  embed::EmbedResult r = one_patch_layout(m);
  ASSERT_EQ(r.layout.patches.size(), 1u);
  embed::QuadOptions qo;
  qo.target_quads = 100;
  embed::QuadStats st;
  embed::QuadOutputs q = embed::make_quad_mesh(m, r, qo, &st);
  EXPECT_EQ(st.param_patches_blended, 1);
  EXPECT_EQ(st.flipped_triangles, 0);
  EXPECT_GT(st.msj_min, 0);
  embed::SplitCharts charts = embed::split_charts(m, q.split);
  std::vector<embed::PatchParam> params{embed::parametrize_patch(q.split, charts, r.layout, 0, false)};
  embed::LayoutParamStats ls;
  embed::optimize_layout_param(q.split, charts, r.layout, params, &ls);
  EXPECT_EQ(ls.patches_blended, 1);
  for (const auto& t : params[0].tris)
    EXPECT_GT(cross(params[0].uv[t[1]] - params[0].uv[t[0]], params[0].uv[t[2]] - params[0].uv[t[0]]), 0);
}

}  // namespace
}  // namespace tmq
