// tmq-param's driver: a seamless parametrization of a plain triangle mesh,
// following /work/shared/design/seamless-param.md, per connected component:
//   frames -> features -> power cross field -> cones (nearby pairs cancelled
//   radius by radius, stepwise_cancel.h, cone_cancel.h) -> cut graph -> comb ->
//   Poisson energy with exact seamless + iso-line constraints -> stiffening.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "formats/mesh.h"
#include "tools/param/cone_select.h"
#include "tools/param/feature_graph.h"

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
  double realign = 0;           // after a cancellation: re-align the field to the principal
                                // directions with its cones kept, at this multiple of the
                                // curvature weight (0 = off; cone_cancel.h align_with_cones)
  double feature_angle_deg = 0; // dihedral angle above which an edge is a feature; 0 = off
  bool use_feature_lines = true;  // OBJ `l` lines are features
  double sliver_angle_deg = kDefaultSliverAngle;  // feature graph cleaning (feature_graph.h);
                                // 0 = the feature edges as detected
  bool crease_strips = true;    // its rules 3-4 (crease_strips.h)
  int stiffening_rounds = 10;   // re-solves of the flip-removal loop (0 = none)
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
  bool select_each_trial = false;  // with select_alpha: every trial of the cancellation is laid
                                // out and kept only when its layout is the best so far (a
                                // stage refused as a whole is retried pair by pair)
};

struct ParamStats {
  int vertices = 0, faces = 0, components = 0;
  int boundary_edges = 0, feature_edges = 0, fixed_faces = 0;  // feature_edges: as detected
  // The feature graph's cleaning (feature_graph.h): edges dropped per rule, one line per change.
  int feature_graph_caps = 0, feature_graph_doubled = 0, feature_graph_spur_edges = 0;
  int feature_graph_strips = 0, feature_graph_parallel_edges = 0;  // crease_strips.h
  int feature_graph_bridged = 0;  // edges added (crease_strips.h)
  int feature_graph_straightened = 0;  // sliver caps at added edges straightened
  int feature_graph_dropped = 0;  // edges dropped by all rules
  std::vector<std::string> feature_graph_changes;
  // Of the result (UV angle sums in quarter turns; equal to the field's where
  // no triangle is flipped):
  std::map<int, int> cones;             // valence -> count (interior, valence != 4)
  std::map<int, int> boundary_corners;  // valence -> count (boundary, valence != 2)
  int cancelled_cone_pairs = 0;         // cone_cancel.h
  int cancel_trials = 0;                // cancellation trials (stepwise_cancel.h): fields
                                        // with more pairs cancelled, each solved
  int cancel_refused = 0;               // trials not kept: the field did not reach its
                                        // cones, or its solution has more flipped
                                        // triangles than the last one kept
  double select_alpha = 0;              // ParamOptions::select_alpha
  double align_cones_deg = 0;           // ParamOptions::align_cones_deg
  int align_found = 0;                  // cone pairs chosen (cone_align.h), all components
  int align_kept = 0;                   // of them: in the output (its solve folds no more)
  int align_dependent = 0;              // kept rows already implied by the others
  double align_residual = 0;            // max |across| of the kept pairs after the solve
  int align_solves = 0;                 // solves with alignment rows (each with stiffening)
  std::vector<std::string> align_pairs; // per kept pair: "component a b across along"
  std::vector<ConeCandidate> cone_candidates;  // with select_alpha: every candidate, in order
  double field_energy = 0;              // sum over components of the power-field energy
  int field_iterations = 0;             // inverse power iterations (max over components)
  int cut_edges = 0, chains = 0, wedges = 0;
  int constraint_rows = 0, dependent_rows = 0, free_unknowns = 0, iso_edges = 0;
  int released_features = 0;            // feature edges not kept as iso-lines (iso_lines.h)
  int released_isolated = 0;            // of them: isolated creases shorter than one target edge
  int turned_boundary_edges = 0;        // boundary edges turned to the other axis at cusps
  int cusps = 0;                        // boundary sectors of valence <= 0 left
  int flips = 0;                        // flipped or degenerate UV triangles in the output
  std::vector<std::vector<int>> flips_per_round;  // per component: count after each solve
  double h = 0, edge_length = 0;
  double uv_extent = 0;                 // max |coordinate|
  double grid = 0;                      // the dyadic grid of an exact output
  int exact_components = 0;             // components written on that grid (Q dyadic):
                                        // seam residual and iso-lines then exactly 0
  double seam_residual = 0;             // max |rotate(e_f, r) - e_g| over interior edges
  double boundary_misalignment = 0;     // max |difference of the iso coordinate| on
                                        // boundary and feature edges
  struct StageTime {
    std::string stage;
    double wall = 0, cpu = 0;  // seconds (cpu: this process)
  };
  std::vector<StageTime> seconds;       // per stage, in order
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

// Human-readable statistics (several lines, each starting with "  ").
std::string format_param_stats(const ParamStats& stats);

// The same as `tmq-param: stats: <key> <value>` lines (formats/FORMATS.md,
// "Stats logs"): faces, vertices, components, cones, cones_valence_<k>,
// cancelled_cone_pairs, cancel_trials, cancel_refused, select_alpha,
// candidate_<i> (with --alpha), align_cones, align_found, align_kept,
// align_dependent, align_solves, align_pair_<i> (with --align-cones), boundary_corners, feature_edges, feature_graph_dropped,
// feature_graph_strips, feature_graph_bridged,
// released_features, cut_edges, edge_length,
// solves, flips, seam_residual, uv_extent, time_<stage>_ms, time_total_ms,
// cpu_total_ms.
std::string format_param_stats_lines(const ParamStats& stats);

}  // namespace tmq
