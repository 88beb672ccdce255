// tmq-param --alpha: the cone set chosen by the layout it gives (tools/param/cone_select.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "formats/errors.h"
#include "formats/mesh.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/cone_select.h"
#include "tools/param/param.h"

namespace tmq {
namespace {

ConeCandidate candidate(double radius, int cones, long patches, bool ok = true) {
  ConeCandidate c;
  c.radius = radius;
  c.count.cones = cones;
  c.count.patches = patches;
  c.count.ok = ok;
  return c;
}

TEST(ParamConeSelect, PickTakesTheFewestPatchesThenFewerConesThenTheSmallerRadius) {
  EXPECT_EQ(pick_cone_candidate({candidate(0, 98, 1612), candidate(2, 76, 1064), candidate(6, 42, 511),
                                 candidate(8, 32, 611)}),
            2);
  // equal patches: fewer cones
  EXPECT_EQ(pick_cone_candidate({candidate(0, 20, 100), candidate(2, 16, 100), candidate(4, 18, 100)}), 1);
  // equal patches and cones: the smaller radius, whatever the order
  EXPECT_EQ(pick_cone_candidate({candidate(4, 16, 100), candidate(2, 16, 100), candidate(3, 16, 100)}), 1);
}

TEST(ParamConeSelect, PickSkipsCandidatesWithoutLayout) {
  EXPECT_EQ(pick_cone_candidate({candidate(0, 98, 10, false), candidate(2, 76, 1064)}), 1);
  EXPECT_EQ(pick_cone_candidate({candidate(0, 98, 10, false), candidate(2, 76, 5, false)}), -1);
  EXPECT_EQ(pick_cone_candidate({}), -1);
}

TEST(ParamConeSelect, TheCubesLayoutHasSixPatches) {
  // tmq-param's cube: 8 cones of valence 3 at the corners, iso-lines along the
  // edges; at any alpha the layout is the cube's six faces.
  const ParamResult p = parametrize(test::subdivided_cube(6));
  ASSERT_TRUE(p.flipped.empty());
  for (double alpha : {5.0, 30.0}) {
    const LayoutCount c = count_layout_patches(p.mesh, alpha);
    ASSERT_TRUE(c.ok) << c.problem;
    EXPECT_EQ(c.cones, 8);
    EXPECT_EQ(c.patches, 6);
    EXPECT_GE(c.d_max, 0);
    EXPECT_LE(c.d_max, alpha);
  }
}

TEST(ParamConeSelect, EarlyRejectionStopsAtTheFirstSolutionWithMorePatchesThanAllowed) {
  // The cube's layout has 6 patches: allowed 6 it is laid out to the end (the
  // same count as without a bound); allowed 5 it is rejected at the first solve,
  // before any check, with its 6 patches.
  const ParamResult p = parametrize(test::subdivided_cube(6));
  ASSERT_TRUE(p.flipped.empty());
  const LayoutCount free = count_layout_patches(p.mesh, 15);
  ASSERT_TRUE(free.ok) << free.problem;
  const LayoutCount at = count_layout_patches(p.mesh, 15, 6);
  ASSERT_TRUE(at.ok) << at.problem;
  EXPECT_FALSE(at.rejected);
  EXPECT_EQ(at.patches, free.patches);
  EXPECT_EQ(at.d_max, free.d_max);
  const LayoutCount below = count_layout_patches(p.mesh, 15, 5);
  EXPECT_FALSE(below.ok);
  EXPECT_TRUE(below.rejected);
  EXPECT_EQ(below.rejected_patches, 6);
  EXPECT_NE(below.problem.find("stopped"), std::string::npos) << below.problem;
}

TEST(ParamConeSelect, AParametrizationThePipeRefusesIsNoLayoutWithItsReason) {
  // A torus with the grid's own uvs: seamless, integer translations, no cone;
  // tmq-trace refuses a closed surface without cones.
  const int n = 12, m = 6;
  TriMesh t = test::torus(n, m);
  t.uvs.resize(3 * t.num_faces());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int f = 2 * (i * m + j);
      const Vec2 a{double(i), double(j)}, b{i + 1.0, double(j)}, c{i + 1.0, j + 1.0}, d{double(i), j + 1.0};
      t.uvs[3 * f] = a, t.uvs[3 * f + 1] = b, t.uvs[3 * f + 2] = c;
      t.uvs[3 * f + 3] = a, t.uvs[3 * f + 4] = c, t.uvs[3 * f + 5] = d;
    }
  const LayoutCount c = count_layout_patches(t, 15);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.patches, 0);
  EXPECT_FALSE(c.problem.empty());
}

