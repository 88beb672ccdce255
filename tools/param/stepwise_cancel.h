// Cone-pair cancellation radius by radius (issue 14): instead of one shot at
// one radius, which gives up on every pair when the result misses its target
// cones or folds more, the pairs are cancelled in stages of growing radius,
// and each stage is kept only when it succeeds.
//
// Stage k (k = 1, 2, ...) takes the radius min(k * step, max_radius). Its new
// pairs are matched greedily by increasing geodesic distance (as
// nearby_cone_pairs, cone_cancel.h) among the cones that are still free:
// cones of the pairs kept so far are taken, and a pair once refused is not
// proposed again (its cones may still pair with others at a larger radius).
// The stage's new pairs are tried together: field_for(target valences) makes
// the field with every kept pair and these cancelled (it throws
// AlgorithmError when that field misses its cones), and accept(field) says
// whether the result is kept (tmq-param: whether its Poisson solution folds
// no more than the last kept one). When the stage as a whole is refused and
// it has more than one new pair, they are tried one at a time, nearest
// first, each kept when it succeeds. So a large radius never ends with every
// cone back: at worst it ends with the pairs of the last stage that
// succeeded.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "formats/connectivity.h"
#include "formats/mesh.h"
#include "tools/param/cones.h"

namespace tmq {

struct StepwiseCancelOptions {
  double max_radius = 0;  // model units (0: nothing is cancelled)
  double step = 0;        // model units; <= 0 or >= max_radius: one stage
};

struct StepwiseCancelResult {
  std::vector<std::array<int, 2>> pairs;  // kept, in the order they were kept (positive cone first)
  int stages = 0;                         // stages that proposed at least one new pair
  int trials = 0;                         // calls of field_for
  int refused = 0;                        // trials refused (field_for threw, or accept said no)
  int refused_pairs = 0;                  // pairs never kept
};

// `accept` is called once per trial whose field reached its cones, with that
// field; the field of the last call that returned true is the result (the
// caller keeps it, with whatever it computed from it). Both callbacks see the
// target valences of every pair kept so far plus the trial's.
// The optional callbacks (tmq-param --alpha, cone_select.h): stage_begins
// before the first trial of each stage that proposes pairs, with its radius
// (model units); after_stage after each stage that kept at least one new
// pair, with its radius and the number of pairs kept so far: the last
// accepted field is then the result of a run with that max_radius.
struct StepwiseCancelCallbacks {
  std::function<void(double radius)> stage_begins;
  std::function<void(double radius, int pairs)> after_stage;
};
StepwiseCancelResult cancel_stepwise(
    const TriMesh& mesh, const Connectivity& conn, const ConeSet& cones,
    const StepwiseCancelOptions& options,
    const std::function<std::vector<double>(const std::vector<int>&)>& field_for,
    const std::function<bool(const std::vector<double>&)>& accept,
    const StepwiseCancelCallbacks& callbacks = {});

}  // namespace tmq
