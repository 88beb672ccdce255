// Unit tests of the separatrix relaxation (tools/embed/separatrix_relax.h) on
// tmq-gen cubes: twisted round two cones (the surface sheared so that the
// straight separatrices make poor quads), and with its 12 edges as feature lines.
#include <gtest/gtest.h>

#include <string>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/embed_run.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/separatrix_relax.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

SeamlessMesh twisted_cube() {
  GenerateOptions o;
  o.family = Family::cube;
  o.params.n = 3;
  o.twist_cones = 2;
  return test::generated_mesh(o);
}

bool same_polyline(const LayoutArc& a, const LayoutArc& b) {
  if (a.polyline.size() != b.polyline.size()) return false;
  for (size_t i = 0; i < a.polyline.size(); ++i)
    if (a.polyline[i].face != b.polyline[i].face || a.polyline[i].bary != b.polyline[i].bary) return false;
  return true;
}

TEST(EmbedSeparatrixRelax, TheTwistedCubeGetsBetterQuadsWithTheSameLayout) {
  const SeamlessMesh m = twisted_cube();
  const TMesh t = test::igm_quantized(m);
  embed::QuadOptions qo;
  embed::EmbedOptions eo;
  eo.split_corners = true;
  const embed::EmbedRun before = embed::run_embed(t, m, eo, &qo);
  qo.relax_passes = 2;
  const embed::EmbedRun after = embed::run_embed(t, m, eo, &qo);
  const Layout &L0 = before.embedded.layout, &L1 = after.embedded.layout;
  ASSERT_GT(after.relax.passes_kept, 0);
  EXPECT_GT(after.relax.arcs_moved, 0);
  EXPECT_EQ(after.relax.msj_before, before.quad_stats.msj_avg);
  EXPECT_EQ(after.relax.msj_after, after.quad_stats.msj_avg);
  EXPECT_GT(after.quad_stats.msj_avg, before.quad_stats.msj_avg + 0.003)  // measured 0.9739 -> 0.9785
      << before.quad_stats.msj_avg << " -> " << after.quad_stats.msj_avg;
  EXPECT_EQ(after.quad_stats.k, before.quad_stats.k);
  EXPECT_GE(after.quad_stats.msj_min, before.quad_stats.msj_min);
  // the same layout: nodes, arcs between the same nodes, patches, every separatrix's d
  ASSERT_EQ(L1.nodes.size(), L0.nodes.size());
  ASSERT_EQ(L1.arcs.size(), L0.arcs.size());
  ASSERT_EQ(L1.patches.size(), L0.patches.size());
  ASSERT_EQ(L1.separatrices.size(), L0.separatrices.size());
  int moved = 0;
  for (size_t a = 0; a < L0.arcs.size(); ++a) {
    EXPECT_EQ(L1.arcs[a].from, L0.arcs[a].from);
    EXPECT_EQ(L1.arcs[a].to, L0.arcs[a].to);
    const auto &p0 = L0.arcs[a].polyline, &p1 = L1.arcs[a].polyline;
    EXPECT_NEAR(norm(p1.front().x - p0.front().x), 0, 1e-12);
    EXPECT_NEAR(norm(p1.back().x - p0.back().x), 0, 1e-12);
    moved += same_polyline(L0.arcs[a], L1.arcs[a]) ? 0 : 1;
  }
  EXPECT_GT(moved, 0);
  for (size_t s = 0; s < L0.separatrices.size(); ++s) EXPECT_EQ(L1.separatrices[s].d, L0.separatrices[s].d);
  EXPECT_NO_THROW(embed::check_homotopy(m, L1));
  EXPECT_EQ(L1.d_max(), L0.d_max());
  // the relaxed arcs still cut the surface into exactly the layout's patches
  EXPECT_NO_THROW(embed::split_mesh(m, L1, after.embedded.arc_curves));
  // same input, same output
  const embed::EmbedRun again = embed::run_embed(t, m, eo, &qo);
  EXPECT_EQ(again.quad_stats.msj_avg, after.quad_stats.msj_avg);
  for (size_t a = 0; a < L1.arcs.size(); ++a) EXPECT_TRUE(same_polyline(again.embedded.layout.arcs[a], L1.arcs[a]));
}

