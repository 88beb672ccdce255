// tmq-param's cone step on one component (param.h's driver): on closed
// components without fixed faces, cone pairs are cancelled radius by radius
// (stepwise_cancel.h, the fields of cone_cancel.h); with --alpha, the stages
// (and with --alpha-each-trial the trials) are laid out as candidates and the
// one with the fewest patches is kept (cone_select.h).
#pragma once
#include "tools/param/param.h"
#include "tools/param/param_component.h"

namespace tmq::param {

// One component's solution from its field `cf`. On closed components without
// fixed faces, cone pairs are cancelled radius by radius (stepwise_cancel.h):
// a stage is kept when its field reaches its cones and its solution has no
// more flipped triangles than the last one kept (the first: the field with
// all its cones). With options.select_alpha, the solution kept is the
// candidate (K = 0 and each stage that kept a pair) whose layout at that alpha
// has the fewest patches (cone_select.h); the last stage kept when none is
// laid out. Elsewhere: the solve of the field with all its cones. stats: the
// candidates (cone_candidates), cancelled pairs, trials, refusals.
KeptSolution solve_with_cancellation(const Component& comp, int component, const ComponentField& cf,
                                     const ParamOptions& options, double h, ParamStats& stats,
                                     StageClock& clock);

}  // namespace tmq::param
