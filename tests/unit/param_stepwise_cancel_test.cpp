// tmq-param: cone-pair cancellation radius by radius (tools/param/stepwise_cancel.h).
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/cone_cancel.h"
#include "tools/param/cones.h"
#include "tools/param/cross_field.h"
#include "tools/param/features.h"
#include "tools/param/frames.h"
#include "tools/param/stepwise_cancel.h"

namespace tmq {
namespace {

// A torus of revolution whose curvature-aligned field has no cone, with two
// prescribed pairs on its outer equator: `near` two ring steps apart, `far`
// four ring steps apart.
struct TwoPairs {
  int n = 24, m = 8;
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  std::vector<double> angle;  // the field with both pairs
  ConeSet cones;
  std::array<int, 2> near, far;
  double ring_step = 0;
  int vertex(int i, int j) const { return ((i % n + n) % n) * m + ((j % m + m) % m); }
};

TwoPairs make_two_pairs() {
  TwoPairs t;
  t.mesh = test::torus(t.n, t.m);
  t.conn = build_connectivity(t.mesh);
  t.frames = compute_face_frames(t.mesh);
  const FieldConstraints none =
      alignment_constraints(t.mesh, t.conn, t.frames, std::vector<char>(t.conn.num_edges(), 0));
  CrossFieldOptions o;
  o.curvature_weight = 1.0;
  const CrossField field = compute_cross_field(t.mesh, t.conn, t.frames, none, o);
  t.near = {t.vertex(3, 0), t.vertex(5, 0)};
  t.far = {t.vertex(13, 0), t.vertex(17, 0)};
  std::vector<int> target(t.mesh.num_vertices(), 4);
  target[t.near[0]] = target[t.far[0]] = 3;
  target[t.near[1]] = target[t.far[1]] = 5;
  t.angle = field_with_cones(t.mesh, t.conn, t.frames, field.angle, target).angle;
  t.cones = compute_cones(t.mesh, t.conn, t.frames, t.angle);
  t.ring_step = norm(t.mesh.positions[t.vertex(1, 0)] - t.mesh.positions[t.vertex(0, 0)]);
  return t;
}

// field_for as tmq-param's (the smoothest field with the target cones),
// recording the targets it was asked for.
struct Recorder {
  const TwoPairs& t;
  std::vector<std::vector<int>> targets;
  std::vector<double> operator()(const std::vector<int>& target) {
    targets.push_back(target);
    return field_with_cones(t.mesh, t.conn, t.frames, t.angle, target, 1.0).angle;
  }
};

bool cancels(const std::vector<int>& target, const std::array<int, 2>& p) {
  return target[p[0]] == 4 && target[p[1]] == 4;
}

TEST(ParamStepwiseCancel, PairsAreCancelledRadiusByRadiusNearestFirst) {
  const TwoPairs t = make_two_pairs();
  ASSERT_EQ(t.cones.num_cones, 4);
  Recorder rec{t, {}};
  std::vector<double> kept;
  StepwiseCancelOptions o;
  o.max_radius = 6 * t.ring_step;
  o.step = 1.5 * t.ring_step;  // stages at 1.5, 3, 4.5, 6 ring steps
  const StepwiseCancelResult r = cancel_stepwise(
      t.mesh, t.conn, t.cones, o, std::ref(rec), [&](const std::vector<double>& a) {
        kept = a;
        return true;
      });
  ASSERT_EQ(r.pairs.size(), 2u);
  EXPECT_EQ(r.pairs[0], t.near);  // positive index (valence 3) first
  EXPECT_EQ(r.pairs[1], t.far);
  EXPECT_EQ(r.trials, 2);
  EXPECT_EQ(r.stages, 2);
  EXPECT_EQ(r.refused, 0);
  ASSERT_EQ(rec.targets.size(), 2u);
  EXPECT_TRUE(cancels(rec.targets[0], t.near));
  EXPECT_FALSE(cancels(rec.targets[0], t.far));
  EXPECT_TRUE(cancels(rec.targets[1], t.near) && cancels(rec.targets[1], t.far));
  EXPECT_EQ(compute_cones(t.mesh, t.conn, t.frames, kept).num_cones, 0);
}

TEST(ParamStepwiseCancel, TheCallbacksSeeEachStage) {
  // Stages at 1.5, 3, 4.5, 6 ring steps; the near pair (2 steps) is kept at
  // one stage, the far one (4 steps) at a later one; when the far one is
  // refused, only the near pair's stage is reported.
  const TwoPairs t = make_two_pairs();
  StepwiseCancelOptions o;
  o.max_radius = 6 * t.ring_step;
  o.step = 1.5 * t.ring_step;
  for (bool refuse_far : {false, true}) {
    Recorder rec{t, {}};
    std::vector<std::pair<double, int>> seen;
    std::vector<double> begun;
    const StepwiseCancelResult r = cancel_stepwise(
        t.mesh, t.conn, t.cones, o, std::ref(rec),
        [&](const std::vector<double>&) { return !(refuse_far && cancels(rec.targets.back(), t.far)); },
        StepwiseCancelCallbacks{[&](double radius) { begun.push_back(radius); },
                                [&](double radius, int pairs) { seen.push_back({radius, pairs}); }});
    ASSERT_EQ(seen.size(), refuse_far ? 1u : 2u) << refuse_far;
    EXPECT_EQ(seen[0].second, 1);
    EXPECT_GE(seen[0].first, 1.5 * t.ring_step * (1 - 1e-12));
    EXPECT_LE(seen[0].first, 3 * t.ring_step * (1 + 1e-12));
    if (!refuse_far) {
      EXPECT_EQ(seen[1].second, 2);
      EXPECT_GT(seen[1].first, seen[0].first);
    }
    EXPECT_EQ(static_cast<int>(r.pairs.size()), seen.back().second);
    EXPECT_EQ(static_cast<int>(begun.size()), r.stages);
    EXPECT_EQ(begun[0], seen[0].first);
  }
}

TEST(ParamStepwiseCancel, ARefusedStageKeepsThePairsOfTheStagesBefore) {
  // The one-shot cancellation gave every cone back when the whole set failed;
  // here the stage with the far pair is refused and the near pair stays cancelled.
  const TwoPairs t = make_two_pairs();
  Recorder rec{t, {}};
  std::vector<double> kept;
  StepwiseCancelOptions o;
  o.max_radius = 6 * t.ring_step;
  o.step = 1.5 * t.ring_step;
  const StepwiseCancelResult r = cancel_stepwise(
      t.mesh, t.conn, t.cones, o, std::ref(rec), [&](const std::vector<double>& a) {
        if (cancels(rec.targets.back(), t.far)) return false;
        kept = a;
        return true;
      });
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0], t.near);
  EXPECT_EQ(r.refused, 1);
  EXPECT_EQ(r.refused_pairs, 1);
  const ConeSet c = compute_cones(t.mesh, t.conn, t.frames, kept);
  EXPECT_EQ(c.num_cones, 2);
  EXPECT_EQ(c.valence[t.far[0]], 3);
  EXPECT_EQ(c.valence[t.far[1]], 5);
}

