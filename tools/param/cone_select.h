// tmq-param --alpha (issue 14): a cone set chosen by the layout it gives.
// The candidates are the stages of the stepwise cone cancellation
// (stepwise_cancel.h): the field with all its cones (K = 0) and the result
// after each stage that kept a pair (K = the stage's radius). Each candidate's
// seamless parametrization is traced and quantized at the user's alpha by the
// same library calls as `tmq-trace --alpha A | tmq-quantize solve - --mesh
// IN.obj` (tools/trace, tools/quantize, with its separation rounds), and the
// quantized layout's patches are counted on its base complex (the layout
// tmq-embed writes). The candidate with the fewest patches is kept
// (pick_cone_candidate).
#pragma once
#include <string>
#include <vector>

#include "formats/mesh.h"

namespace tmq {

// What the pipe gives for one seamless parametrization at one alpha.
struct LayoutCount {
  bool ok = false;       // traced, quantized (optimal, checked, separation rounds done) and laid out
  long patches = 0;      // layout patches (base complex of the quantized T-mesh), when ok
  int cones = 0;         // cones the trace sees (interior vertices of valence != 4)
  double d_max = -1;     // the layout's largest separatrix deviation, degrees (-1: not known)
  std::string problem;   // why not ok
  double seconds = 0;    // wall clock of the round trip, trace and quantization
  // Early rejection (reject_above below): the first solution's layout had more
  // patches than allowed, the separation rounds were not run (ok = false).
  bool rejected = false;
  long rejected_patches = 0;  // that solution's patches
};

// `mesh`: a triangle mesh with per-corner uvs (one component of tmq-param's
// output, on its exact grid). It goes through the OBJ text tmq-param would
// write and make_seamless_mesh, as tmq-trace reads it; then build_tmesh and
// run_quantize with the mesh (tmq-quantize solve --mesh). Never throws for a
// parametrization the pipe refuses: ok = false with the message.
//
// `reject_above` >= 0: early rejection. When the first solution of the ILP has
// a layout with more patches than that, the candidate is rejected there, before
// that solution's deviation and embedding checks and the separation rounds: it
// cannot beat a candidate with reject_above patches as long as the rounds do not
// end coarser than the first solution. Measured on the elk's aligned candidates
// (tmq-param --align-each-stage, 71 candidates, 19 with separation rounds,
// 137 solves): the last solution never had fewer patches than the first;
// after a rise the patches did fall (2177 -> 1938), so later solutions are not
// compared. -1: off.
LayoutCount count_layout_patches(const TriMesh& mesh, double alpha, long reject_above = -1);

// One candidate cone set of a component.
struct ConeCandidate {
  int component = 0;
  double radius = 0;     // K: the cancellation radius of its stage, in target edge lengths
  int pairs = 0;         // cone pairs cancelled
  bool each_trial = false;  // from the second pass of --alpha-each-trial (a trial, not a stage)
  bool holonomy_kept = false;  // its field kept the handle loops' holonomy (--keep-handle-holonomy,
                               // or the other pass of --alpha-both-holonomies)
  int aligned = 0;       // cone pairs aligned (--align-cones, cone_align.h) on the kept stage; 0 = none
  int align_round = 0;   // --align-each-stage: 1 = the stage aligned, k = aligned k times (--align-rounds)
  LayoutCount count;
  bool chosen = false;
};

// The index of the candidate to keep: among those with count.ok, the fewest
// patches; ties: fewer cones, then the smaller radius, then the earlier one.
// -1 when no candidate is ok.
int pick_cone_candidate(const std::vector<ConeCandidate>& candidates);

}  // namespace tmq
