// Reads a solution of the quantization ILP solved outside tmq-quantize.
// Accepted forms (detected from the content):
//   - lp_solve's printed output (`lp_solve -S3 FILE.lp` or -S4, also with -i):
//     the last "Actual values of the variables:" block; its status lines
//     ("This problem is infeasible", "... unbounded", "Timeout",
//     "Suboptimal solution", "Numerical failure encountered", ...) are
//     understood;
//   - CBC's solution file (`cbc FILE.mps solve solu FILE.sol`): a status line
//     "Optimal - objective value ..." then "index name value reduced-cost";
//     CBC leaves out columns at 0, so missing variables read as 0; with
//     `printingOptions all` the rows come first (their block is skipped);
//   - a plain list: one "name value" pair per line, '#' comments.
#pragma once
#include <string>
#include <vector>

#include "tools/quantize/ilp_builder.h"
#include "tools/quantize/lp_solve_driver.h"

namespace tmq {

enum class SolutionFormat : char { lp_solve, cbc, plain };
const char* to_string(SolutionFormat f);

struct NamedValue {
  std::string name;
  double value = 0;
  long line = 0;          // 1-based line in the file (0: not from a file)
  bool rounded_print = false;  // lp_solve printed it with %g (6 significant digits)
};

struct SolutionFile {
  SolutionFormat format = SolutionFormat::plain;
  std::vector<NamedValue> values;
  bool suboptimal = false;  // the solver said it stopped before proving optimality
  bool omits_zeros = false; // a variable that is not listed is 0 (CBC)
  std::string status;       // the solver's status line, if any
};

// Throws ParseError (file:line) for malformed content, and Error with the
// solver-outcome exit codes when the file reports that there is no solution:
// infeasible (10), unbounded (11), no solution within the time limit (12),
// numerical failure (13).
SolutionFile read_solution(const std::string& text, const std::string& file_name);

// The per-variable values of m (index = variable) from named values: every
// variable must be present exactly once, integral (within 1e-6) and >= 0;
// errors name the variable, its arcs and the line. Names that are not
// variables of m are skipped and listed in *unknown (if given). With
// missing_is_zero, a variable that is not given is 0.
std::vector<long> variable_values(const IlpModel& m, const std::vector<NamedValue>& values,
                                  const std::string& file_name, std::vector<std::string>* unknown = nullptr,
                                  bool missing_is_zero = false);

// The same for the columns of an lp_solve result (names/values).
std::vector<NamedValue> named_values(const SolveResult& r);

}  // namespace tmq
