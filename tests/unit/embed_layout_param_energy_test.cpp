// The weighted energy of the layout's optimized map (quad_layout_param.h): per triangle
// s |grad u|^2 + |grad v|^2 / s, from the patch's aspect and reweighted, kept by make_quad_mesh
// only where its quads at the asked resolution beat the plain Dirichlet map's (quad_pipeline.h).
#include <gtest/gtest.h>

#include "tests/unit/gen_models.h"
#include "tools/embed/embed.h"
#include "tools/embed/embed_run.h"
#include "formats/errors.h"
#include "tools/embed/quad_layout_param.h"
#include "tools/embed/quad_pipeline.h"

namespace tmq {
namespace {

struct Both {
  embed::QuadStats plain, weighted;
  embed::QuadOutputs plain_q, weighted_q;
};

// tmq-embed's run (its corner moves included) with the default energy and with the plain one
Both both_maps(const SeamlessMesh& m, const TMesh& t) {
  embed::EmbedOptions opt;
  opt.split_corners = true;
  embed::QuadOptions qo;
  Both b;
  embed::EmbedRun w = embed::run_embed(t, m, opt, &qo);
  b.weighted = w.quad_stats, b.weighted_q = std::move(w.quads);
  qo.param_energy = {false, 0};
  embed::EmbedRun p = embed::run_embed(t, m, opt, &qo);
  b.plain = p.quad_stats, b.plain_q = std::move(p.quads);
  return b;
}

TEST(EmbedLayoutParamEnergy, TheWeightedMapStraightensTheTracedIcosasGrid) {
  const test::TracedModel icosa = test::traced_icosa();
  const Both b = both_maps(icosa.mesh, icosa.t);
  EXPECT_EQ(b.plain.param_weighted_kept, -1);  // not asked
  EXPECT_EQ(b.plain.param_reweights, 0);
  ASSERT_EQ(b.weighted.param_weighted_kept, 1);
  EXPECT_EQ(b.weighted.param_reweights, 1);
  EXPECT_EQ(b.weighted.k, b.plain.k);
  EXPECT_EQ(b.weighted.quads, b.plain.quads);
  // measured: MSJ_avg 0.9708 -> 0.9724 at k = 1 (540 quads), the same minimum
  EXPECT_GT(b.weighted.msj_avg, b.plain.msj_avg + 0.001);
  EXPECT_GE(b.weighted.msj_min, embed::kWeightedMinShare * b.plain.msj_min);
  EXPECT_EQ(b.weighted.flipped_triangles, 0);
}

TEST(EmbedLayoutParamEnergy, WhereItsQuadsAreWorseThePlainMapIsKept) {
  // two cones twisted (a patch corner at each spans about 240 degrees on the surface): the
  // weights bunch the samples of an arc next to such a corner (measured: msj_min 0.237 -> 0.008)
  GenerateOptions o;
  o.family = Family::cube;
  o.params = size_params(Family::cube, Size::small);  // tmq-gen cube --twist-cones 2
  o.twist_cones = 2;
  const SeamlessMesh m = test::generated_mesh(o);
  TMesh t = test::igm_quantized(m);
  const Both b = both_maps(m, t);
  EXPECT_EQ(b.weighted.param_weighted_kept, 0);
  EXPECT_EQ(b.weighted.param_reweights, 1);  // done, not kept
  EXPECT_EQ(b.weighted.msj_avg, b.plain.msj_avg);
  EXPECT_EQ(b.weighted.msj_min, b.plain.msj_min);
  EXPECT_EQ(b.weighted.param_orthogonality, b.plain.param_orthogonality);
  EXPECT_EQ(b.weighted_q.quads.positions.size(), b.plain_q.quads.positions.size());
  for (size_t i = 0; i < b.plain_q.quads.positions.size() && i < b.weighted_q.quads.positions.size(); ++i)
    ASSERT_EQ(norm(b.weighted_q.quads.positions[i] - b.plain_q.quads.positions[i]), 0) << "vertex " << i;
}

// LayoutParamSolver (one pattern and symbolic analysis for several energies, as make_quad_mesh
// solves the weighted and the plain one) gives the same bits as optimize_layout_param alone
// with each energy, whichever runs first; a run on other maps' count of patches is refused.
TEST(EmbedLayoutParamEnergy, OneSolverForBothEnergiesGivesEachOnesOwnBits) {
  const test::TracedModel icosa = test::traced_icosa();
  embed::EmbedOptions opt;
  opt.split_corners = true;
  embed::QuadOptions qo;
  const embed::EmbedRun run = embed::run_embed(icosa.t, icosa.mesh, opt, &qo);
  const embed::SplitMesh& S = run.quads.split;
  const Layout& L = run.embedded.layout;
  const embed::SplitCharts charts0 = embed::split_charts(icosa.mesh, S);
  std::vector<embed::PatchParam> params0;
  for (size_t p = 0; p < L.patches.size(); ++p) params0.push_back(embed::parametrize_patch(S, charts0, L, static_cast<int>(p), false));
  const embed::LayoutParamEnergy weighted, plain{false, 0}, twice{true, 2};
  auto alone = [&](const embed::LayoutParamEnergy& e, embed::SplitCharts& c, std::vector<embed::PatchParam>& pm) {
    c = charts0, pm = params0;
    embed::LayoutParamStats st;
    embed::optimize_layout_param(S, c, L, pm, &st, e);
    return st;
  };
  embed::LayoutParamSolver solver(S, charts0, L, params0);
  for (const embed::LayoutParamEnergy* e : {&plain, &weighted, &twice, &plain}) {
    embed::SplitCharts c1, c2;
    std::vector<embed::PatchParam> p1, p2;
    const embed::LayoutParamStats s1 = alone(*e, c1, p1);
    c2 = charts0, p2 = params0;
    embed::LayoutParamStats s2;
    solver.run(c2, p2, &s2, *e);
    ASSERT_GT(s1.unknowns, 0);
    EXPECT_EQ(s2.unknowns, s1.unknowns);
    EXPECT_EQ(s2.reweights, e->reweights);
    EXPECT_EQ(s2.orthogonality, s1.orthogonality);
    EXPECT_EQ(s2.patches_blended, s1.patches_blended);
    ASSERT_EQ(c2.arc_length, c1.arc_length);
    ASSERT_EQ(p2.size(), p1.size());
    for (size_t p = 0; p < p1.size(); ++p) {
      ASSERT_EQ(p2[p].uv.size(), p1[p].uv.size());
      for (size_t v = 0; v < p1[p].uv.size(); ++v) {
        ASSERT_EQ(p2[p].uv[v].u, p1[p].uv[v].u) << "patch " << p << " vertex " << v;
        ASSERT_EQ(p2[p].uv[v].v, p1[p].uv[v].v) << "patch " << p << " vertex " << v;
      }
    }
  }
  // the weighted and the plain maps differ (else the above shows nothing)
  embed::SplitCharts cw, cp;
  std::vector<embed::PatchParam> pw, pp;
  alone(weighted, cw, pw), alone(plain, cp, pp);
  EXPECT_NE(cw.arc_length, cp.arc_length);
  std::vector<embed::PatchParam> fewer(params0.begin(), params0.end() - 1);
  embed::SplitCharts c = charts0;
  EXPECT_THROW(solver.run(c, fewer), AlgorithmError);
}

}  // namespace
}  // namespace tmq
