// The solver drivers behind `tmq-quantize solve`: the LP text read into a
// LinearProgram, the CBC library on it (statuses, determinism, refusals), and
// honest time limits (best incumbent with a bound, progress) on every solver.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "formats/errors.h"
#include "tests/unit/quantize_configs.h"
#include "tests/unit/test_util.h"
#include "tools/quantize/cbc_library.h"
#include "tools/quantize/lp_solve_driver.h"
#include "tools/quantize/lp_writer.h"
#include "tools/quantize/quantize.h"

namespace tmq {
namespace {

// A market split instance (Cornuejols & Dawande): m rows sum_j a_ij x_j = b_i
// over binaries, relaxed by slacks whose sum is minimized. x = 0 is feasible
// (objective sum b_i), solvers find good incumbents at once, but proving the
// optimum takes branch and bound far longer than a second (m = 4, n = 30).
std::string market_split_lp(int m, int n) {
  std::uint64_t state = 12345;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((state >> 33) % 100);
  };
  std::ostringstream o;
  o << "min: ";
  for (int i = 0; i < m; ++i) o << "+sp" << i << " +sn" << i << " ";
  o << ";\n";
  for (int i = 0; i < m; ++i) {
    long sum = 0;
    o << "r" << i << ": ";
    for (int j = 0; j < n; ++j) {
      const int a = next();
      sum += a;
      o << "+" << a << " x" << j << " ";
    }
    o << "+sp" << i << " -sn" << i << " = " << sum / 2 << ";\n";
  }
  for (int j = 0; j < n; ++j) o << "x" << j << " <= 1;\n";
  o << "int ";
  for (int j = 0; j < n; ++j) o << (j ? "," : "") << "x" << j;
  o << ";\n";
  return o.str();
}

TEST(QuantizeSolver, ReadsTheLpTextAsLpSolveDoes) {
  const std::string text =
      "/* test */ min: 2 x + 3 y;\nc1: x + y >= 2;\nc2: x - y = 0;\nx <= 4;\nint x, y;\n";
  const LinearProgram p = read_lp_program(text, "t.lp");
  ASSERT_EQ(p.num_cols(), 2);
  ASSERT_EQ(p.num_rows(), 2);
  EXPECT_EQ(p.col_names, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(p.row_names, (std::vector<std::string>{"c1", "c2"}));
  EXPECT_EQ(p.cost, (std::vector<double>{2, 3}));
  EXPECT_EQ(p.col_upper[0], 4);
  EXPECT_TRUE(std::isinf(p.col_upper[1]));
  EXPECT_EQ(p.col_lower, (std::vector<double>{0, 0}));
  EXPECT_EQ(p.row_lower, (std::vector<double>{2, 0}));
  EXPECT_TRUE(std::isinf(p.row_upper[0]));
  EXPECT_EQ(p.row_upper[1], 0);
  EXPECT_EQ(p.col_start, (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(p.value, (std::vector<double>{1, 1, 1, -1}));
  const SolveResult r = solve_with_cbc_library(p, {});
  ASSERT_EQ(r.status, SolveStatus::optimal);
  EXPECT_EQ(r.values, (std::vector<double>{1, 1}));
  EXPECT_DOUBLE_EQ(r.objective, 5);
  // Parse errors keep lp_solve's line number.
  Error e = test::catch_error([&] { read_lp_program("min: x;\nc1: x >= ;\n", "bad.lp"); });
  EXPECT_EQ(e.code(), ExitCode::parse);
}

// The CBC library solves an unedited model straight from the IlpModel: that
// program must be exactly what lp_solve's parser reads from its LP text.
void expect_same_program(const LinearProgram& a, const LinearProgram& b) {
  EXPECT_EQ(a.maximize, b.maximize);
  EXPECT_EQ(a.col_names, b.col_names);
  EXPECT_EQ(a.row_names, b.row_names);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.col_lower, b.col_lower);
  EXPECT_EQ(a.col_upper, b.col_upper);
  EXPECT_EQ(a.integer, b.integer);
  EXPECT_EQ(a.col_start, b.col_start);
  EXPECT_EQ(a.row_index, b.row_index);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.row_lower, b.row_lower);
  EXPECT_EQ(a.row_upper, b.row_upper);
}

TEST(QuantizeSolver, ProgramOfTheModelIsWhatItsLpTextSays) {
  for (double alpha : {15.0, 35.0}) {
    for (const TMesh& t : {test::two_cones(alpha).t, test::tjunction(alpha).t, test::feature_pair(alpha).t,
                           test::cube_like(alpha), test::single_patch()}) {
      IlpModel m = build_ilp(t, {}, "x");
      // a separation row as `solve` appends it, after the trace rows
      IlpRow sep;
      sep.kind = RowKind::separation;
      sep.name = "S0_n0_n1";
      sep.terms = {{0, 2}, {static_cast<int>(m.vars.size()) - 1, -1}};
      sep.rhs = 1;
      m.rows.insert(m.rows.begin(), sep);  // the model's order is not the text's
      std::ostringstream lp;
      write_lp_text(lp, m, t);
      SCOPED_TRACE(lp.str());
      expect_same_program(linear_program_of(m), read_lp_program(lp.str(), "x"));
    }
  }
}

TEST(QuantizeSolver, RangeRowsAreForLpSolveOnly) {
  EXPECT_THROW(read_lp_program("min: x;\nc1: 1 <= x + y <= 3;\n", "r.lp"), UsageError);
  EXPECT_THROW(read_lp_program("min: x;\nc1: x + y >= 1;\nx <= 5;\nsec x;\n", "s.lp"), UsageError);
}

TEST(QuantizeSolver, CbcStatuses) {
  SolveOptions o;
  o.probe = [] { return std::vector<std::pair<std::string, double>>{{"x", 1}}; };
  const SolveResult inf = solve_with_cbc_library(read_lp_program("min: x;\nc1: x >= 2;\nc2: x <= 1;\nint x;\n", "i"), o);
  EXPECT_EQ(inf.status, SolveStatus::infeasible);
  EXPECT_EQ(inf.probe_violations, std::vector<std::string>{"c1"});
  const SolveResult unb = solve_with_cbc_library(read_lp_program("max: x;\nc1: x >= 2;\nint x;\n", "u"), {});
  EXPECT_EQ(unb.status, SolveStatus::unbounded);
  // a (hand-edited) model without columns
  const SolveResult empty = solve_with_cbc_library(read_lp_program("min: ;\n", "e"), {});
  EXPECT_EQ(empty.status, SolveStatus::optimal);
  EXPECT_TRUE(empty.values.empty());
}

TEST(QuantizeSolver, CbcIsDeterministicAndAgreesWithLpSolveOnTMeshes) {
  for (double alpha : {15.0, 35.0}) {
    const TMesh t = test::cube_like(alpha);
    const IlpModel m = build_ilp(t, {}, "x");
    std::ostringstream lp;
    write_lp_text(lp, m, t);
    const LinearProgram p = read_lp_program(lp.str(), "x");
    const SolveResult a = solve_with_cbc_library(p, {}), b = solve_with_cbc_library(p, {});
    const SolveResult c = solve_lp_text(lp.str(), "x", {});
    ASSERT_EQ(a.status, SolveStatus::optimal);
    EXPECT_EQ(a.values, b.values);
    EXPECT_DOUBLE_EQ(a.objective, c.objective);
  }
}

// --time-limit on every solver: the best incumbent, its bound and so its
// gap, and progress lines while it runs.
void time_limit_gives_incumbent_and_bound(Solver solver) {
  const std::string text = market_split_lp(4, 30);
  SolveOptions o;
  o.time_limit = 0.8;
  o.progress_after = 0.2;
  o.progress_every = 0.2;
  std::vector<SolveProgress> seen;
  o.progress = [&](const SolveProgress& p) { seen.push_back(p); };
  const SolveResult r = solver == Solver::cbc ? solve_with_cbc_library(read_lp_program(text, "ms"), o)
                                              : solve_lp_text(text, "ms", o);
  ASSERT_EQ(r.status, SolveStatus::suboptimal) << r.lp_status_text;
  EXPECT_LT(r.solve_ms, 3000);
  EXPECT_GT(r.objective, 0);
  ASSERT_FALSE(std::isnan(r.bound));
  EXPECT_LE(r.bound, r.objective);
  EXPECT_GT(relative_gap(r.objective, r.bound), 0);
  ASSERT_FALSE(seen.empty());
  EXPECT_GE(seen.front().seconds, 0.2);
}

TEST(QuantizeSolver, TimeLimitCbc) { time_limit_gives_incumbent_and_bound(Solver::cbc); }
TEST(QuantizeSolver, TimeLimitLpSolve) { time_limit_gives_incumbent_and_bound(Solver::lp_solve); }

TEST(QuantizeSolver, RelativeGap) {
  EXPECT_DOUBLE_EQ(relative_gap(10, 8), 0.2);
  EXPECT_DOUBLE_EQ(relative_gap(0.5, 0), 0.5);  // denominator at least 1
  EXPECT_TRUE(std::isnan(relative_gap(10, std::nan(""))));
}

}  // namespace
}  // namespace tmq