TEST(EmbedSeparatrixRelax, OneArcRedrawnRunsBetweenItsNodesInsideItsPatches) {
  const SeamlessMesh m = twisted_cube();
  const TMesh t = test::igm_quantized(m);
  embed::EmbedOptions eo;
  eo.split_corners = true;
  const embed::EmbedResult E = embed::embed_layout(t, m, eo);
  const embed::SplitMesh S = embed::split_mesh(m, E.layout, E.arc_curves);
  const embed::SplitCharts C = embed::split_charts(m, S);
  std::vector<embed::PatchParam> params;
  for (size_t p = 0; p < E.layout.patches.size(); ++p)
    params.push_back(embed::parametrize_patch(S, C, E.layout, static_cast<int>(p)));
  int redrawn = 0;
  for (size_t a = 0; a < E.layout.arcs.size(); ++a) {
    embed::ArcCurve c;
    std::string why;
    if (!embed::relax_arc(m, E.layout, S, params, E.arc_curves, static_cast<int>(a), 6, &c, &why)) {
      EXPECT_FALSE(why.empty());
      continue;
    }
    ++redrawn;
    ASSERT_EQ(c.segments.size() + 1, c.points.size());
    EXPECT_NEAR(norm(c.points.front().at.x - E.arc_curves[a].points.front().at.x), 0, 1e-12);
    EXPECT_NEAR(norm(c.points.back().at.x - E.arc_curves[a].points.back().at.x), 0, 1e-12);
    // every inner point on an input edge, strictly inside it
    for (size_t i = 1; i + 1 < c.points.size(); ++i) {
      EXPECT_EQ(c.points[i].kind, embed::CurvePoint::Kind::edge);
      EXPECT_GT(c.points[i].lambda, 0);
      EXPECT_LT(c.points[i].lambda, 1);
    }
    // the layout with this one arc redrawn still splits into its patches
    std::vector<embed::ArcCurve> curves = E.arc_curves;
    curves[a] = c;
    Layout L = E.layout;
    L.arcs[a].polyline.clear();
    for (const auto& p : c.points) L.arcs[a].polyline.push_back(p.at);
    EXPECT_NO_THROW(embed::split_mesh(m, L, curves)) << "arc " << a;
    EXPECT_NO_THROW(embed::check_homotopy(m, L)) << "arc " << a;
  }
  EXPECT_GT(redrawn, 0);
}

TEST(EmbedSeparatrixRelax, FeatureArcsStayWhereTheyAre) {
  const SeamlessMesh m = test::generated_mesh(Family::feature, 2);
  const TMesh t = test::igm_quantized(m);
  embed::EmbedOptions eo;
  eo.split_corners = true;
  const embed::EmbedResult E = embed::embed_layout(t, m, eo);
  const embed::SplitMesh S = embed::split_mesh(m, E.layout, E.arc_curves);
  const embed::SplitCharts C = embed::split_charts(m, S);
  std::vector<embed::PatchParam> params;
  for (size_t p = 0; p < E.layout.patches.size(); ++p)
    params.push_back(embed::parametrize_patch(S, C, E.layout, static_cast<int>(p)));
  int on_features = 0;
  for (size_t a = 0; a < E.layout.arcs.size(); ++a) {
    embed::ArcCurve c;
    std::string why;
    const bool moved = embed::relax_arc(m, E.layout, S, params, E.arc_curves, static_cast<int>(a), 4, &c, &why);
    if (why == "runs along a feature or boundary edge") ++on_features;
    bool feature = false;
    for (const embed::CurveSegment& g : E.arc_curves[a].segments)
      if (g.along_edge) {
        const int h = 3 * g.face + (g.to_corner == (g.from_corner + 1) % 3 ? g.from_corner : g.to_corner);
        feature = feature || m.edge_is_feature[m.conn.edge_of[h]];
      }
    if (feature) {
      EXPECT_FALSE(moved) << "arc " << a;
    }
  }
  EXPECT_GT(on_features, 0);
}

}  // namespace
}  // namespace tmq
