// The baseline quantization of Section 5.1: consistent, with every arc >= 1.
// It satisfies every validity/layout/end row (each is a sum of positive terms
// >= 1), so the ILP is feasible on every valid T-mesh. Tests use it; it can
// also serve as a starting point for a solver.
#pragma once
#include <vector>

#include "tools/quantize/ilp_builder.h"

namespace tmq {

// All ones when that satisfies the consistency rows (T-meshes without
// T-junctions); otherwise the optimum of  min sum(q)  subject to the
// consistency rows and q >= 1, solved with lp_solve. Throws AlgorithmError if
// no consistent quantization with q >= 1 exists (a broken T-mesh).
std::vector<long> baseline_quantization(const IlpModel& m);

}  // namespace tmq
