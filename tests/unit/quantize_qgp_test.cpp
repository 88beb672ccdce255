// The QGP baseline objective (tools/quantize/qgp_objective, --objective qgp):
// its value on tiny T-meshes against brute force, no layout rows, the LP and
// MPS texts (lp_solve -parse_only, the program lp_solve's parser reads), and
// the same optimum from lp_solve and the CBC library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <unistd.h>

#include "formats/errors.h"
#include "tests/unit/quantize_configs.h"
#include "tools/quantize/apply.h"
#include "tools/quantize/cbc_library.h"
#include "tools/quantize/ilp_builder.h"
#include "tools/quantize/linear_program.h"
#include "tools/quantize/lp_solve_driver.h"
#include "tools/quantize/lp_writer.h"
#include "tools/quantize/mps_writer.h"
#include "tools/quantize/qgp_objective.h"
#include "tools/quantize/quantize.h"
#include "tools/quantize/solution_reader.h"

namespace tmq {
namespace {

IlpOptions qgp(double edge_length) {
  IlpOptions o;
  o.objective = Objective::qgp;
  o.edge_length = edge_length;
  return o;
}

std::string lp_of(const TMesh& t, const IlpModel& m) {
  std::ostringstream o;
  write_lp_text(o, m, t);
  return o.str();
}

// Minimum of the objective over x in {0..hi}^n satisfying every row.
double brute_force_optimum(const IlpModel& m, long hi) {
  const size_t n = m.vars.size();
  std::vector<long> x(n, 0);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    if (violated_rows(m, x).empty()) best = std::min(best, objective_value(m, x));
    size_t i = 0;
    while (i < n && x[i] == hi) x[i++] = 0;
    if (i == n) break;
    ++x[i];
  }
  return best;
}

TEST(QuantizeQgp, ObjectiveOfTheSinglePatch) {
  // [0,2]x[0,1]: the width class (2 arcs of length 2), the height class (2 of length 1)
  TMesh t = test::single_patch();
  IlpModel m = build_ilp(t, qgp(0.8), "single");
  ASSERT_EQ(m.vars.size(), 2u);
  ASSERT_EQ(m.deviation.size(), 2u);
  EXPECT_EQ(m.deviation[0].name, "e_a0");
  EXPECT_EQ(m.deviation[0].weight, 2);
  EXPECT_DOUBLE_EQ(m.deviation[0].target, 2.5);
  EXPECT_DOUBLE_EQ(m.deviation[1].target, 1.25);
  for (const IlpVariable& v : m.vars) EXPECT_EQ(v.cost, 0);
  // 2 |q0 - 2.5| + 2 |q1 - 1.25|
  EXPECT_DOUBLE_EQ(objective_value(m, {2, 1}), 1.5);
  EXPECT_DOUBLE_EQ(objective_value(m, {3, 2}), 1 + 1.5);
  EXPECT_DOUBLE_EQ(brute_force_optimum(m, 6), 1.5);
  const SolveResult r = solve_lp_text(lp_of(t, m), "single.lp", {});
  ASSERT_EQ(r.status, SolveStatus::optimal) << r.lp_status_text;
  EXPECT_NEAR(r.objective, 1.5, 1e-9);
  std::vector<std::string> unknown;
  const std::vector<long> x = variable_values(m, named_values(r), "single.lp", &unknown);
  EXPECT_TRUE(unknown.empty()) << unknown[0];  // e_a<k> are the model's columns, no quantization
  EXPECT_EQ(x[1], 1);
  EXPECT_DOUBLE_EQ(objective_value(m, x), 1.5);

  // A long edge length: the targets are below 1, the end rows keep q >= 1.
  IlpModel coarse = build_ilp(t, qgp(3), "single");
  EXPECT_DOUBLE_EQ(brute_force_optimum(coarse, 4), 2 * (1 - 2.0 / 3) + 2 * (1 - 1.0 / 3));
  const SolveResult c = solve_with_cbc_library(linear_program_of(coarse), {});
  ASSERT_EQ(c.status, SolveStatus::optimal);
  EXPECT_NEAR(c.objective, 2.0, 1e-9);
}

TEST(QuantizeQgp, NoLayoutRowsSameValidityRows) {
  for (double alpha : {15.0, 35.0}) {
    for (const TMesh& t : {test::two_cones(alpha).t, test::tjunction(alpha).t, test::feature_pair(alpha).t,
                           test::cube_like(alpha)}) {
      const IlpModel paper = build_ilp(t, {}, "x");
      const IlpModel m = build_ilp(t, qgp(0.5), "x");
      long motorcycle_layout = 0;
      for (const IlpRow& r : m.rows)
        if (r.kind == RowKind::layout) motorcycle_layout += t.traces[r.trace].kind == TraceKind::motorcycle;
      EXPECT_EQ(motorcycle_layout, 0);
      EXPECT_EQ(m.count(RowKind::consistency), paper.count(RowKind::consistency));
      EXPECT_EQ(m.vars.size(), paper.vars.size());
      // a paper validity row is a qgp validity row (layout rows come before it only in the paper's model)
      for (const IlpRow& r : paper.rows)
        if (r.kind == RowKind::validity) {
          bool found = false;
          for (const IlpRow& q : m.rows) found |= q.name == r.name && q.terms == r.terms;
          EXPECT_TRUE(found) << r.name;
        }
      // the CBC library and lp_solve agree; brute force too where it is small
      const SolveResult s = solve_with_cbc_library(linear_program_of(m), {});
      ASSERT_EQ(s.status, SolveStatus::optimal);
      const SolveResult l = solve_lp_text(lp_of(t, m), "x.lp", {});
      ASSERT_EQ(l.status, SolveStatus::optimal);
      EXPECT_NEAR(s.objective, l.objective, 1e-9);
      if (m.vars.size() <= 5) {
        EXPECT_NEAR(s.objective, brute_force_optimum(m, 6), 1e-9);
      }
    }
  }
  // the tjunction at alpha 15 has a layout row in the paper's model
  EXPECT_GT(build_ilp(test::tjunction(15).t, {}, "x").count(RowKind::layout), 0);
}

TEST(QuantizeQgp, LpTextIsWhatLpSolveReads) {
  for (const TMesh& t : {test::two_cones(15).t, test::tjunction(15).t, test::feature_pair(15).t, test::single_patch()}) {
    IlpModel m = build_ilp(t, qgp(0.75), "x");
    IlpRow sep;  // a separation row as `solve` appends it
    sep.kind = RowKind::separation;
    sep.name = "S0_n0_n1";
    sep.terms = {{0, 1}};
    sep.rhs = 1;
    m.rows.push_back(sep);
    const std::string lp = lp_of(t, m);
    SCOPED_TRACE(lp);
    EXPECT_NE(lp.find("QGP baseline, --objective qgp --edge-length 0.75"), std::string::npos);
    for (const DeviationTerm& d : m.deviation)
      for (const DeviationRow& r : deviation_rows(d)) EXPECT_NE(lp.find("\n" + r.name + ": +" + d.name), std::string::npos);
    const LinearProgram read = read_lp_program(lp, "x.lp");
    const LinearProgram built = linear_program_of(m);
    EXPECT_EQ(read.col_names, built.col_names);
    EXPECT_EQ(read.row_names, built.row_names);
    EXPECT_EQ(read.cost, built.cost);
    EXPECT_EQ(read.integer, built.integer);
    EXPECT_EQ(read.col_start, built.col_start);
    EXPECT_EQ(read.row_index, built.row_index);
    EXPECT_EQ(read.value, built.value);
    EXPECT_EQ(read.row_lower, built.row_lower);
    EXPECT_EQ(read.row_upper, built.row_upper);
  }
}

bool have(const char* program) {
  return std::system(("command -v " + std::string(program) + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(QuantizeQgp, LpSolveParsesTheFileAndCbcSolvesTheMps) {
  const TMesh t = test::two_cones(15).t;
  const IlpModel m = build_ilp(t, qgp(0.4), "two-cones");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tmq-qgp-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream lp(dir / "m.lp");
    write_lp_text(lp, m, t);
    std::ofstream mps(dir / "m.mps");
    write_mps_text(mps, m);
  }
  const double expected = solve_with_cbc_library(linear_program_of(m), {}).objective;
  if (have("lp_solve")) {
    EXPECT_EQ(std::system(("lp_solve -S1 -parse_only " + (dir / "m.lp").string()).c_str()), 0);
  } else {
    ADD_FAILURE() << "lp_solve (Debian lp-solve) is not installed: make deps";
  }
  if (have("cbc")) {
    QuantizeOptions o;
    o.solver = Solver::cbc_program;
    o.ilp = qgp(0.4);
    o.max_rounds = 0;
    TMesh q = t;
    const QuantizeRun run = run_quantize(q, "two-cones", o);
    ASSERT_EQ(run.result.status, SolveStatus::optimal);
    EXPECT_NEAR(objective_value(run.model, values_of(q, run.model)), expected, 1e-9);
  }
  std::filesystem::remove_all(dir);
}

TEST(QuantizeQgp, RowsHoldAtEveryIntegerAndTheChordIsTight) {
  for (double t : {0.0, 0.3, 2.5, 3.0, 7.75}) {
    DeviationTerm d;
    d.arc = 4;
    d.target = t;
    const std::vector<DeviationRow> rows = deviation_rows(d);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2].name, "E_a4_mid");
    for (long q = 0; q <= 12; ++q) {
      const double e = std::abs(static_cast<double>(q) - t);  // the least e the rows must allow
      for (const DeviationRow& r : rows) EXPECT_GE(e + r.q_coef * q, r.rhs - 1e-12) << r.name << " q " << q;
    }
    // at q = t (continuous) the least e is the chord's value, |t - floor t| (1 - ...) > 0 unless t is integral
    double least = 0;
    for (const DeviationRow& r : rows) least = std::max(least, r.rhs - r.q_coef * t);
    const double frac = t - std::floor(t);
    EXPECT_NEAR(least, frac + (1 - 2 * frac) * frac, 1e-12) << t;
  }
}

TEST(QuantizeQgp, BadEdgeLengthsAndAlpha) {
  const TMesh t = test::single_patch();
  EXPECT_THROW(build_ilp(t, qgp(0), "x"), UsageError);
  EXPECT_THROW(build_ilp(t, qgp(-1), "x"), UsageError);
  EXPECT_THROW(build_ilp(t, qgp(std::nan("")), "x"), UsageError);
  EXPECT_THROW(build_ilp(t, qgp(1e-6), "x"), UsageError);  // target 2e6 > kMaxQgpTarget
  EXPECT_NO_THROW(build_ilp(t, qgp(1e-5), "x"));
  IlpOptions o = qgp(1);
  o.alpha = 30;
  EXPECT_THROW(build_ilp(t, o, "x"), UsageError);
}

}  // namespace
}  // namespace tmq
