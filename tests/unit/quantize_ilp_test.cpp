// The quantization ILP (tools/quantize/ilp_builder): classes, rows, known
// optima on small T-meshes, the all-positive baseline, and rows that are
// needed (removing them lets the optimum collapse two singularities).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "formats/errors.h"
#include "formats/quantization_check.h"
#include "tests/unit/quantize_configs.h"
#include "tools/quantize/apply.h"
#include "tools/quantize/baseline.h"
#include "tools/quantize/ilp_builder.h"
#include "tools/quantize/lp_solve_driver.h"
#include "tools/quantize/lp_writer.h"
#include "tools/quantize/solution_reader.h"

namespace tmq {
namespace {

using test::TwoCones;

const IlpRow* row_named(const IlpModel& m, const std::string& name) {
  for (const IlpRow& r : m.rows)
    if (r.name == name) return &r;
  return nullptr;
}

int var_of_arc_between(const TMesh& t, const IlpModel& m, Vec2 p, Vec2 q) {
  for (size_t a = 0; a < t.arcs.size(); ++a) {
    Vec2 f = t.nodes[t.arcs[a].from].uv, g = t.nodes[t.arcs[a].to].uv;
    if ((f == p && g == q) || (f == q && g == p)) return m.var_of_arc[a];
  }
  ADD_FAILURE() << "no arc between the points";
  return -1;
}

// Minimum of the objective over x in {0..hi}^n satisfying every row (brute force).
double brute_force_optimum(const IlpModel& m, long hi, std::vector<long>* best_x = nullptr) {
  const size_t n = m.vars.size();
  std::vector<long> x(n, 0);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    if (violated_rows(m, x).empty()) {
      double obj = objective_value(m, x);
      if (obj < best) {
        best = obj;
        if (best_x) *best_x = x;
      }
    }
    size_t i = 0;
    while (i < n && x[i] == hi) x[i++] = 0;
    if (i == n) break;
    ++x[i];
  }
  return best;
}

struct Solved {
  SolveResult result;
  std::vector<long> x;
  TMesh t;
  QuantizationReport report;
};

// Writes the model as LP text, solves that text with lp_solve, applies and checks.
Solved solve_model(const TMesh& t, const IlpModel& m) {
  std::ostringstream lp;
  write_lp_text(lp, m, t);
  Solved s;
  s.result = solve_lp_text(lp.str(), "test.lp", {});
  EXPECT_EQ(s.result.status, SolveStatus::optimal) << s.result.lp_status_text;
  s.x = variable_values(m, named_values(s.result), "test.lp");
  s.t = t;
  apply_quantization(s.t, m, s.x);
  s.report = check_quantization(s.t);
  return s;
}

IlpModel without_rows(IlpModel m, std::function<bool(const IlpRow&)> drop) {
  m.rows.erase(std::remove_if(m.rows.begin(), m.rows.end(), drop), m.rows.end());
  return m;
}

void expect_baseline_feasible(const TMesh& t) {
  IlpModel m = build_ilp(t, {}, "test");
  std::vector<int> forced_zero;
  std::vector<long> base = baseline_quantization(m, &forced_zero);
  EXPECT_TRUE(forced_zero.empty());  // none of these T-meshes has a consistency cycle
  for (long q : base) EXPECT_GE(q, 1);
  EXPECT_TRUE(violated_rows(m, base).empty());
  TMesh q = t;
  apply_quantization(q, m, base);
  QuantizationReport r = check_quantization(q);
  EXPECT_TRUE(r.ok()) << ::testing::PrintToString(describe_defects(q, r));
}

TEST(QuantizeIlp, SinglePatch) {
  TMesh t = test::single_patch();
  IlpModel m = build_ilp(t, {}, "single");
  ASSERT_EQ(m.vars.size(), 2u);  // width (bottom = top) and height (right = left)
  EXPECT_EQ(m.count(RowKind::consistency), 0);
  EXPECT_EQ(m.count(RowKind::end), 4);  // every boundary trace runs corner to corner
  EXPECT_EQ(m.vars[0].name, "q_a0");
  EXPECT_EQ(m.vars[0].arcs, (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(m.vars[0].cost, 1.0);  // two arcs with l_perp = H/2 = 0.5
  EXPECT_DOUBLE_EQ(m.vars[1].cost, 2.0);  // two arcs with l_perp = W/2 = 1
  Solved s = solve_model(t, m);
  EXPECT_DOUBLE_EQ(s.result.objective, 3.0);
  EXPECT_EQ(s.x, (std::vector<long>{1, 1}));
  EXPECT_TRUE(s.report.ok());
  EXPECT_DOUBLE_EQ(brute_force_optimum(m, 3), 3.0);

  // Without the end rows every corner collapses onto every other.
  IlpModel cut = without_rows(m, [](const IlpRow& r) { return r.kind == RowKind::end; });
  Solved c = solve_model(t, cut);
  EXPECT_DOUBLE_EQ(c.result.objective, 0.0);
  EXPECT_TRUE(c.report.consistent());
  EXPECT_FALSE(c.report.valid());
  EXPECT_EQ(c.report.n_collapsed_groups, 1);
  EXPECT_EQ(c.report.n_collapsed_nodes, 4);
}

TEST(QuantizeIlp, Strip2x1) {
  TMesh t = test::strip_2x1();
  IlpModel m = build_ilp(t, {}, "strip");
  EXPECT_EQ(m.vars.size(), 3u);  // two widths, one height
  EXPECT_EQ(m.count(RowKind::consistency), 0);
  Solved s = solve_model(t, m);
  EXPECT_TRUE(s.report.ok());
  EXPECT_EQ(s.x, (std::vector<long>{1, 1, 1}));
  EXPECT_DOUBLE_EQ(s.result.objective, brute_force_optimum(m, 3));
  expect_baseline_feasible(t);
}

// arc_classes: opposite single-arc sides share a class, rooted at its smallest
// arc; the ILP has one variable q_a<root> per class of non-zero length.
TEST(QuantizeIlp, ArcClassesRootedAtSmallestArc) {
  for (const TMesh& t : {test::strip_2x1(), test::cube_like(), test::tjunction(35).t}) {
    const std::vector<int> c = arc_classes(t);
    ASSERT_EQ(c.size(), t.arcs.size());
    std::set<int> roots;
    for (size_t a = 0; a < c.size(); ++a) {
      EXPECT_LE(c[a], static_cast<int>(a));
      EXPECT_EQ(c[c[a]], c[a]) << "arc " << a;
      if (t.arcs[a].length > 0) roots.insert(c[a]);
    }
    for (const TPatch& p : t.patches)
      for (int k = 0; k < 2; ++k)
        if (p.sides[k].size() == 1 && p.sides[k + 2].size() == 1) {
          EXPECT_EQ(c[p.sides[k][0].arc], c[p.sides[k + 2][0].arc]);
        }
    IlpModel m = build_ilp(t, {}, "classes");
    ASSERT_EQ(m.vars.size(), roots.size());
    size_t v = 0;
    for (int r : roots) EXPECT_EQ(m.vars[v++].name, "q_a" + std::to_string(r));
  }
}

TEST(QuantizeIlp, TwoConesRowsAt15Degrees) {
  TwoCones c = test::two_cones(15);
  IlpModel m = build_ilp(c.t, {}, "two");
  EXPECT_EQ(m.vars.size(), 6u);  // 3 column widths, 3 row heights: a conforming grid
  EXPECT_EQ(m.count(RowKind::consistency), 0);
  EXPECT_EQ(m.rows.size(), 12u);  // every trace has a candidate at 15 degrees
  // A+u (trace 4) meets B-v, which was there first (l 1 < 2): S_4*.
  const IlpRow* r4 = row_named(m, "T4_valid");
  ASSERT_NE(r4, nullptr);
  EXPECT_EQ(r4->prefix_arcs, 1);
  EXPECT_EQ(r4->terms.size(), 1u);
  EXPECT_EQ(r4->terms[0].var, var_of_arc_between(c.t, m, {1, 1}, {3, 1}));
  // A+v (trace 5) was first at (1,2), B-u's l = 2: atan(1/2) = 26.6 > 15: layout.
  const IlpRow* r5 = row_named(m, "T5_layout");
  ASSERT_NE(r5, nullptr);
  EXPECT_EQ(r5->terms[0].var, var_of_arc_between(c.t, m, {1, 1}, {1, 2}));
  // Boundary traces have alpha = 0: their first crossing is a candidate.
  EXPECT_NE(row_named(m, "T0_layout"), nullptr);
  Solved s = solve_model(c.t, m);
  EXPECT_TRUE(s.report.ok());
  EXPECT_EQ(s.x, std::vector<long>(6, 1));
  EXPECT_DOUBLE_EQ(s.result.objective, objective_value(m, std::vector<long>(6, 1)));
  EXPECT_DOUBLE_EQ(s.result.objective, brute_force_optimum(m, 3));
}

TEST(QuantizeIlp, TwoConesAt35DegreesConnectsThem) {
  TwoCones c = test::two_cones(35);
  IlpModel m = build_ilp(c.t, {}, "two");
  EXPECT_EQ(m.vars.size(), 6u);  // the variables do not depend on alpha
  EXPECT_EQ(row_named(m, "T5_layout"), nullptr);
  EXPECT_EQ(row_named(m, "T11_layout"), nullptr);
  Solved s = solve_model(c.t, m);
  EXPECT_TRUE(s.report.ok());
  // The height of the middle row (between A and B) is 0: A and B share an
  // iso-line, joined by a separatrix of 26.6 degrees <= 35.
  const int h2 = var_of_arc_between(c.t, m, {1, 1}, {1, 2});
  for (size_t v = 0; v < s.x.size(); ++v) EXPECT_EQ(s.x[v], static_cast<int>(v) == h2 ? 0 : 1) << m.vars[v].name;
  EXPECT_DOUBLE_EQ(s.result.objective, brute_force_optimum(m, 3));
  // --alpha 35 on the T-mesh traced with 15 builds the same rows.
  TwoCones c15 = test::two_cones(15);
  IlpOptions o;
  o.alpha = 35;
  IlpModel m2 = build_ilp(c15.t, o, "two");
  ASSERT_EQ(m2.rows.size(), m.rows.size());
  for (size_t i = 0; i < m.rows.size(); ++i) {
    EXPECT_EQ(m2.rows[i].name, m.rows[i].name);
    EXPECT_EQ(m2.rows[i].terms, m.rows[i].terms);
  }
  // The two validity rows that separate A and B in u are needed: without them
  // the optimum puts A and B onto each other.
  IlpModel cut = without_rows(m, [](const IlpRow& r) { return r.name == "T4_valid" || r.name == "T10_valid"; });
  Solved bad = solve_model(c.t, cut);
  EXPECT_LT(bad.result.objective, s.result.objective);
  EXPECT_TRUE(bad.report.consistent());
  ASSERT_FALSE(bad.report.valid());
  ASSERT_EQ(bad.report.collapsed.size(), 1u);
  EXPECT_EQ(bad.report.collapsed[0].node_a, c.a);
  EXPECT_EQ(bad.report.collapsed[0].node_b, c.b);
  EXPECT_FALSE(bad.report.collapsed[0].through_patch());
}

// The ablation without layout rows (solve --no-layout-rows): motorcycle traces
// keep only their validity rows, the same rows as at alpha 45; boundary traces
// keep their alpha = 0 layout rows.
TEST(QuantizeIlp, WithoutLayoutRowsMotorcyclesKeepValidityOnly) {
  TwoCones c = test::two_cones(15);
  IlpOptions o;
  o.layout_rows = false;
  IlpModel m = build_ilp(c.t, o, "two");
  EXPECT_EQ(m.alpha, 15);
  EXPECT_EQ(row_named(m, "T5_layout"), nullptr);
  EXPECT_NE(row_named(m, "T4_valid"), nullptr);
  EXPECT_NE(row_named(m, "T0_layout"), nullptr);
  for (const IlpRow& r : m.rows) {
    if (r.kind == RowKind::layout) {
      EXPECT_NE(c.t.traces[r.trace].kind, TraceKind::motorcycle) << r.name;
    }
  }
  IlpOptions o45;
  o45.alpha = 45;
  IlpModel m45 = build_ilp(c.t, o45, "two");
  ASSERT_EQ(m.rows.size(), m45.rows.size());
  for (size_t i = 0; i < m.rows.size(); ++i) {
    EXPECT_EQ(m.rows[i].name, m45.rows[i].name);
    EXPECT_EQ(m.rows[i].terms, m45.rows[i].terms);
  }
  // With the layout rows (the default) the model at 15 has more of them.
  EXPECT_GT(build_ilp(c.t, {}, "two").count(RowKind::layout), m.count(RowKind::layout));
}

TEST(QuantizeIlp, AlphaMayOnlyBeRaised) {
  TwoCones c = test::two_cones(15);
  IlpOptions o;
  o.alpha = 10;
  EXPECT_THROW(build_ilp(c.t, o, "x"), UsageError);
  o.alpha = 50;
  EXPECT_THROW(build_ilp(c.t, o, "x"), UsageError);
  o.alpha = 15;
  EXPECT_NO_THROW(build_ilp(c.t, o, "x"));
}

TEST(QuantizeIlp, AlignedConesNeedTheEndRow) {
  TwoCones c = test::aligned_cones(35);
  IlpModel m = build_ilp(c.t, {}, "aligned");
  const IlpRow* end = row_named(m, "T4_end");
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->node, c.b);
  Solved s = solve_model(c.t, m);
  EXPECT_TRUE(s.report.ok());
  EXPECT_DOUBLE_EQ(s.result.objective, brute_force_optimum(m, 3));
  // It is the only row on the strip between A and B: removing it collapses them.
  IlpModel cut = without_rows(m, [](const IlpRow& r) { return r.name == "T4_end"; });
  Solved bad = solve_model(c.t, cut);
  ASSERT_FALSE(bad.report.valid());
  ASSERT_EQ(bad.report.collapsed.size(), 1u);
  EXPECT_EQ(bad.report.collapsed[0].node_a, c.a);
  EXPECT_EQ(bad.report.collapsed[0].node_b, c.b);
  ASSERT_EQ(bad.report.collapsed[0].path.size(), 1u);
  EXPECT_EQ(bad.report.collapsed[0].path[0].arc, c.t.traces[4].arcs[0]);
}

TEST(QuantizeIlp, TJunctionConsistencyRow) {
  TwoCones c = test::tjunction(15);
  IlpModel m = build_ilp(c.t, {}, "tj");
  EXPECT_EQ(m.vars.size(), 7u);
  ASSERT_EQ(m.count(RowKind::consistency), 1);
  const IlpRow& row = m.rows[0];
  EXPECT_EQ(row.kind, RowKind::consistency);
  EXPECT_TRUE(row.equality);
  EXPECT_EQ(row.pair, 0);  // sides 0/2: the patch's width
  EXPECT_EQ(row.name, "P" + std::to_string(row.patch) + "_u");
  ASSERT_EQ(row.terms.size(), 3u);  // bottom arc - (two top arcs) = 0
  long plus = 0, minus = 0;
  for (const IlpTerm& x : row.terms) (x.coef > 0 ? plus : minus) += x.coef;
  EXPECT_EQ(plus + minus, -1);
  // All ones is inconsistent here; the baseline is consistent, >= 1, feasible.
  EXPECT_FALSE(row_satisfied(row, std::vector<long>(7, 1)));
  expect_baseline_feasible(c.t);
  Solved s = solve_model(c.t, m);
  EXPECT_TRUE(s.report.ok()) << ::testing::PrintToString(describe_defects(s.t, s.report));
  EXPECT_DOUBLE_EQ(s.result.objective, brute_force_optimum(m, 3));
}

TEST(QuantizeIlp, CubeLikeTMesh) {
  TMesh t = test::cube_like();
  IlpModel m = build_ilp(t, {}, "cube");
  EXPECT_EQ(m.vars.size(), 3u);  // the x, y and z edges
  EXPECT_EQ(m.count(RowKind::end), 12);
  EXPECT_EQ(m.count(RowKind::consistency), 0);
  Solved s = solve_model(t, m);
  EXPECT_TRUE(s.report.ok());
  EXPECT_DOUBLE_EQ(s.result.objective, 12.0);
  expect_baseline_feasible(t);
  IlpModel cut = without_rows(m, [](const IlpRow& r) { return r.kind == RowKind::end; });
  Solved bad = solve_model(t, cut);
  EXPECT_EQ(bad.report.n_collapsed_groups, 1);
  EXPECT_EQ(bad.report.n_collapsed_nodes, 8);
}

// In feature_pair, A's +u trace ends on the feature x = 1 before reaching
// n_A* (the feature's origin (1,0) is 63 degrees off its direction), which the
// tracer's stopping rule never does. At 35 degrees no row then separates A
// from B in u, and the optimum puts them onto each other through the collapsed
// middle patch: no chain of zero arcs joins them, the check still finds it.
TEST(QuantizeIlp, FeaturePairNotATracerOutput) {
  test::FeaturePair f = test::feature_pair(35);
  IlpModel m = build_ilp(f.t, {}, "fp");
  Solved s = solve_model(f.t, m);
  EXPECT_TRUE(s.report.consistent());
  ASSERT_FALSE(s.report.valid());
  ASSERT_EQ(s.report.collapsed.size(), 1u);
  EXPECT_EQ(s.report.collapsed[0].node_a, f.a);
  EXPECT_EQ(s.report.collapsed[0].node_b, f.b);
  EXPECT_TRUE(s.report.collapsed[0].through_patch());
  // At 15 degrees A's and B's traces give layout rows (26.6 > 15): valid.
  test::FeaturePair g = test::feature_pair(15);
  EXPECT_TRUE(solve_model(g.t, build_ilp(g.t, {}, "fp")).report.ok());
}

TEST(QuantizeIlp, BaselineFeasibleOnEveryConfiguration) {
  expect_baseline_feasible(test::single_patch());
  expect_baseline_feasible(test::strip_2x1());
  expect_baseline_feasible(test::two_cones(15).t);
  expect_baseline_feasible(test::two_cones(35).t);
  expect_baseline_feasible(test::aligned_cones(15).t);
  expect_baseline_feasible(test::tjunction(35).t);
  expect_baseline_feasible(test::feature_pair().t);
  expect_baseline_feasible(test::cube_like());
}

TEST(QuantizeIlp, OptimaMatchBruteForce) {
  for (double alpha : {5.0, 15.0, 25.0, 35.0, 45.0}) {
    for (const TMesh& t : {test::two_cones(alpha).t, test::aligned_cones(alpha).t, test::tjunction(alpha).t,
                           test::feature_pair(alpha).t}) {
      IlpModel m = build_ilp(t, {}, "x");
      Solved s = solve_model(t, m);
      EXPECT_DOUBLE_EQ(s.result.objective, brute_force_optimum(m, 3)) << "alpha " << alpha;
      EXPECT_TRUE(violated_rows(m, s.x).empty());
    }
  }
}

TEST(QuantizeIlp, SameInputSameModel) {
  TwoCones c = test::tjunction(15);
  std::ostringstream a, b;
  write_lp_text(a, build_ilp(c.t, {}, "x"), c.t);
  write_lp_text(b, build_ilp(c.t, {}, "x"), c.t);
  EXPECT_EQ(a.str(), b.str());
}

}  // namespace
}  // namespace tmq
