// Solves an LP-format text (lp_solve's LP format) with the lp_solve 5.5
// library: read_lp on the very same text (so what is written is what is
// solved), then solve() under an optional time limit. lp_solve writes nothing
// to stdout (verbosity CRITICAL, output file disabled), so a T-mesh may go to
// stdout; its parse messages are captured and turned into a ParseError with
// the line number.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "tools/quantize/linear_program.h"

namespace tmq {

enum class SolveStatus : char {
  optimal,      // proven optimal
  suboptimal,   // stopped (time limit) with an incumbent: values are feasible
  infeasible,
  unbounded,
  no_solution,  // stopped (time limit) before any feasible solution was found
  numerical,    // lp_solve reported a numerical or B&B failure
};
const char* to_string(SolveStatus s);

// A solver's state during a long solve, for progress lines.
struct SolveProgress {
  double seconds = 0;   // since the solve started
  long nodes = 0;       // branch-and-bound nodes so far
  double incumbent = std::numeric_limits<double>::quiet_NaN();  // best solution's objective (NaN: none yet)
  double bound = std::numeric_limits<double>::quiet_NaN();      // best bound known (NaN: not known)
};

struct SolveOptions {
  double time_limit = 0;  // seconds (fractions allowed); <= 0: no limit
  // Called from inside the solve, at most every `progress_every` seconds and
  // only after `progress_after` seconds (quick solves say nothing).
  std::function<void(const SolveProgress&)> progress;
  double progress_after = 3, progress_every = 2;
  // A point to test the rows against when the model is infeasible (e.g. the
  // all-positive baseline): the rows and bounds it violates are reported in
  // SolveResult::probe_violations. Columns not named here count as 0.
  // Called only when the model turns out infeasible.
  std::function<std::vector<std::pair<std::string, double>>()> probe;
};

struct SolveResult {
  SolveStatus status = SolveStatus::numerical;
  int lp_status = 0;            // lp_solve's solve() return code
  std::string lp_status_text;   // lp_solve's text for it
  double objective = 0;         // for optimal / suboptimal
  // suboptimal: the best bound the solver proved (CBC: its best possible
  // objective; lp_solve: the root LP relaxation); NaN when not known.
  double bound = std::numeric_limits<double>::quiet_NaN();
  long nodes = 0;               // branch-and-bound nodes (when the solver says)
  std::vector<std::string> names;  // every column, in lp_solve's order
  std::vector<double> values;      // their values (optimal / suboptimal only)
  int n_rows = 0;
  double parse_ms = 0, solve_ms = 0;
  // CBC library: how the solve went where a strategy aborted (an assertion
  // inside CBC/Clp ends the child process it runs in) and another solved it;
  // empty when the first strategy did. Printed as a warning.
  std::string solver_note;
  std::vector<std::string> probe_violations;  // infeasible only: rows/bounds the probe violates
  bool has_values() const { return status == SolveStatus::optimal || status == SolveStatus::suboptimal; }
};

// Throws ParseError(file_name, line) if lp_solve cannot read `text`, and
// Error(internal) if lp_solve runs out of memory. Solver outcomes are not
// exceptions: they are in SolveResult::status.
SolveResult solve_lp_text(const std::string& text, const std::string& file_name, const SolveOptions& options);

// Reads `text` with lp_solve's LP parser (the same read_lp as solve_lp_text)
// into plain arrays, for another solver. Throws ParseError as solve_lp_text,
// and UsageError for what only lp_solve can solve (range rows R1: a <= ... <=
// b, semi-continuous or SOS variables), naming the first such row/column.
LinearProgram read_lp_program(const std::string& text, const std::string& file_name);

// The relative gap |incumbent - bound| / max(1, |incumbent|); NaN when the
// bound is not known.
double relative_gap(double incumbent, double bound);

}  // namespace tmq
