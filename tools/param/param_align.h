// tmq-param's --align-cones step on one component (param.h's driver): pairs
// of cones whose iso-line nearly passes the other (cone_align.h) are made to
// share it exactly by a solve with alignment rows; with --alpha the aligned
// solution is a candidate too (cone_select.h).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "tools/param/param.h"
#include "tools/param/param_component.h"

namespace tmq::param {

// One alignment solve's outcome (align_component).
struct AlignOutcome {
  std::shared_ptr<ComponentState> st;  // the aligned solution (null: no pair kept)
  int kept = 0, dependent = 0;
  double residual = 0;
  std::vector<std::string> pairs;      // as ParamStats::align_pairs
};

// The pairs found on st's solution (cone_align.h) as exact rows of a new
// solve, with the fold fall-backs of align_kept_solution; out.st is null when
// no pair is kept. The solves use st's target scales (FieldSolution::face_h).
// stats: align_found, align_solves.
AlignOutcome align_component(const ComponentState& st, int component, const ParamOptions& options,
                             ParamStats& stats, StageClock& clock);

// A kept alignment's figures added to stats (align_kept, align_dependent, align_residual;
// its pairs moved into align_pairs).
void add_align_stats(ParamStats& stats, AlignOutcome& al);

// --align-cones on k's solution (with options.align_cones_deg > 0): the pairs
// found on it become exact rows of a new solve, kept when it folds no more
// than k's solution. When it folds more, the pairs whose cones or face path
// touch a folded face (or a face sharing a vertex with one) are dropped and
// the rest solved again (a few times); after that, the best aligned half,
// down to none. With --alpha (k.candidate >= 0) the aligned solution is
// laid out as a candidate and kept only when its layout has fewer patches
// than the stage it aligns. The aligned solution replaces k.st when kept;
// stats: align_found, align_solves, and of the kept pairs align_kept,
// align_dependent, align_residual, align_pairs.
void align_kept_solution(KeptSolution& k, int component, const ParamOptions& options,
                         ParamStats& stats, StageClock& clock);

}  // namespace tmq::param
