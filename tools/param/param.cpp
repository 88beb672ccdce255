#include "tools/param/param.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/tmesh.h"
#include "tools/param/feature_graph.h"
#include "tools/param/features.h"
#include "tools/param/field_solve.h"
#include "tools/param/frames.h"
#include "tools/param/param_align.h"
#include "tools/param/param_cancel.h"
#include "tools/param/param_component.h"

namespace tmq {

namespace {

// UsageError for an option out of its range.
void check_options(const ParamOptions& options) {
  if (options.edge_length < 0 || options.scale < 0 || !std::isfinite(options.edge_length) ||
      !std::isfinite(options.scale))
    throw UsageError("--edge-length and --scale must be positive numbers");
  if (options.edge_length > 0 && options.scale > 0)
    throw UsageError("give either --edge-length or --scale, not both");
  if (!(options.cancel_cones >= 0) || !std::isfinite(options.cancel_cones) ||
      !(options.cancel_smoothing >= 0 && options.cancel_smoothing <= 1))
    throw UsageError("--cancel-cones must be >= 0 and --cancel-smoothing in [0, 1]");
  if (!(options.cancel_step >= 0) || !std::isfinite(options.cancel_step))
    throw UsageError("--cancel-step must be a finite number >= 0");
  if (options.select_alpha != 0 && !alpha_in_range(options.select_alpha))
    throw UsageError("--alpha must be in [" + format_double(kAlphaMin) + ", " + format_double(kAlphaMax) +
                     "] degrees");
  if (options.select_both_holonomies && !(options.select_alpha > 0))
    throw UsageError("--alpha-both-holonomies needs --alpha");
  if (options.select_each_trial && !(options.select_alpha > 0))
    throw UsageError("--alpha-each-trial needs --alpha");
  if (!(options.align_cones_deg >= 0 && options.align_cones_deg < 45) ||
      !(options.align_distance > 0) || !std::isfinite(options.align_distance))
    throw UsageError("--align-cones must be in [0, 45) degrees and --align-distance a positive number");
  if (options.align_each_stage && !(options.select_alpha > 0 && options.align_cones_deg > 0))
    throw UsageError("--align-each-stage needs --alpha and --align-cones");
  if (options.align_rounds < 1 || (options.align_rounds > 1 && !options.align_each_stage))
    throw UsageError("--align-rounds must be >= 1 and needs --align-each-stage");
  if (!(options.realign >= 0) || !std::isfinite(options.realign))
    throw UsageError("--realign must be a finite number >= 0");
  if (!(options.curvature_scale >= 0) || !std::isfinite(options.curvature_scale) ||
      !(options.curvature_exponent >= 0) || !std::isfinite(options.curvature_exponent))
    throw UsageError("--curvature-scale and --curvature-exponent must be finite numbers >= 0");
  if (!std::isfinite(options.curvature_weight))
    throw UsageError("--curvature-weight must be a finite number >= 0");
  if (options.feature_angle_deg < 0 || options.feature_angle_deg >= 180)
    throw UsageError("--feature-angle must be in [0, 180) degrees (0 = off)");
  if (!(options.sliver_angle_deg >= 0 && options.sliver_angle_deg < 60))
    throw UsageError("--sliver-angle must be in [0, 60) degrees (0 = the feature graph as detected)");
}

// The feature graph as curves (feature_graph.h): spurs shorter than one target
// edge go; the edges kept, each change counted in stats.
std::vector<char> clean_features(const TriMesh& input, const Connectivity& conn,
                                 const FaceFrames& frames, const std::vector<char>& detected,
                                 const ParamOptions& options, ParamStats& stats) {
  FeatureGraphOptions go;
  go.sliver_angle_deg = options.sliver_angle_deg;
  go.spur_length = stats.edge_length;
  go.feature_angle_deg = options.feature_angle_deg;
  go.crease_strips = options.crease_strips;
  FeatureGraphCleaning cleaning = clean_feature_graph(input, conn, frames, detected, go);
  stats.feature_graph_caps = cleaning.caps;
  stats.feature_graph_doubled = cleaning.doubled;
  stats.feature_graph_spur_edges = cleaning.spur_edges;
  stats.feature_graph_strips = cleaning.strips;
  stats.feature_graph_parallel_edges = cleaning.parallel_edges;
  stats.feature_graph_bridged = cleaning.bridged_edges;
  stats.feature_graph_straightened = cleaning.straightened;
  stats.feature_graph_dropped = cleaning.dropped;
  for (const FeatureGraphChange& c : cleaning.changes) stats.feature_graph_changes.push_back(c.reason);
  return std::move(cleaning.feature);
}

}  // namespace

ParamResult parametrize(const TriMesh& input, const ParamOptions& options) {
  using namespace tmq::param;  // the steps per component (param_component.h)
  check_options(options);
  ParamResult result;
  ParamStats& stats = result.stats;
  StageClock clock(stats);
  if (input.num_faces() == 0)
    throw TopologyError("the mesh has no faces: nothing to parametrize", input.source);
  const Connectivity conn = build_connectivity(input);
  const FaceFrames frames = compute_face_frames(input);  // refuses degenerate triangles
  FeatureOptions fo;
  fo.feature_angle_deg = options.feature_angle_deg;
  fo.use_feature_lines = options.use_feature_lines;
  const std::vector<char> detected = detect_feature_edges(input, conn, frames, fo);
  std::vector<int> face_comp;
  const int ncomp = face_components(input, conn, &face_comp);
  stats.vertices = input.num_vertices();
  stats.faces = input.num_faces();
  stats.components = ncomp;
  for (int e = 0; e < conn.num_edges(); ++e) {
    stats.boundary_edges += conn.twin[conn.edge_halfedge[e]] < 0;
    stats.feature_edges += detected[e];
  }
  stats.edge_length = options.scale > 0 ? 1.0 / options.scale
                      : options.edge_length > 0
                          ? options.edge_length
                          : kDefaultEdgeLengthFraction * frames.bbox_diagonal;
  stats.h = 1.0 / stats.edge_length;
  const std::vector<char> feature = clean_features(input, conn, frames, detected, options, stats);
  clock.lap("clean-up");
  const std::vector<Component> comps = split_components(input, conn, face_comp, ncomp, feature);
  clock.lap("clean-up");
  result.mesh = input;
  result.mesh.uvs.assign(3 * input.num_faces(), Vec2{});
  // Every feature edge kept as an iso-line is written as an `l` line.
  result.mesh.feature_edges.clear();
  result.mesh.feature_line.clear();
  stats.select_alpha = options.select_alpha;
  stats.align_cones_deg = options.align_cones_deg;
  // Per component: its field, its cones (cancelled pairs, --alpha), their
  // alignment (--align-cones), the solution kept.
  std::vector<std::shared_ptr<ComponentState>> states;
  for (int c = 0; c < ncomp; ++c) {
    const ComponentField cf = component_field(comps[c], options, stats.h, stats, clock);
    KeptSolution k = solve_with_cancellation(comps[c], c, cf, options, stats.h, stats, clock);
    if (options.align_cones_deg > 0 && !k.aligned_each)
      align_kept_solution(k, c, options, stats, clock);
    add_solve_stats(stats, k.stats);
    stats.field_energy += k.energy;
    result.mesh.feature_edges.insert(result.mesh.feature_edges.end(), k.features.begin(),
                                     k.features.end());
    states.push_back(std::move(k.st));
  }
  // One dyadic grid for the whole output (exact_output_grid).
  double extent = 0;
  for (const auto& st : states) extent = std::max(extent, solution_extent(*st->sol));
  const double grid = exact_output_grid(extent);
  stats.grid = grid;
  for (size_t c = 0; c < comps.size(); ++c) {
    const Component& comp = comps[c];
    const FieldOutput out = finish_component(*states[c], grid, stats);
    states[c].reset();
    for (size_t i = 0; i < comp.face_id.size(); ++i)
      for (int k = 0; k < 3; ++k)
        result.mesh.uvs[3 * comp.face_id[i] + k] = out.corner_uv[3 * i + k];
    for (int f : out.flipped) result.flipped.push_back(comp.face_id[f]);
  }
  clock.lap("check");
  std::sort(result.flipped.begin(), result.flipped.end());
  stats.flips = static_cast<int>(result.flipped.size());
  for (const Vec2& p : result.mesh.uvs)
    stats.uv_extent = std::max({stats.uv_extent, std::fabs(p.u), std::fabs(p.v)});
  return result;
}

}  // namespace tmq
