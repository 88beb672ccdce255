// Solves a LinearProgram (linear_program.h: what lp_solve's parser read from
// the LP text) with the CBC library in-process (Debian coinor-libcbc-dev,
// CbcMain with CBC's default strategy): no files; each solve runs in a forked child process (below). CBC runs with its default
// strategy (presolve, cuts, heuristics) on one thread, so the same model gives
// the same solution every time. Nothing reaches stdout: CBC's log is
// discarded (log level 0, and file descriptor 1 points to /dev/null during
// the solve); SolveOptions::progress is served by an event handler called
// after every branch-and-bound node.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "tools/quantize/linear_program.h"
#include "tools/quantize/lp_solve_driver.h"

namespace tmq {

// Solver outcomes are in SolveResult::status (as for lp_solve); names and
// values are the program's columns. `start`: an optional initial solution
// (per column, empty: none) that CBC tries first (its MIP start); if it
// violates a row CBC ignores it.
// The CBC strategies tried in turn, each in a child process of its own
// (isolated_call.h): CBC's default; without preprocessing; without
// preprocessing, presolve and cuts. A strategy whose child is killed (Debian's
// CBC aborts on a failed assertion in Clp on some models) is followed by the
// next; the result says so in SolveResult::solver_note. When every one aborts
// the status is SolveStatus::numerical.
const std::vector<std::vector<std::string>>& cbc_strategies();

SolveResult solve_with_cbc_library(const LinearProgram& lp, const SolveOptions& options,
                                   const std::vector<double>& start = {});

// The parts of solve_with_cbc_library. One solve by CbcMain with CBC's
// standard strategy changed by `extra` (e.g. {"-preprocess", "off"}), in this
// process (unprotected):
SolveResult solve_cbc_in_process(const LinearProgram& lp, const SolveOptions& options, const std::vector<double>& start,
                                 const std::vector<std::string>& extra);
// `attempt` for each strategy in turn, each in a child process, until one is
// not killed (solve_with_cbc_library: solve_cbc_in_process on cbc_strategies()).
// The time limit counts over all attempts.
using CbcAttempt = std::function<SolveResult(const SolveOptions&, const std::vector<std::string>& extra)>;
SolveResult solve_with_cbc_strategies(const LinearProgram& lp, const SolveOptions& options,
                                      const std::vector<std::vector<std::string>>& strategies,
                                      const CbcAttempt& attempt);

}  // namespace tmq
