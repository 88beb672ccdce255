// The baseline quantization of Section 5.1: consistent, with every arc >= 1,
// except (see below) arcs that consistency itself forces to 0. It satisfies
// every validity/layout/end row as long as each row has an arc that may be
// positive, which shows the ILP feasible. Tests and `tmq-quantize baseline`
// use it; the infeasibility report of `solve` tests the rows against it.
//
// The paper (after CBK15) says a consistent quantization with every arc >= 1
// always exists. With arcs of parametric length 0 as variables that was not so
// (around the walls of tmq-gen's open box the consistency rows formed a cycle
// a1 = a6 + a7, a7 = a13 + a16, a16 = a2 + a12, a12 = a0 + a1 that forces the
// length-0 arcs a0 = a2 = a6 = a13 = 0). build_ilp now fixes length-0 arcs to
// 0, and the exact parametric lengths are a consistent, positive assignment
// of every other class, so no class can be forced to 0 any more; the general
// step below (classes outside the support of the cone {q >= 0 : consistent}
// get 0) stays as a guard for hand-edited T-meshes.
#pragma once
#include <vector>

#include "tools/quantize/ilp_builder.h"

namespace tmq {

// All ones when that satisfies the consistency rows (T-meshes without
// T-junctions). Otherwise: (1) the classes that may be positive, from the LP
// max sum(t) s.t. consistency, t_v <= q_v, t_v <= 1 (every class that can be
// positive gets t_v = 1 at the optimum); (2) the optimum of min sum(q) s.t.
// consistency, q_v >= 1 on those classes, q_v = 0 on the others (CBC library).
// `forced_zero` (if given) receives the classes consistency forces to 0.
// Throws AlgorithmError if CBC fails on these auxiliary programs.
std::vector<long> baseline_quantization(const IlpModel& m, std::vector<int>* forced_zero = nullptr);

}  // namespace tmq