TEST(ParamConeSelect, TheWrittenCandidateIsTheOneWithTheFewestPatches) {
  // The smoothest field of a torus of revolution has cone pairs (param_field_test);
  // the cancellation's stages are the candidates.
  ParamOptions o;
  o.curvature_weight = 0;
  o.cancel_cones = 8;
  o.select_alpha = 15;
  const TriMesh mesh = test::torus(24, 8);
  const ParamResult r = parametrize(mesh, o);
  const std::vector<ConeCandidate>& c = r.stats.cone_candidates;
  ASSERT_GE(c.size(), 2u);
  EXPECT_EQ(c[0].radius, 0);
  EXPECT_EQ(c[0].pairs, 0);
  const int chosen = pick_cone_candidate(c);
  ASSERT_GE(chosen, 0);
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].chosen, static_cast<int>(i) == chosen) << i;
    if (i > 0) {
      EXPECT_GT(c[i].radius, c[i - 1].radius);
    }
    if (c[i].count.ok) {
      EXPECT_GE(c[i].count.patches, c[chosen].count.patches);
    }
  }
  EXPECT_EQ(r.stats.cancelled_cone_pairs, c[chosen].pairs);
  // the output is the candidate that was laid out
  const LayoutCount again = count_layout_patches(r.mesh, 15);
  ASSERT_TRUE(again.ok) << again.problem;
  EXPECT_EQ(again.patches, c[chosen].count.patches);
  EXPECT_EQ(again.cones, c[chosen].count.cones);
  // without --alpha: no candidate, the last stage kept
  o.select_alpha = 0;
  const ParamResult d = parametrize(mesh, o);
  EXPECT_TRUE(d.stats.cone_candidates.empty());
  EXPECT_EQ(d.stats.cancelled_cone_pairs, c.back().pairs);
}

TEST(ParamConeSelect, EachTrialAddsAPassThatKeepsOnlyTrialsThatAreTheBestSoFar) {
  ParamOptions o;
  o.curvature_weight = 0;
  o.cancel_cones = 8;
  o.select_alpha = 15;
  o.select_each_trial = true;
  // With the handle loops' holonomy kept (--keep-handle-holonomy) the stages'
  // pairs give 64 patches and only the trials reach 37; by default (the
  // nearest quarter turn, cone_cancel.h) the stages reach 37 themselves.
  o.keep_handle_holonomy = true;
  {
    ParamOptions n = o;
    n.keep_handle_holonomy = false;
    n.select_each_trial = false;
    const ParamResult d = parametrize(test::torus(24, 8), n);
    const int best = pick_cone_candidate(d.stats.cone_candidates);
    ASSERT_GE(best, 0);
    EXPECT_EQ(d.stats.cone_candidates[best].count.patches, 37);
  }
  const ParamResult r = parametrize(test::torus(24, 8), o);
  const std::vector<ConeCandidate>& c = r.stats.cone_candidates;
  ASSERT_GE(c.size(), 2u);
  // one candidate per trial whose solution folds no more, plus K = 0
  EXPECT_LE(static_cast<int>(c.size()), r.stats.cancel_trials + 1);
  const int chosen = pick_cone_candidate(c);
  ASSERT_GE(chosen, 0);
  EXPECT_TRUE(c[chosen].chosen);
  EXPECT_EQ(r.stats.cancelled_cone_pairs, c[chosen].pairs);
  // both passes: the stages' candidates, then the trials'
  int stages = 0, trials = 0;
  for (const ConeCandidate& x : c) (x.each_trial ? trials : stages) += 1;
  EXPECT_GE(stages, 2);
  EXPECT_GE(trials, 1);
  // measured: 93 patches with all 12 cones, 64 with both stages' pairs (the
  // stages' choice above), 37 with one pair kept trial by trial
  EXPECT_LT(c[chosen].count.patches, 64);
  EXPECT_TRUE(c[chosen].each_trial);
  const LayoutCount again = count_layout_patches(r.mesh, 15);
  ASSERT_TRUE(again.ok) << again.problem;
  EXPECT_EQ(again.patches, c[chosen].count.patches);
  o.select_alpha = 0;
  EXPECT_THROW(parametrize(test::torus(24, 8), o), UsageError);
}

