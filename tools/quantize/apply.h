// Applying a solution of the ILP to the T-mesh: every arc gets the value of
// its variable (its class of arcs forced equal by consistency).
#pragma once
#include <vector>

#include "formats/tmesh.h"
#include "tools/quantize/ilp_builder.h"

namespace tmq {

// x: one value >= 0 per variable of m (m built from t). Sets t.arcs[a].q.
void apply_quantization(TMesh& t, const IlpModel& m, const std::vector<long>& x);

// The per-variable values of an already quantized T-mesh (-1 where the arcs
// of a class disagree or are not quantized).
std::vector<long> values_of(const TMesh& t, const IlpModel& m);

}  // namespace tmq
