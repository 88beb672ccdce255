// Writes an IlpModel as free-format MPS, the same model as write_lp_text's LP text,
// for other solvers (CBC, GLPK, Gurobi, HiGHS, ...).
#pragma once
#include <iosfwd>

#include "tools/quantize/ilp_builder.h"

namespace tmq {

// Free-format MPS of the same model (for CBC, GLPK, Gurobi, ...): rows named
// as in the LP file, objective row "obj", integer columns between
// MARKER INTORG/INTEND, and an explicit "PL" bound per column (0 <= q < inf),
// since some MPS readers make unbounded integer columns binary.
void write_mps_text(std::ostream& out, const IlpModel& m);

}  // namespace tmq
