// LP/MPS text, the lp_solve driver (statuses, parse errors with line numbers,
// time limits) and the solution reader (lp_solve output, CBC, plain lists).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "formats/errors.h"
#include "tests/unit/quantize_configs.h"
#include "tests/unit/test_util.h"
#include "tools/quantize/cbc_driver.h"
#include "tools/quantize/ilp_builder.h"
#include "tools/quantize/lp_solve_driver.h"
#include "tools/quantize/apply.h"
#include "tools/quantize/lp_writer.h"
#include "tools/quantize/mps_writer.h"
#include "tools/quantize/quantize.h"
#include "tools/quantize/solution_reader.h"

namespace tmq {
namespace {

using test::catch_error;

std::string lp_of(const TMesh& t, const IlpModel& m) {
  std::ostringstream o;
  write_lp_text(o, m, t);
  return o.str();
}

// Equality knapsack 2 * sum(x) + z = 41 over binaries: a feasible point needs
// z = 1 (found at once), proving there is none with z = 0 takes lp_solve's
// branch and bound exponential time.
std::string hard_lp(bool with_incumbent) {
  std::string s = with_incumbent ? "min: +1000 z" : "min: ";
  for (int i = 0; i < 40; ++i) s += " +" + std::to_string(1 + (i * 37 % 101) / 1000.0) + " x" + std::to_string(i);
  s += ";\np:";
  for (int i = 0; i < 40; ++i) s += " +2 x" + std::to_string(i);
  s += with_incumbent ? " +z = 41;\nz <= 1;\n" : " = 41;\n";
  for (int i = 0; i < 40; ++i) s += "x" + std::to_string(i) + " <= 1;\n";
  s += "int z";
  for (int i = 0; i < 40; ++i) s += ",x" + std::to_string(i);
  return s + ";\n";
}

TEST(QuantizeLp, TextHasNamesCommentsAndIntSection) {
  test::TwoCones c = test::tjunction(15);
  IlpModel m = build_ilp(c.t, {}, "tj.tmesh");
  const std::string lp = lp_of(c.t, m);
  EXPECT_NE(lp.find("source: tj.tmesh (traced with alpha 15)"), std::string::npos);
  EXPECT_NE(lp.find("\nmin: "), std::string::npos);
  EXPECT_NE(lp.find("\nint\n"), std::string::npos);
  for (const IlpVariable& v : m.vars) EXPECT_NE(lp.find("  " + v.name), std::string::npos) << v.name;
  for (const IlpRow& r : m.rows) EXPECT_NE(lp.find("\n" + r.name + ": "), std::string::npos) << r.name;
  EXPECT_NE(lp.find("S_4* validity, Eq. (3)"), std::string::npos);
  EXPECT_NE(lp.find("layout, Eq. (4)"), std::string::npos);
  // lp_solve reads it back with every variable and row.
  SolveResult r = solve_lp_text(lp, "tj.lp", {});
  EXPECT_EQ(r.status, SolveStatus::optimal);
  EXPECT_EQ(r.names.size(), m.vars.size());
  EXPECT_EQ(r.n_rows, static_cast<int>(m.rows.size()));
}

TEST(QuantizeLp, ZeroCostVariablesStayInTheModel) {
  TMesh t = test::single_patch();
  for (TArc& a : t.arcs) a.lperp = 0;
  IlpModel m = build_ilp(t, {}, "x");
  SolveResult r = solve_lp_text(lp_of(t, m), "x.lp", {});
  EXPECT_EQ(r.status, SolveStatus::optimal);
  EXPECT_EQ(r.names.size(), 2u);
  EXPECT_NO_THROW(variable_values(m, named_values(r), "x.lp"));
}

TEST(QuantizeLp, MpsHasEveryRowColumnAndBound) {
  test::TwoCones c = test::tjunction(15);
  IlpModel m = build_ilp(c.t, {}, "tj");
  std::ostringstream o;
  write_mps_text(o, m);
  const std::string mps = o.str();
  EXPECT_NE(mps.find("\nROWS\n N obj\n"), std::string::npos);
  EXPECT_NE(mps.find("'INTORG'"), std::string::npos);
  for (const IlpVariable& v : m.vars) EXPECT_NE(mps.find(" PL BND " + v.name + "\n"), std::string::npos);
  for (const IlpRow& r : m.rows)
    EXPECT_NE(mps.find(std::string(" ") + (r.equality ? "E " : "G ") + r.name + "\n"), std::string::npos);
  EXPECT_NE(mps.find("\nENDATA\n"), std::string::npos);
}

TEST(QuantizeDriver, ParseErrorsCarryTheLine) {
  Error e = catch_error([] { solve_lp_text("/* c */\nmin: x;\nc1: x >= 1;\nc2: x + >= 2;\n", "edit.lp", {}); });
  EXPECT_EQ(e.code(), ExitCode::parse);
  EXPECT_EQ(e.file(), "edit.lp");
  EXPECT_EQ(e.line(), 4);
  Error e2 = catch_error([] { solve_lp_text("min: x;\nc1: x >= 1;\nint x;\nfoo bar;\n", "e2.lp", {}); });
  EXPECT_EQ(e2.code(), ExitCode::parse);
  EXPECT_EQ(e2.line(), 4);
  EXPECT_EQ(catch_error([] { solve_lp_text("", "empty.lp", {}); }).code(), ExitCode::parse);
}

TEST(QuantizeDriver, Statuses) {
  EXPECT_EQ(solve_lp_text("min: x;\nc1: x >= 1;\nc2: x <= 0;\nint x;\n", "i.lp", {}).status, SolveStatus::infeasible);
  EXPECT_EQ(solve_lp_text("max: x;\nc1: x >= 1;\nint x;\n", "u.lp", {}).status, SolveStatus::unbounded);
  SolveResult ok = solve_lp_text("min: 2x + 3y;\nc1: x + y >= 2;\nc2: y >= 1;\nint x, y;\n", "o.lp", {});
  EXPECT_EQ(ok.status, SolveStatus::optimal);
  EXPECT_DOUBLE_EQ(ok.objective, 5.0);
  ASSERT_EQ(ok.names, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(ok.values, (std::vector<double>{1, 1}));
}

TEST(QuantizeDriver, TimeLimitWithAndWithoutIncumbent) {
  SolveOptions o;
  o.time_limit = 0.3;
  SolveResult a = solve_lp_text(hard_lp(true), "hard.lp", o);
  EXPECT_EQ(a.status, SolveStatus::suboptimal) << a.lp_status_text;
  EXPECT_TRUE(a.has_values());
  EXPECT_LT(a.solve_ms, 3000);
  SolveResult b = solve_lp_text(hard_lp(false), "parity.lp", o);
  EXPECT_EQ(b.status, SolveStatus::no_solution) << b.lp_status_text;
  EXPECT_FALSE(b.has_values());
}

TEST(QuantizeDriver, InfeasibleNamesTheRowsTheBaselineViolates) {
  test::TwoCones c = test::two_cones(15);
  IlpModel m = build_ilp(c.t, {}, "x");
  std::string lp = lp_of(c.t, m);
  // Hand edit: force the strip of A's +u trace (trace 4) to 0.
  const std::string var = m.vars[m.var_of_arc[c.t.traces[4].arcs[0]]].name;
  const size_t at = lp.find("\nint\n");
  lp.insert(at, "\nEDIT_zero: +" + var + " <= 0;\n");
  TMesh t = c.t;
  QuantizeRun run = run_quantize(t, "x", {}, &lp, "edited.lp");
  EXPECT_EQ(run.result.status, SolveStatus::infeasible);
  EXPECT_FALSE(run.applied);
  EXPECT_EQ(exit_code(run.result.status), ExitCode::infeasible);
  const std::string msg = describe_outcome(run, 0);
  EXPECT_NE(msg.find("EDIT_zero"), std::string::npos) << msg;
  EXPECT_NE(msg.find("hand edit"), std::string::npos) << msg;
}

TEST(QuantizeSolution, LpSolveOutput) {
  const std::string text =
      "\nValue of objective function: 3.50000000\n\nActual values of the variables:\n"
      "q_a0                            1\nq_a3                            2\n\n"
      "Actual values of the constraints:\nT0_valid                        2\n\n"
      "Dual values with from - till limits:\n                           Dual value            From            Till\n"
      "T0_valid                            0          -1e+30           1e+30\n";
  SolutionFile s = read_solution(text, "x.sol");
  EXPECT_EQ(s.format, SolutionFormat::lp_solve);
  ASSERT_EQ(s.values.size(), 2u);
  EXPECT_EQ(s.values[1].name, "q_a3");
  EXPECT_EQ(s.values[1].value, 2);
  EXPECT_EQ(s.values[1].line, 6);
  EXPECT_FALSE(s.suboptimal);
  // -i prints intermediate solutions: the last block counts.
  SolutionFile last = read_solution(
      "\nActual values of the variables:\nx 3\n\nImproved solution\n\nActual values of the variables:\nx 2\n", "y");
  ASSERT_EQ(last.values.size(), 1u);
  EXPECT_EQ(last.values[0].value, 2);
  EXPECT_TRUE(read_solution("Suboptimal solution\n\nValue of objective function: 1\n\n"
                            "Actual values of the variables:\nx 1\n",
                            "s")
                  .suboptimal);
}

TEST(QuantizeSolution, SolverOutcomesBecomeExitCodes) {
  EXPECT_EQ(catch_error([] { read_solution("\nThis problem is infeasible\n", "a"); }).code(), ExitCode::infeasible);
  EXPECT_EQ(catch_error([] { read_solution("\nThis problem is unbounded\n", "a"); }).code(), ExitCode::unbounded);
  EXPECT_EQ(catch_error([] { read_solution("Timeout\n", "a"); }).code(), ExitCode::no_solution);
  EXPECT_EQ(catch_error([] { read_solution("Numerical failure encountered\n", "a"); }).code(), ExitCode::numerical);
  EXPECT_EQ(catch_error([] { read_solution("Infeasible - objective value 0\n", "a"); }).code(), ExitCode::infeasible);
}

TEST(QuantizeSolution, CbcAndPlainLists) {
  SolutionFile c = read_solution(
      "Optimal - objective value 3.5\n      0 q_a0                     1                     2.5\n"
      "      1 q_a3                     1                       1\n",
      "c.sol");
  EXPECT_EQ(c.format, SolutionFormat::cbc);
  ASSERT_EQ(c.values.size(), 2u);
  EXPECT_EQ(c.values[1].name, "q_a3");
  EXPECT_TRUE(c.omits_zeros);
  EXPECT_TRUE(read_solution("Stopped on time - objective value 4\n 0 x 1 0\n", "c").suboptimal);
  // printingOptions all: rows first, then columns (numbered from 0 again).
  SolutionFile all = read_solution("Optimal - objective value 1\n 0 T0_valid 1 0\n 1 T1_valid 1 0\n 0 q_a0 1 1\n", "c");
  ASSERT_EQ(all.values.size(), 1u);
  EXPECT_EQ(all.values[0].name, "q_a0");
  SolutionFile p = read_solution("# mine\nq_a0 1\n\nq_a3 2  # comment\n", "p.sol");
  EXPECT_EQ(p.format, SolutionFormat::plain);
  ASSERT_EQ(p.values.size(), 2u);
  EXPECT_EQ(p.values[1].line, 4);
  Error e = catch_error([] { read_solution("q_a0 1\nq_a3\n", "bad.sol"); });
  EXPECT_EQ(e.code(), ExitCode::parse);
  EXPECT_EQ(e.line(), 2);
}

TEST(QuantizeSolution, VariableValuesAreCheckedWithLines) {
  TMesh t = test::single_patch();
  IlpModel m = build_ilp(t, {}, "x");  // q_a0, q_a1
  auto vals = [](std::string text) { return read_solution(text, "s.sol").values; };
  EXPECT_EQ(variable_values(m, vals("q_a0 1\nq_a1 2\n"), "s.sol"), (std::vector<long>{1, 2}));
  EXPECT_EQ(variable_values(m, vals("q_a0 0.9999999\nq_a1 -1e-12\n"), "s.sol"), (std::vector<long>{1, 0}));
  Error missing = catch_error([&] { variable_values(m, vals("q_a0 1\n"), "s.sol"); });
  EXPECT_EQ(missing.code(), ExitCode::parse);
  EXPECT_NE(std::string(missing.what()).find("q_a1"), std::string::npos);
  Error frac = catch_error([&] { variable_values(m, vals("q_a0 1\nq_a1 0.5\n"), "s.sol"); });
  EXPECT_EQ(frac.line(), 2);
  Error neg = catch_error([&] { variable_values(m, vals("q_a0 -1\nq_a1 1\n"), "s.sol"); });
  EXPECT_EQ(neg.line(), 1);
  Error twice = catch_error([&] { variable_values(m, vals("q_a0 1\nq_a1 1\nq_a0 1\n"), "s.sol"); });
  EXPECT_EQ(twice.line(), 3);
  EXPECT_EQ(variable_values(m, vals("q_a0 1\n"), "s.sol", nullptr, true), (std::vector<long>{1, 0}));
  std::vector<std::string> unknown;
  variable_values(m, vals("q_a0 1\nq_a1 1\nextra 5\n"), "s.sol", &unknown);
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_NE(unknown[0].find("extra"), std::string::npos);
  // lp_solve's %g output hides digits of large values.
  Error big = catch_error([&] {
    variable_values(m, read_solution("\nActual values of the variables:\nq_a0 1\nq_a1 1.23457e+07\n", "b").values, "b");
  });
  EXPECT_EQ(big.code(), ExitCode::parse);
}

bool have_cbc() { return std::system("command -v cbc >/dev/null 2>&1") == 0; }

void same_quantization_as_lp_solve(Solver solver) {
  for (double alpha : {15.0, 35.0}) {
    for (const TMesh& t0 : {test::two_cones(alpha).t, test::tjunction(alpha).t, test::feature_pair(alpha).t,
                            test::cube_like(alpha)}) {
      TMesh a = t0, b = t0;
      QuantizeOptions lp, cbc;
      lp.solver = Solver::lp_solve;
      cbc.solver = solver;
      QuantizeRun ra = run_quantize(a, "x", lp), rb = run_quantize(b, "x", cbc);
      ASSERT_EQ(rb.result.status, SolveStatus::optimal) << rb.result.lp_status_text;
      ASSERT_TRUE(rb.applied);
      EXPECT_DOUBLE_EQ(ra.result.objective, rb.result.objective);
      EXPECT_DOUBLE_EQ(objective_value(ra.model, values_of(a, ra.model)),
                       objective_value(rb.model, values_of(b, rb.model)));
      EXPECT_TRUE(violated_rows(rb.model, values_of(b, rb.model)).empty());
      // (feature_pair at 35 degrees is no tracer output: see QuantizeIlp.FeaturePairNotATracerOutput)
      EXPECT_EQ(ra.report.ok(), rb.report.ok()) << "alpha " << alpha;
    }
  }
}

TEST(QuantizeCbc, LibrarySameQuantizationAsLpSolve) { same_quantization_as_lp_solve(Solver::cbc); }

TEST(QuantizeCbc, ProgramSameQuantizationAsLpSolve) {
  if (!have_cbc()) GTEST_SKIP() << "cbc not installed (Debian coinor-cbc)";
  same_quantization_as_lp_solve(Solver::cbc_program);
}

TEST(QuantizeCbc, InfeasibleAndMissingProgram) {
  const std::string mps =
      "NAME t\nROWS\n N obj\n G c1\n L c2\nCOLUMNS\n    MARKER 'MARKER' 'INTORG'\n    x obj 1\n    x c1 1\n"
      "    x c2 1\n    MARKER 'MARKER' 'INTEND'\nRHS\n    RHS c1 1\nBOUNDS\n PL BND x\nENDATA\n";
  EXPECT_THROW(solve_mps_with_cbc(mps, {"x"}, {}, "/nonexistent/cbc"), IoError);
  if (!have_cbc()) GTEST_SKIP() << "cbc not installed (Debian coinor-cbc)";
  EXPECT_EQ(solve_mps_with_cbc(mps, {"x"}, {}).status, SolveStatus::infeasible);
  std::string feasible = mps;
  feasible.replace(feasible.find(" L c2"), 5, " G c2");
  SolveResult r = solve_mps_with_cbc(feasible, {"x"}, {});
  EXPECT_EQ(r.status, SolveStatus::optimal);
  EXPECT_EQ(r.values, std::vector<double>{1});
}

TEST(QuantizeCbc, EditedLpIsNotForTheProgram) {
  TMesh t = test::single_patch();
  QuantizeOptions o;
  o.solver = Solver::cbc_program;
  const std::string lp = "min: ;\n";
  EXPECT_THROW(run_quantize(t, "x", o, &lp, "e.lp"), UsageError);
}

}  // namespace
}  // namespace tmq

namespace tmq {
namespace {

// `baseline` and `apply` as library calls: the baseline satisfies every row
// and the check; applying its values as a plain solution file gives the same
// quantization, and a file naming no variable is refused.
TEST(QuantizeRuns, BaselineThenApplyItsValues) {
  for (const TMesh& t0 : {test::two_cones(15).t, test::tjunction(15).t, test::cube_like(15)}) {
    TMesh a = t0;
    const BaselineRun b = run_baseline(a, "x", {});
    EXPECT_TRUE(violated_rows(b.model, b.x).empty());
    EXPECT_TRUE(check_quantization(a).ok());
    std::string text;
    for (size_t v = 0; v < b.model.vars.size(); ++v) text += b.model.vars[v].name + " " + std::to_string(b.x[v]) + "\n";
    TMesh c = t0;
    const ApplyRun r = run_apply(c, "x", {}, text, "base.sol");
    EXPECT_EQ(r.solution.format, SolutionFormat::plain);
    EXPECT_EQ(r.x, b.x);
    EXPECT_TRUE(r.unknown.empty());
    EXPECT_TRUE(r.violated_rows.empty());
    EXPECT_TRUE(r.report.ok());
    for (size_t i = 0; i < a.arcs.size(); ++i) EXPECT_EQ(a.arcs[i].q, c.arcs[i].q) << "arc " << i;
    TMesh d = t0;
    EXPECT_EQ(test::catch_error([&] { run_apply(d, "x", {}, "nothing 1\n", "bad.sol"); }).code(), ExitCode::parse);
  }
}

}  // namespace
}  // namespace tmq
