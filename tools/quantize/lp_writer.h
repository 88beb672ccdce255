// Writes an IlpModel as text in lp_solve's LP format (formats/FORMATS.md,
// "tmq-quantize / LP file"): a comment header (source, alpha, counts), an
// explicit "min:" objective, named rows with a provenance comment each
// (P<patch>_u/_v, T<trace>_valid/_layout/_end), and an "int" section listing
// every variable with the arcs it stands for. No bounds are written: lp_solve
// reads every variable as >= 0 by default, which is constraint (1).
// Deterministic: the same model gives the same bytes.
#pragma once
#include <iosfwd>

#include "formats/tmesh.h"
#include "tools/quantize/ilp_builder.h"

namespace tmq {

// `t` is the T-mesh the model was built from (for the comments).
void write_lp_text(std::ostream& out, const IlpModel& m, const TMesh& t);

}  // namespace tmq