TEST(ParamConeSelect, BothHolonomiesLayOutTheStagesOfEachChoiceAndKeepTheFewestPatches) {
  ParamOptions o;
  o.curvature_weight = 0;
  o.cancel_cones = 8;
  o.select_alpha = 15;
  auto best_of = [](const ParamResult& r) {
    const int b = pick_cone_candidate(r.stats.cone_candidates);
    EXPECT_GE(b, 0);
    return b >= 0 ? r.stats.cone_candidates[b].count.patches : -1;
  };
  const ParamResult nearest = parametrize(test::torus(24, 8), o);
  o.keep_handle_holonomy = true;
  const ParamResult kept = parametrize(test::torus(24, 8), o);
  o.keep_handle_holonomy = false;
  o.select_both_holonomies = true;
  const ParamResult both = parametrize(test::torus(24, 8), o);
  const std::vector<ConeCandidate>& c = both.stats.cone_candidates;
  int with_kept = 0, chosen = 0;
  for (const ConeCandidate& x : c) with_kept += x.holonomy_kept, chosen += x.chosen;
  // the first pass's candidates (K = 0 and its stages), then the other choice's stages
  EXPECT_EQ(c.size(), nearest.stats.cone_candidates.size() + kept.stats.cone_candidates.size() - 1);
  EXPECT_EQ(with_kept, static_cast<int>(kept.stats.cone_candidates.size()) - 1);
  EXPECT_EQ(chosen, 1);
  EXPECT_EQ(best_of(both), std::min(best_of(nearest), best_of(kept)));
  EXPECT_TRUE(c[pick_cone_candidate(c)].chosen);
  const LayoutCount again = count_layout_patches(both.mesh, 15);
  ASSERT_TRUE(again.ok) << again.problem;
  EXPECT_EQ(again.patches, best_of(both));
  o.select_alpha = 0;
  EXPECT_THROW(parametrize(test::torus(24, 8), o), UsageError);
}

TEST(ParamConeSelect, AlignEachStageAddsAnAlignedCandidatePerStageAndRound) {
  ParamOptions o;
  o.curvature_weight = 0;
  o.cancel_cones = 8;
  o.select_alpha = 15;
  const TriMesh mesh = test::torus(24, 8);
  const std::vector<ConeCandidate> plain = parametrize(mesh, o).stats.cone_candidates;
  o.align_cones_deg = 30;
  o.align_each_stage = true;
  o.align_rounds = 2;
  const ParamResult r = parametrize(mesh, o);
  const std::vector<ConeCandidate>& c = r.stats.cone_candidates;
  // The unaligned candidates are --alpha's own, in order; after each, its
  // aligned rounds 1, 2, ... of the same stage.
  std::vector<ConeCandidate> unaligned;
  int aligned = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c[i].aligned == 0) {
      EXPECT_EQ(c[i].align_round, 0) << i;
      unaligned.push_back(c[i]);
      continue;
    }
    ++aligned;
    ASSERT_GT(i, 0u);
    EXPECT_EQ(c[i].radius, c[i - 1].radius) << i;
    EXPECT_EQ(c[i].align_round, c[i - 1].align_round + 1) << i;
    EXPECT_LE(c[i].align_round, 2) << i;
  }
  EXPECT_GE(aligned, 1);
  ASSERT_EQ(unaligned.size(), plain.size());
  for (size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(unaligned[i].radius, plain[i].radius) << i;
    EXPECT_EQ(unaligned[i].count.patches, plain[i].count.patches) << i;
  }
  const int chosen = pick_cone_candidate(c);
  ASSERT_GE(chosen, 0);
  EXPECT_TRUE(c[chosen].chosen);
  EXPECT_LE(c[chosen].count.patches, plain[pick_cone_candidate(plain)].count.patches);
  EXPECT_EQ(r.stats.align_kept, c[chosen].aligned);
  EXPECT_EQ(static_cast<int>(r.stats.align_pairs.size()), c[chosen].aligned);
  const LayoutCount again = count_layout_patches(r.mesh, 15);
  ASSERT_TRUE(again.ok) << again.problem;
  EXPECT_EQ(again.patches, c[chosen].count.patches);
  // --align-rounds needs --align-each-stage, which needs --alpha and --align-cones
  o.align_each_stage = false;
  EXPECT_THROW(parametrize(mesh, o), UsageError);
  o.align_rounds = 1;
  o.align_each_stage = true;
  o.select_alpha = 0;
  EXPECT_THROW(parametrize(mesh, o), UsageError);
}

TEST(ParamConeSelect, AlphaOutOfRangeIsAUsageError) {
  ParamOptions o;
  o.select_alpha = 60;
  EXPECT_THROW(parametrize(test::subdivided_cube(2), o), UsageError);
}

}  // namespace
}  // namespace tmq
