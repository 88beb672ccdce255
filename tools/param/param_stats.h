// tmq-param's statistics (--stats): what each step of the recipe did, and
// their two texts (the human-readable block and the `tmq-param: stats:` lines).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "tools/param/cone_select.h"

namespace tmq {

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
