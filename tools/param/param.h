// tmq-param's driver: a seamless parametrization of a plain triangle mesh,
// following /work/shared/design/seamless-param.md, per connected component:
//   frames -> features -> power cross field -> cones (nearby pairs cancelled
//   radius by radius, stepwise_cancel.h, cone_cancel.h) -> cut graph -> comb ->
//   Poisson energy with exact seamless + iso-line constraints -> stiffening.
// Where each step is: parametrize (param.cpp) checks the options, cleans the
// feature graph, splits the mesh into components (param_component.h) and per
// component computes the field (param_component.h), chooses its cones among
// solves of fields (param_cancel.h: the stepwise cancellation, --alpha; each
// solve field_solve.h's, shared with tmq-repair), aligns them (param_align.h,
// --align-cones), then writes every component on one dyadic grid. The
// statistics and their texts: param_stats.h.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/conformal_refine.h"
#include "tools/param/feature_graph.h"
#include "tools/param/param_stats.h"

namespace tmq {

// Default target edge length: this fraction of the bounding-box diagonal.
constexpr double kDefaultEdgeLengthFraction = 0.025;
// Default weight of the cross field's alignment to principal curvature
// directions (cross_field.h). Small: the field stays the smoothest one in
// effect, but among the smooth fields the one that follows the principal
// directions, so that iso-lines close round cylinder-like parts instead of
// winding round them as helices (issue 14: the layouts' separatrices then
// spiral; measured on the shared models, formats/FORMATS.md "tmq-param").
// Used by default on components without a fixed face (no boundary, no feature
// edge); where boundary or feature edges fix faces, they align the field and
// the default adds no curvature term.
constexpr double kDefaultCurvatureWeight = 0.001;
// Default radius of the curvature estimate, in target edge lengths: principal
// directions at the scale of the quads rather than of the mesh's noise.
constexpr double kDefaultCurvatureScale = 1.0;
// Default radius of the cone-pair cancellation, in target edge lengths
// (cone_cancel.h): the smoothest field's nearby 3-5 pairs cost the layout
// long separatrices and extra patches (issue 14; measured on the shared
// models in formats/FORMATS.md "tmq-param").
constexpr double kDefaultCancelCones = 2.0;
// Default growth of the cancellation's radius per stage, in target edge
// lengths (stepwise_cancel.h).
constexpr double kDefaultCancelStep = 1.0;
// With --alpha (cone_select.h): the default largest cancellation radius, in
// target edge lengths, whose stages are the candidates.
constexpr double kDefaultSelectCancelCones = 8.0;

// Default largest distance along the iso-line of a cone alignment, in target
// edge lengths (cone_align.h).
constexpr double kDefaultAlignDistance = 8.0;

struct ParamOptions {
  double edge_length = 0;       // target edge length (model units); 0 = default
  double scale = 0;             // or h directly (UV units per model unit); 0 = unused
  double curvature_weight = -1;  // alignment to principal curvature directions; 0 = off;
                                 // < 0 (default) = kDefaultCurvatureWeight on components
                                 // without boundary or feature edges, else 0
  double curvature_scale = kDefaultCurvatureScale;  // radius of the curvature estimate,
                                // in target edge lengths (0 = per vertex; curvature.h)
  double curvature_exponent = 1;  // |q| = |k1 - k2|^exponent (curvature.h)
  double cancel_cones = kDefaultCancelCones;  // cancel cone pairs of opposite index within
                                // this many target edge lengths (0 = off; cone_cancel.h)
  double cancel_step = kDefaultCancelStep;  // the cancellation's radius grows by this many
                                // target edge lengths per stage (stepwise_cancel.h; 0 = one stage)
  double cancel_smoothing = 1;  // after a cancellation: 1 = the smoothest field with the
                                // remaining cones, 0 = the one closest to the field before
  bool keep_handle_holonomy = false;  // after a cancellation: the handle loops' holonomy as
                                // before, instead of the nearest quarter turn (cone_cancel.h)
  double realign = 0;           // after a cancellation: re-align the field to the principal
                                // directions with its cones kept, at this multiple of the
                                // curvature weight (0 = off; cone_cancel.h align_with_cones)
  double feature_angle_deg = 0; // dihedral angle above which an edge is a feature; 0 = off
  bool use_feature_lines = true;  // OBJ `l` lines are features
  double sliver_angle_deg = kDefaultSliverAngle;  // feature graph cleaning (feature_graph.h);
                                // 0 = the feature edges as detected
  bool crease_strips = true;    // its rules 3-4 (crease_strips.h)
  int stiffening_rounds = 10;   // re-solves of the flip-removal loop (0 = none)
  int conformal_iterations = 0;  // local-global steps towards a conformal map after each
                                // solve (conformal_refine.h); 0 = none
  RefineTarget refine_target = RefineTarget::similarity;  // their local step's target
  double cone_metric = 0;       // the Poisson target's scale per face from the flat metric of
                                // the field's cones at this strength (cone_metric.h); 0 = one h
  double select_alpha = 0;      // > 0: on components where cones are cancelled, keep the
                                // stage of the cancellation (K = 0 and each stage that kept a
                                // pair, up to cancel_cones) whose layout at this alpha has the
                                // fewest patches (cone_select.h); 0 = the last stage kept
  double align_cones_deg = 0;   // > 0: cone alignment (cone_align.h) with this largest angle
                                // atan(|across| / |along|), degrees; 0 = off
  double align_distance = kDefaultAlignDistance;  // its largest |along|, target edge lengths
  bool align_each_stage = false;   // with select_alpha: every stage's candidate is aligned too
                                   // (each aligned solution one more candidate)
  int align_rounds = 1;            // with align_each_stage: an aligned candidate is aligned again
                                   // (pairs found on it) up to this many times, each a candidate
  bool reject_aligned_early = true;  // with select_alpha and align_cones_deg: an aligned candidate's
                                     // separation rounds stop once its layout has more patches than
                                     // it would need to be kept (cone_select.h, reject_above)
  bool select_both_holonomies = false;  // with select_alpha: the stages once more with the
                                // other choice of the handle loops' holonomy (cone_cancel.h),
                                // their layouts candidates too
  bool select_each_trial = false;  // with select_alpha: every trial of the cancellation is laid
                                // out and kept only when its layout is the best so far (a
                                // stage refused as a whole is retried pair by pair)
};

struct ParamResult {
  TriMesh mesh;                 // the input with uvs (3 per face) set; feature_edges =
                                // the feature edges that are iso-lines (`l` lines)
  std::vector<int> flipped;     // faces with non-positive parametric area (input ids)
  ParamStats stats;
};

// Input: a triangle mesh (UVs, if any, are ignored and replaced).
// Throws TopologyError for non-manifold / non-orientable / degenerate input,
// ParseError for `l` lines that are not edges, UsageError for bad options,
// AlgorithmError when an internal invariant fails.
ParamResult parametrize(const TriMesh& input, const ParamOptions& options = {});

}  // namespace tmq
