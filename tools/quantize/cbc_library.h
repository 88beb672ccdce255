// Solves a LinearProgram (linear_program.h: what lp_solve's parser read from
// the LP text) with the CBC library in-process (Debian coinor-libcbc-dev,
// CbcMain with CBC's default strategy): no files, no child process. CBC runs with its default
// strategy (presolve, cuts, heuristics) on one thread, so the same model gives
// the same solution every time. Nothing reaches stdout: CBC's log is
// discarded (log level 0, and file descriptor 1 points to /dev/null during
// the solve); SolveOptions::progress is served by an event handler called
// after every branch-and-bound node.
#pragma once
#include "tools/quantize/linear_program.h"
#include "tools/quantize/lp_solve_driver.h"

namespace tmq {

// Solver outcomes are in SolveResult::status (as for lp_solve); names and
// values are the program's columns. `start`: an optional initial solution
// (per column, empty: none) that CBC tries first (its MIP start); if it
// violates a row CBC ignores it.
SolveResult solve_with_cbc_library(const LinearProgram& lp, const SolveOptions& options,
                                   const std::vector<double>& start = {});

}  // namespace tmq
