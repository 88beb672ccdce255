// Solves an MPS text with the CBC command-line solver (Debian coinor-cbc), the
// second solver behind the same interface as lp_solve_driver.h: the model goes
// to a private temporary directory, `cbc model.mps [timeMode elapsed sec S] solve
// solu model.sol`
// runs with its output in a log file there (nothing reaches our stdout), and
// the solution file is read back (solution_reader.h, CBC format).
#pragma once
#include <string>
#include <vector>

#include "tools/quantize/lp_solve_driver.h"

namespace tmq {

// `columns`: every column name of the model (CBC leaves out columns at 0; they
// are filled in with 0 so that SolveResult lists every column). `cbc`: the
// program to run (looked up in PATH). Throws IoError if CBC cannot be run or
// writes no solution, naming its log.
SolveResult solve_mps_with_cbc(const std::string& mps_text, const std::vector<std::string>& columns,
                               const SolveOptions& options, const std::string& cbc = "cbc");

}  // namespace tmq
