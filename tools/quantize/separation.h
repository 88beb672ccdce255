// Separation rows: what `tmq-quantize solve` adds to the paper's ILP so that
// no separatrix of the layout deviates more than alpha.
//
// The paper's validity and layout rows (Sections 4.2-4.3) keep the
// separatrices between singularities whose traces cross within alpha; a
// separatrix can still connect two singularities whose traces never cross
// (the quantized iso-line leaves the trace's corridor), and then nothing
// bounds its deviation. After a solve, the layout of the quantization is built
// combinatorially (tools/embed: coarse quad mesh, base complex) and every
// separatrix between two singularities is developed along its homotopy class.
// For each one deviating more than alpha, a row requires its quantized
// displacement across (a linear form in the arc quantizations,
// tools/embed/length_form.h) to be at least 1 in the direction of its exact
// displacement across: the two singularities no longer share the iso-line,
// so that separatrix cannot form again. Solving again with the added rows is
// repeated until none deviates (QuantizeOptions::max_rounds).
#pragma once
#include <string>
#include <vector>

#include "formats/tmesh.h"
#include "tools/embed/quantized_layout.h"
#include "tools/quantize/ilp_builder.h"

namespace tmq {

struct SeparationCheck {
  std::vector<IlpRow> rows;  // one per offending separatrix (rows with equal terms once)
  int separatrices = 0;      // separatrices between two singularities that were checked
  double d_max = 0;          // their largest deviation, degrees
};

// `quantized`: the T-mesh with the model's solution applied (consistent and
// valid), `layout` built from it (embed::build_quantized_layout). Row names are S<k>_n<from>_n<to>, k counting on from `first_index`.
// Throws AlgorithmError when an offending
// separatrix's across-displacement does not depend on any variable.
SeparationCheck separation_rows(const TMesh& quantized, const embed::QuantizedLayout& layout, const IlpModel& m,
                                double alpha, int round, int first_index);

// The same kind of rows for separatrices (indices into build_base_complex's
// separatrices) that tmq-embed could not embed (embed::SeparatrixError: no
// straight segment in the homotopy class, or a reflex patch corner on the
// mesh); `reason` goes into the rows' comments. Named S<k>_n<from>_n<to>, k
// counting on from `first_index`; rows with equal terms once.
std::vector<IlpRow> embedding_rows(const TMesh& quantized, const embed::QuantizedLayout& layout, const IlpModel& m,
                                   const std::vector<int>& separatrices, const std::string& reason, int round,
                                   int first_index);

}  // namespace tmq