TEST(ParamStepwiseCancel, ARefusedStageIsRetriedPairByPair) {
  // One stage (step 0) with both pairs: refused as a whole because of the far
  // pair, then each pair alone: the near one is kept, the far one refused.
  const TwoPairs t = make_two_pairs();
  Recorder rec{t, {}};
  StepwiseCancelOptions o;
  o.max_radius = 6 * t.ring_step;
  const StepwiseCancelResult r = cancel_stepwise(
      t.mesh, t.conn, t.cones, o, std::ref(rec),
      [&](const std::vector<double>&) { return !cancels(rec.targets.back(), t.far); });
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0], t.near);
  EXPECT_EQ(r.trials, 3);
  EXPECT_EQ(r.refused, 2);
  ASSERT_EQ(rec.targets.size(), 3u);
  EXPECT_TRUE(cancels(rec.targets[0], t.near) && cancels(rec.targets[0], t.far));
  EXPECT_TRUE(cancels(rec.targets[1], t.near) && !cancels(rec.targets[1], t.far));
  EXPECT_TRUE(cancels(rec.targets[2], t.near) && cancels(rec.targets[2], t.far));
}

TEST(ParamStepwiseCancel, AFieldThatMissesItsConesIsARefusal) {
  const TwoPairs t = make_two_pairs();
  StepwiseCancelOptions o;
  o.max_radius = 6 * t.ring_step;
  o.step = 1.5 * t.ring_step;
  int accepted = 0;
  const StepwiseCancelResult r = cancel_stepwise(
      t.mesh, t.conn, t.cones, o,
      [&](const std::vector<int>& target) -> std::vector<double> {
        if (cancels(target, t.far)) throw AlgorithmError("cone cancellation: test", "");
        return field_with_cones(t.mesh, t.conn, t.frames, t.angle, target).angle;
      },
      [&](const std::vector<double>&) { return ++accepted, true; });
  EXPECT_EQ(accepted, 1);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_EQ(r.pairs[0], t.near);
  EXPECT_EQ(r.refused, 1);
}

TEST(ParamStepwiseCancel, NoRadiusOrNoPairWithinItCallsNothing) {
  const TwoPairs t = make_two_pairs();
  int calls = 0;
  auto field_for = [&](const std::vector<int>&) {
    ++calls;
    return t.angle;
  };
  auto accept = [&](const std::vector<double>&) { return ++calls, true; };
  StepwiseCancelOptions o;
  EXPECT_TRUE(cancel_stepwise(t.mesh, t.conn, t.cones, o, field_for, accept).pairs.empty());
  o.max_radius = 1.5 * t.ring_step;  // nearer than either pair
  const StepwiseCancelResult r = cancel_stepwise(t.mesh, t.conn, t.cones, o, field_for, accept);
  EXPECT_TRUE(r.pairs.empty());
  EXPECT_EQ(r.trials, 0);
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace tmq
