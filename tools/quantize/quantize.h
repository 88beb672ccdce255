// The `solve` pipeline of tmq-quantize as a library call: build the ILP,
// write it as LP text (or take a hand-edited LP text), solve that text with
// the CBC library (default) or lp_solve, apply the values to every arc and check the result with the
// independent checks of formats/quantization_check.h. Solver outcomes map to
// the exit codes of formats/errors.h (see exit_code()).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/quantization_check.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/quantize/ilp_builder.h"
#include "tools/quantize/lp_solve_driver.h"
#include "tools/quantize/solution_reader.h"

namespace tmq {

enum class Solver : char {
  cbc,          // the CBC library in-process on the LP text as lp_solve's parser reads it (default; cbc_library.h)
  lp_solve,     // the lp_solve library on the LP text
  cbc_program,  // the CBC program on the MPS text of the model (cbc_driver.h)
};
// "cbc", "lp_solve", "cbc-program".
const char* to_string(Solver s);

// One solve of `tmq-quantize solve` and the layout check after it.
struct SeparationRound {
  double objective = 0;            // of the solve
  double solve_ms = 0, check_ms = 0;  // the solve; building and checking its layout (and embedding it, with a mesh)
  double d_max = 0;                // the layout's largest separatrix deviation, degrees
  long patches = 0;                // the layout's patches (base complex of this solution)
  long rows = 0;                   // separation rows this check added (0: the last round)
  bool embedding = false;          // they are for the embedding (tmq-embed refused), not for deviation
  std::string first_row;           // the first of them
};

struct QuantizeOptions {
  IlpOptions ilp;
  SolveOptions solve;
  Solver solver = Solver::cbc;
  std::string cbc_program = "cbc";
  // Make QuantizeRun::lp_text also when the solver does not need it (the CBC
  // library solves an unedited model straight from it: linear_program_of).
  bool lp_text = true;
  // Separation rounds (tools/quantize/separation.h): after a solve, rows for the
  // separatrices deviating more than alpha are added and the ILP solved again,
  // at most max_rounds times (0: the layout is not checked at all). Not for a
  // hand-edited LP.
  int max_rounds = 50;
  // With the seamless mesh: after the deviation rounds, the straight embedding
  // is tried; where it refuses the solution, tmq-embed's run with its default
  // options (embed_run.h: layout and quad mesh); only when that fails too, a
  // separatrix without a straight segment in its homotopy class, or one that
  // makes a patch corner reflex, gets a separation row as well
  // (tools/quantize/separation.h).
  const SeamlessMesh* mesh = nullptr;
  // Called after each solve of the separation rounds, once the solution's layout
  // is built and before it is checked (objective, solve_ms and patches set);
  // returning false stops the rounds there, before that check: QuantizeRun::stopped
  // (layout_problem says so; the T-mesh keeps that solution). tmq-param's early
  // rejection of aligned candidates (tools/param/cone_select.h). Unset: every round runs.
  std::function<bool(const SeparationRound&)> continue_rounds;
};

struct QuantizeRun {
  IlpModel model;
  std::string lp_text;        // what was solved (empty when not needed: QuantizeOptions::lp_text)
  std::string lp_name;        // its name in messages ("(emitted)" or the file)
  bool edited = false;        // lp_text came from the caller (hand-edited LP)
  SolveResult result;
  // What the solver said about how it got there (SolveResult::solver_note:
  // a CBC strategy aborted and another one solved), per solve; warnings.
  std::vector<std::string> solver_notes;
  std::vector<SeparationRound> round_log;  // per solve, when the layout was checked
  bool applied = false;       // q was written into the T-mesh
  std::vector<std::string> unknown_columns;  // LP columns that are no variable of the model
  std::vector<int> violated_model_rows;      // rows of the emitted model the solution violates
  QuantizationReport report;  // valid when applied
  double build_ms = 0, write_ms = 0;
  // Separation rounds: solves after the first one, rows they added, the
  // largest separatrix deviation after the last solve (degrees, -1: not checked).
  int rounds = 0;
  long separation_rows = 0;
  long embedding_rows = 0;   // of which for separatrices tmq-embed could not embed straight
  // With the mesh, how the last solution checked embeds: "straight" (the straight embedding
  // without the corner split), "tmq-embed" (that one refuses it, tmq-embed's default run, layout
  // and quad mesh, embeds it: no rows), "refused" (both refuse it: rows, or layout_problem);
  // empty: not checked.
  std::string embedding_check;
  double d_max = -1;
  double separation_ms = 0, total_solve_ms = 0;
  // Set when the layout of the quantization could not be built for the
  // separation check, or (layout_built) was built but no route embeds it and the
  // error names no separatrix to separate (the rounds stop; tmq-embed will refuse
  // it for the same reason).
  std::string layout_problem;
  bool layout_built = false;
  bool stopped = false;      // QuantizeOptions::continue_rounds stopped the rounds
  long stopped_patches = 0;  // the patches of the solution it stopped at
};

// Quantizes t in place (t.arcs[].q) when the solver returns values (optimal or
// suboptimal). Unless the LP is hand-edited or options.max_rounds is 0, the
// separation rounds run after an optimal solve; run.model and run.lp_text are
// then the final model with its separation rows. AlgorithmError when they do
// not converge within options.max_rounds. `edited_lp`: if non-null, the LP text to solve instead of the
// emitted one, named `edited_name` in messages (UsageError with
// Solver::cbc_program). With Solver::cbc_program the MPS text of the same model is solved. Throws ParseError for an LP
// lp_solve cannot read and for values that are not a quantization (missing
// variable, non-integral, negative).
QuantizeRun run_quantize(TMesh& t, const std::string& source_name, const QuantizeOptions& options,
                         const std::string* edited_lp = nullptr, const std::string& edited_name = {});

// `apply`: the values of a solution computed elsewhere (lp_solve -S3/-S4
// output, a CBC solution file or `name value` lines), applied to t in place.
// ParseError for a file that is no solution of this model; a solution that
// violates rows or gives a flawed quantization is applied anyway (see the fields).
struct ApplyRun {
  IlpModel model;
  SolutionFile solution;
  std::vector<long> x;                   // per variable
  std::vector<std::string> unknown;      // names that are no variable of the model
  std::vector<int> violated_rows;        // rows of the model x violates
  QuantizationReport report;
};
ApplyRun run_apply(TMesh& t, const std::string& source_name, const IlpOptions& options,
                   const std::string& solution_text, const std::string& solution_name);

// `baseline`: the all-positive quantization of Section 5.1, applied to t in
// place. AlgorithmError (a bug) when it violates a row or fails the check.
struct BaselineRun {
  IlpModel model;
  std::vector<long> x;
  std::vector<int> forced_zero;          // classes consistency forces to 0
  double baseline_ms = 0;
};
BaselineRun run_baseline(TMesh& t, const std::string& source_name, const IlpOptions& options);

// The exit code of a solver outcome (ok for optimal).
ExitCode exit_code(SolveStatus s);

// One-paragraph explanation of a non-optimal outcome, naming rows where it can
// (for infeasible: the rows the all-positive baseline violates).
std::string describe_outcome(const QuantizeRun& run, double time_limit);

}  // namespace tmq
