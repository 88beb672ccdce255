#include "tools/param/param.h"

#include <algorithm>
#include <chrono>
#include <complex>
#include <ctime>
#include <cmath>
#include <memory>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/tmesh.h"
#include "tools/param/comb.h"
#include "tools/param/cone_align.h"
#include "tools/param/cone_cancel.h"
#include "tools/param/cones.h"
#include "tools/param/cross_field.h"
#include "tools/param/curvature.h"
#include "tools/param/cut_graph.h"
#include "tools/param/feature_graph.h"
#include "tools/param/features.h"
#include "tools/param/field_solve.h"
#include "tools/param/flips.h"
#include "tools/param/frames.h"
#include "tools/param/iso_lines.h"
#include "tools/param/seamless_solve.h"
#include "tools/param/stepwise_cancel.h"

namespace tmq {

namespace {

class StageClock {
 public:
  explicit StageClock(ParamStats& s)
      : stats_(s), last_(std::chrono::steady_clock::now()), last_cpu_(std::clock()) {}
  void lap(const std::string& name) {
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t cpu = std::clock();
    const double dt = std::chrono::duration<double>(now - last_).count();
    const double dc = static_cast<double>(cpu - last_cpu_) / CLOCKS_PER_SEC;
    last_ = now;
    last_cpu_ = cpu;
    for (auto& st : stats_.seconds)
      if (st.stage == name) {
        st.wall += dt;
        st.cpu += dc;
        return;
      }
    stats_.seconds.push_back({name, dt, dc});
  }

 private:
  ParamStats& stats_;
  std::chrono::steady_clock::time_point last_;
  std::clock_t last_cpu_;
};

struct Component {
  TriMesh mesh;
  std::vector<int> face_id;    // sub face -> input face
  std::vector<int> vertex_id;  // sub vertex -> input vertex
};

// Everything one component's solution needs until the output is written (the
// solver refers to conn and frames: held by pointer).
struct ComponentState {
  const Component* comp = nullptr;
  Connectivity conn;
  FaceFrames frames;
  std::unique_ptr<FieldSolution> sol;
};

// A component's cross field before any cone cancellation.
struct ComponentField {
  Connectivity conn;
  FaceFrames frames;
  std::vector<char> feature;
  FieldConstraints constraints;
  CrossFieldOptions cfo;
  CrossField field;
  bool cancellable = false;  // closed, no fixed face: cone pairs may be cancelled
};

// Phase 1a: frames, features, the cross field.
ComponentField component_field(const Component& comp, const ParamOptions& options, double h,
                               ParamStats& stats, StageClock& clock) {
  ComponentField cf;
  const TriMesh& mesh = comp.mesh;
  cf.conn = build_connectivity(mesh);
  cf.frames = compute_face_frames(mesh);
  clock.lap("frames");
  FeatureOptions fo;
  fo.feature_angle_deg = 0;  // features were detected on the whole mesh
  fo.use_feature_lines = true;
  cf.feature = detect_feature_edges(mesh, cf.conn, cf.frames, fo);
  cf.constraints = alignment_constraints(mesh, cf.conn, cf.frames, cf.feature);
  stats.fixed_faces += cf.constraints.num_fixed;
  clock.lap("features");
  cf.cfo.curvature_weight = options.curvature_weight >= 0 ? options.curvature_weight
                            : cf.constraints.num_fixed == 0 ? kDefaultCurvatureWeight
                                                            : 0.0;
  cf.cfo.curvature.radius = options.curvature_scale / h;
  cf.cfo.curvature.exponent = options.curvature_exponent;
  cf.field = compute_cross_field(mesh, cf.conn, cf.frames, cf.constraints, cf.cfo);
  stats.field_iterations = std::max(stats.field_iterations, cf.field.iterations);
  bool closed = true;
  for (int t : cf.conn.twin) closed = closed && t >= 0;
  cf.cancellable = closed && cf.constraints.num_fixed == 0;
  clock.lap("cross field");
  return cf;
}

// The statistics of one solve (solve_component), added to the total only for
// the solve that is kept.
void add_solve_stats(ParamStats& total, const ParamStats& s) {
  total.released_features += s.released_features;
  total.released_isolated += s.released_isolated;
  total.cusps += s.cusps;
  total.turned_boundary_edges += s.turned_boundary_edges;
  total.cut_edges += s.cut_edges;
  total.chains += s.chains;
  total.wedges += s.wedges;
  total.constraint_rows += s.constraint_rows;
  total.dependent_rows += s.dependent_rows;
  total.free_unknowns += s.free_unknowns;
  total.iso_edges += s.iso_edges;
  for (const auto& r : s.flips_per_round) total.flips_per_round.push_back(r);
}

// Phase 1b: with the field `angle` (cf's or one with cone pairs cancelled):
// cones, iso-lines, cut, constraints, Poisson solves with stiffening. Its
// statistics go to `stats` (a fresh ParamStats: see add_solve_stats), the
// feature edges kept as iso-lines to out_features.
std::unique_ptr<ComponentState> solve_component(const Component& comp, const ComponentField& cf,
                                                const std::vector<double>& angle,
                                                const ParamOptions& options, double h,
                                                ParamStats& stats, StageClock& clock,
                                                std::vector<std::array<int, 2>>& out_features) {
  auto st = std::make_unique<ComponentState>();
  st->comp = &comp;
  const TriMesh& mesh = comp.mesh;
  st->conn = cf.conn;
  st->frames = cf.frames;
  const Connectivity& conn = st->conn;
  FieldSolveOptions fo;
  fo.stiffening_rounds = options.stiffening_rounds;
  fo.isolated_crease_length = 1.0 / h;  // shorter than one target edge
  fo.step_done = [&](const char* step) { clock.lap(step); };
  st->sol = solve_field(mesh, conn, st->frames, angle, cf.constraints, cf.feature, h, fo);
  const FieldSolution& s = *st->sol;
  stats.released_features += static_cast<int>(s.relaxed.released.size());
  stats.released_isolated += s.relaxed.isolated;
  stats.cusps += s.relaxed.cusps;
  stats.turned_boundary_edges += static_cast<int>(s.relaxed.turned.size());
  for (int e = 0; e < conn.num_edges(); ++e)
    if (cf.feature[e] && s.relaxed.edge_is_iso[e]) {
      const int he = conn.edge_halfedge[e];
      out_features.push_back({comp.vertex_id[mesh.faces[face_of(he)][he % 3]],
                              comp.vertex_id[mesh.faces[face_of(he)][(he % 3 + 1) % 3]]});
    }
  stats.cut_edges += s.cut.num_cut_edges;
  stats.chains += static_cast<int>(s.cut.chains.size());
  stats.wedges += s.wedges.count();
  stats.constraint_rows += s.solver->stats().num_rows;
  stats.dependent_rows += s.solver->stats().num_dependent;
  stats.free_unknowns += s.solver->stats().num_free;
  stats.iso_edges += s.solver->stats().num_iso_edges;
  stats.flips_per_round.push_back(s.best.flips_per_round);
  return st;
}

// The component alone as tmq-param would write it with the solution `st`
// (its own grid; `features`: the feature edges kept as iso-lines, input ids).
TriMesh component_output(const ComponentState& st, const std::vector<std::array<int, 2>>& features) {
  const Component& comp = *st.comp;
  TriMesh m = comp.mesh;
  m.uvs = output_on_grid(comp.mesh, st.conn, *st.sol, exact_output_grid(solution_extent(*st.sol))).corner_uv;
  auto local = [&](int v) {
    return static_cast<int>(std::lower_bound(comp.vertex_id.begin(), comp.vertex_id.end(), v) -
                            comp.vertex_id.begin());
  };
  m.feature_edges.clear();
  m.feature_line.clear();
  for (auto [a, b] : features) m.feature_edges.push_back({local(a), local(b)});
  return m;
}

// --align-cones (cone_align.h): the pairs found on st's solution become exact
// rows of a new solve, kept when it folds no more than st's solution. When it
// folds more, the pairs whose cones or face path touch a folded face (or a
// face sharing a vertex with one) are dropped and the rest solved again (up
// to kAlignRetries times); after that, the best aligned half, down to none.
constexpr int kAlignRetries = 4;

struct AlignOutcome {
  std::shared_ptr<ComponentState> st;  // the aligned solution (null: no pair kept)
  int kept = 0, dependent = 0;
  double residual = 0;
  std::vector<std::string> pairs;      // as ParamStats::align_pairs
};

AlignOutcome align_component(const ComponentState& st, int component, const ParamOptions& options,
                             double h, ParamStats& stats, StageClock& clock) {
  AlignOutcome out;
  const TriMesh& mesh = st.comp->mesh;
  const FieldSolution& s = *st.sol;
  ConeAlignOptions ao;
  ao.max_angle_deg = options.align_cones_deg;
  ao.max_along = options.align_distance;
  std::vector<ConeAlignment> pairs =
      find_cone_alignments(mesh, st.conn, s.combed, s.wedges, s.best.uv, s.cones.is_cone, ao);
  stats.align_found += static_cast<int>(pairs.size());
  clock.lap("align");
  // Whether a pair's row depends on a vertex marked in `near`: its cones and
  // the corners of its path's faces.
  auto touches = [&](const ConeAlignment& p, const std::vector<char>& near) {
    auto face_near = [&](int f) {
      for (int v : mesh.faces[f])
        if (near[v]) return true;
      return false;
    };
    if (near[p.cone_a] || near[p.cone_b] || face_near(face_of(p.row.corner_a)) ||
        face_near(face_of(p.row.corner_b)))
      return true;
    for (int hh : p.row.crossings)
      if (face_near(face_of(hh))) return true;
    return false;
  };
  int retries = 0;
  size_t n = pairs.size();
  while (n > 0) {
    std::vector<AlignmentRow> rows;
    for (size_t i = 0; i < n; ++i) rows.push_back(pairs[i].row);
    auto solver = std::make_unique<SeamlessSolver>(mesh, st.conn, st.frames, s.combed, s.cut,
                                                   s.wedges, s.cones.is_cone, s.iso, rows);
    StiffeningOptions so;
    so.max_rounds = options.stiffening_rounds;
    StiffeningResult best = solve_with_stiffening(*solver, mesh, st.conn, st.frames, s.wedges, h, so);
    ++stats.align_solves;
    clock.lap("align");
    if (best.flipped.size() > s.best.flipped.size()) {
      if (retries < kAlignRetries && n == pairs.size()) {
        ++retries;
        std::vector<char> near(mesh.num_vertices(), 0);
        for (int f : best.flipped)
          for (int v : mesh.faces[f]) near[v] = 1;
        std::vector<ConeAlignment> rest;
        for (ConeAlignment& p : pairs)
          if (!touches(p, near)) rest.push_back(std::move(p));
        pairs = std::move(rest);
        n = pairs.size();
      } else {
        n /= 2;
      }
      continue;
    }
    out.kept = static_cast<int>(n);
    out.dependent = solver->stats().num_alignment_dependent;
    for (size_t i = 0; i < n; ++i) {
      const Vec2 d = carried_offset(st.conn, s.combed, s.wedges, best.uv, pairs[i].row);
      out.residual = std::max(out.residual, std::fabs(d[pairs[i].row.axis]));
      out.pairs.push_back("component " + std::to_string(component) + " cones " +
                          std::to_string(st.comp->vertex_id[pairs[i].cone_a]) + " " +
                          std::to_string(st.comp->vertex_id[pairs[i].cone_b]) + " across " +
                          format_double(pairs[i].across) + " along " +
                          format_double(pairs[i].along));
    }
    auto a = std::make_shared<ComponentState>();
    a->comp = st.comp;
    a->conn = st.conn;
    a->frames = st.frames;
    a->sol = std::make_unique<FieldSolution>();
    FieldSolution& as = *a->sol;
    as.cones = s.cones;
    as.relaxed = s.relaxed;
    as.cut = s.cut;
    as.wedges = s.wedges;
    as.combed = s.combed;
    as.iso = s.iso;
    // The solver refers to st's members: rebuilt on the copy's.
    as.solver = std::make_unique<SeamlessSolver>(mesh, a->conn, a->frames, as.combed, as.cut,
                                                 as.wedges, as.cones.is_cone, as.iso, rows);
    as.best = std::move(best);
    out.st = std::move(a);
    return out;
  }
  return out;
}

// Phase 1: one component's field and solution. On closed components without
// fixed faces, cone pairs are cancelled radius by radius (stepwise_cancel.h):
// a stage is kept when its field reaches its cones and its solution has no
// more flipped triangles than the last one kept (the first: the field with
// all its cones). With options.select_alpha, the solution kept is the
// candidate (K = 0 and each stage that kept a pair) whose layout at that alpha
// has the fewest patches (cone_select.h); the last stage kept when none is
// laid out.
std::shared_ptr<ComponentState> solve_with_cancellation(
    const Component& comp, int component, const ParamOptions& options, double h, ParamStats& stats,
    StageClock& clock, std::vector<std::array<int, 2>>& out_features) {
  const TriMesh& mesh = comp.mesh;
  const ComponentField cf = component_field(comp, options, h, stats, clock);
  ParamStats kept;
  std::vector<std::array<int, 2>> kept_features;
  std::shared_ptr<ComponentState> st;  // the solution kept so far (none yet)
  auto solve_all_cones = [&] {
    st = solve_component(comp, cf, cf.field.angle, options, h, kept, clock, kept_features);
  };
  double energy = cf.field.energy;
  int chosen_candidate = -1;  // --alpha: the kept candidate's index in stats.cone_candidates
  if (options.cancel_cones > 0 && cf.cancellable) {
    const ConeSet cones = compute_cones(mesh, cf.conn, cf.frames, cf.field.angle);
    StepwiseCancelOptions sco;
    sco.max_radius = options.cancel_cones / h;
    sco.step = options.cancel_step / h;
    std::vector<std::complex<double>> q;  // principal directions, for --realign
    if (options.realign > 0 && cf.cfo.curvature_weight > 0)
      q = principal_direction_field(mesh, cf.conn, cf.frames, cf.cfo.curvature);
    double stage_radius = 0;  // of the stage being tried (--alpha)
    int trial_pairs = 0;      // pairs cancelled in the field of the last field_for call
    auto field_for = [&](const std::vector<int>& target) {
      trial_pairs = 0;
      for (size_t v = 0; v < target.size(); ++v) trial_pairs += cones.valence[v] != 4 && target[v] == 4;
      trial_pairs /= 2;
      std::vector<double> angle =
          field_with_cones(mesh, cf.conn, cf.frames, cf.field.angle, target, options.cancel_smoothing)
              .angle;
      if (!q.empty())
        angle = align_with_cones(mesh, cf.conn, cf.frames, angle, q,
                                 options.realign * cf.cfo.curvature_weight);
      clock.lap("cones");
      return angle;
    };
    // --alpha: candidates laid out (cone_select.h), the best one so far kept.
    const bool select = options.select_alpha > 0;
    bool each_trial = false;  // the second pass of --alpha-each-trial
    const size_t first = stats.cone_candidates.size();
    size_t pass_first = first;
    struct Snapshot {
      std::shared_ptr<ComponentState> st;
      ParamStats kept;
      std::vector<std::array<int, 2>> features;
      double energy = 0;
    } chosen;
    int chosen_index = -1;  // among this component's candidates
    // Lays out `s`: `chosen` when it is the component's best candidate so far;
    // true when it is the best of the current pass.
    auto evaluate = [&](const std::shared_ptr<ComponentState>& s, const ParamStats& s_stats,
                        const std::vector<std::array<int, 2>>& s_features, double s_energy,
                        double radius, int pairs) {
      ConeCandidate c;
      c.component = component;
      c.radius = radius * h;
      c.pairs = pairs;
      c.each_trial = each_trial;
      c.count = count_layout_patches(component_output(*s, s_features), options.select_alpha);
      stats.cone_candidates.push_back(c);
      auto best_from = [&](size_t from) {
        const std::vector<ConeCandidate> v(stats.cone_candidates.begin() + from,
                                           stats.cone_candidates.end());
        return pick_cone_candidate(v) == static_cast<int>(v.size()) - 1;
      };
      clock.lap("select");
      if (best_from(first)) {
        chosen = {s, s_stats, s_features, s_energy};
        chosen_index = static_cast<int>(stats.cone_candidates.size() - 1 - first);
      }
      return best_from(pass_first);
    };
    auto accept = [&](const std::vector<double>& angle) {
      ParamStats part;
      std::vector<std::array<int, 2>> features;
      std::shared_ptr<ComponentState> trial =
          solve_component(comp, cf, angle, options, h, part, clock, features);
      // The solution with all the field's cones is needed only to compare
      // flips with (a trial without flips folds no more than any).
      if (!trial->sol->best.flipped.empty() && !st) solve_all_cones();
      if (st && trial->sol->best.flipped.size() > st->sol->best.flipped.size()) return false;
      const double e = cross_field_energy(mesh, cf.conn, cf.frames, angle);
      // --alpha with each trial laid out: kept only when its layout is the best so far.
      if (each_trial && !evaluate(trial, part, features, e, stage_radius, trial_pairs)) return false;
      st = std::move(trial);
      kept = std::move(part);
      kept_features = std::move(features);
      energy = e;
      return true;
    };
    if (select) {
      solve_all_cones();
      evaluate(st, kept, kept_features, energy, 0, 0);
    }
    const Snapshot all_cones = {st, kept, kept_features, energy};
    StepwiseCancelCallbacks cb;
    if (select) {
      cb.stage_begins = [&](double radius) { stage_radius = radius; };
      cb.after_stage = [&](double radius, int pairs) {
        evaluate(st, kept, kept_features, energy, radius, pairs);
      };
    }
    StepwiseCancelResult r = cancel_stepwise(mesh, cf.conn, cones, sco, field_for, accept, cb);
    if (select && options.select_each_trial) {
      // The second pass, from all the cones again: every trial laid out, kept
      // only when it is the best of this pass (the candidates of both count).
      each_trial = true;
      pass_first = stats.cone_candidates.size();
      st = all_cones.st;
      kept = all_cones.kept;
      kept_features = all_cones.features;
      energy = all_cones.energy;
      cb.after_stage = nullptr;
      const StepwiseCancelResult r2 = cancel_stepwise(mesh, cf.conn, cones, sco, field_for, accept, cb);
      r.trials += r2.trials;
      r.refused += r2.refused;
      if (chosen_index < 0) r.pairs = r2.pairs;
    }
    if (chosen_index >= 0) {
      chosen_candidate = static_cast<int>(first) + chosen_index;
      stats.cone_candidates[first + chosen_index].chosen = true;
      st = chosen.st;
      kept = std::move(chosen.kept);
      kept_features = std::move(chosen.features);
      energy = chosen.energy;
      stats.cancelled_cone_pairs += stats.cone_candidates[first + chosen_index].pairs;
    } else {
      stats.cancelled_cone_pairs += static_cast<int>(r.pairs.size());
    }
    stats.cancel_trials += r.trials;
    stats.cancel_refused += r.refused;
  }
  if (!st) solve_all_cones();
  if (options.align_cones_deg > 0) {
    // --align-cones on the solution kept; with --alpha a candidate too: kept
    // only when its layout has fewer patches than the stage it aligns.
    AlignOutcome al = align_component(*st, component, options, h, stats, clock);
    bool keep = static_cast<bool>(al.st);
    if (keep && chosen_candidate >= 0) {
      ConeCandidate c = stats.cone_candidates[chosen_candidate];
      c.each_trial = false;
      c.aligned = al.kept;
      c.chosen = false;
      c.count = count_layout_patches(component_output(*al.st, kept_features), options.select_alpha);
      clock.lap("select");
      const ConeCandidate& was = stats.cone_candidates[chosen_candidate];
      keep = c.count.ok && (!was.count.ok || c.count.patches < was.count.patches);
      if (keep) {
        stats.cone_candidates[chosen_candidate].chosen = false;
        c.chosen = true;
      }
      stats.cone_candidates.push_back(c);
    }
    if (keep) {
      st = std::move(al.st);
      stats.align_kept += al.kept;
      stats.align_dependent += al.dependent;
      stats.align_residual = std::max(stats.align_residual, al.residual);
      for (std::string& p : al.pairs) stats.align_pairs.push_back(std::move(p));
    }
  }
  add_solve_stats(stats, kept);
  stats.field_energy += energy;
  out_features.insert(out_features.end(), kept_features.begin(), kept_features.end());
  return st;
}

// Phase 2: the solution on the output's grid (when Q is dyadic; output_on_grid),
// per corner of the component; stats: exact components, seam residual,
// boundary misalignment, the cones and boundary corners of the result.
FieldOutput finish_component(const ComponentState& st, double grid, ParamStats& stats) {
  const TriMesh& mesh = st.comp->mesh;
  const Connectivity& conn = st.conn;
  FieldOutput out = output_on_grid(mesh, conn, *st.sol, grid);
  if (out.exact) ++stats.exact_components;
  // Checks on the result: seam residual, boundary / feature alignment.
  stats.seam_residual = std::max(stats.seam_residual, out.seam_residual);
  stats.boundary_misalignment = std::max(stats.boundary_misalignment, out.iso_residual);
  // Cones and boundary corners of the result: UV angle sums in quarter turns.
  std::vector<double> angle_sum(mesh.num_vertices(), 0.0);
  for (int c = 0; c < 3 * mesh.num_faces(); ++c) {
    const Vec2 p = out.corner_uv[c], q = out.corner_uv[next_halfedge(c)],
               r = out.corner_uv[prev_halfedge(c)];
    angle_sum[mesh.faces[face_of(c)][c % 3]] += std::atan2(cross(q - p, r - p), dot(q - p, r - p));
  }
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (conn.vertex_halfedge[v] < 0) continue;
    const int k = static_cast<int>(std::lround(angle_sum[v] / (M_PI / 2)));
    if (conn.vertex_on_boundary[v]) {
      if (k != 2) ++stats.boundary_corners[k];
    } else if (k != 4) {
      ++stats.cones[k];
    }
  }
  return out;
}

}  // namespace

ParamResult parametrize(const TriMesh& input, const ParamOptions& options) {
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
  if (options.select_each_trial && !(options.select_alpha > 0))
    throw UsageError("--alpha-each-trial needs --alpha");
  if (!(options.align_cones_deg >= 0 && options.align_cones_deg < 45) ||
      !(options.align_distance > 0) || !std::isfinite(options.align_distance))
    throw UsageError("--align-cones must be in [0, 45) degrees and --align-distance a positive number");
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
  // The feature graph as curves (feature_graph.h): spurs shorter than one target edge go.
  FeatureGraphOptions go;
  go.sliver_angle_deg = options.sliver_angle_deg;
  go.spur_length = stats.edge_length;
  go.feature_angle_deg = options.feature_angle_deg;
  go.crease_strips = options.crease_strips;
  FeatureGraphCleaning cleaning = clean_feature_graph(input, conn, frames, detected, go);
  const std::vector<char>& feature = cleaning.feature;
  stats.feature_graph_caps = cleaning.caps;
  stats.feature_graph_doubled = cleaning.doubled;
  stats.feature_graph_spur_edges = cleaning.spur_edges;
  stats.feature_graph_strips = cleaning.strips;
  stats.feature_graph_parallel_edges = cleaning.parallel_edges;
  stats.feature_graph_bridged = cleaning.bridged_edges;
  stats.feature_graph_straightened = cleaning.straightened;
  stats.feature_graph_dropped = cleaning.dropped;
  for (const FeatureGraphChange& c : cleaning.changes) stats.feature_graph_changes.push_back(c.reason);
  clock.lap("clean-up");
  // Split into components.
  std::vector<Component> comps(ncomp);
  std::vector<int> local(input.num_vertices(), -1);
  for (int f = 0; f < input.num_faces(); ++f) comps[face_comp[f]].face_id.push_back(f);
  for (int c = 0; c < ncomp; ++c) {
    Component& comp = comps[c];
    std::vector<int> verts;
    for (int f : comp.face_id)
      for (int v : input.faces[f]) verts.push_back(v);
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    comp.vertex_id = verts;
    for (size_t i = 0; i < verts.size(); ++i) local[verts[i]] = static_cast<int>(i);
    comp.mesh.source = input.source;
    for (int v : verts) comp.mesh.positions.push_back(input.positions[v]);
    for (int f : comp.face_id) {
      const auto& F = input.faces[f];
      comp.mesh.faces.push_back({local[F[0]], local[F[1]], local[F[2]]});
      if (!input.face_line.empty()) comp.mesh.face_line.push_back(input.face_line[f]);
    }
  }
  for (int e = 0; e < conn.num_edges(); ++e) {
    if (!feature[e]) continue;
    const int h = conn.edge_halfedge[e];
    const int a = input.faces[face_of(h)][h % 3], b = input.faces[face_of(h)][(h % 3 + 1) % 3];
    Component& comp = comps[face_comp[face_of(h)]];
    auto idx = [&](int v) {
      return static_cast<int>(std::lower_bound(comp.vertex_id.begin(), comp.vertex_id.end(), v) -
                              comp.vertex_id.begin());
    };
    comp.mesh.feature_edges.push_back({idx(a), idx(b)});
  }
  clock.lap("clean-up");
  result.mesh = input;
  result.mesh.uvs.assign(3 * input.num_faces(), Vec2{});
  // Every feature edge kept as an iso-line is written as an `l` line.
  result.mesh.feature_edges.clear();
  result.mesh.feature_line.clear();
  std::vector<std::shared_ptr<ComponentState>> states;
  stats.select_alpha = options.select_alpha;
  stats.align_cones_deg = options.align_cones_deg;
  for (int c = 0; c < ncomp; ++c)
    states.push_back(solve_with_cancellation(comps[c], c, options, stats.h, stats, clock,
                                             result.mesh.feature_edges));
  // One dyadic grid for the whole output (exact_output_grid).
  double extent = 0;
  for (const auto& st : states) extent = std::max(extent, solution_extent(*st->sol));
  const double grid = exact_output_grid(extent);
  stats.grid = grid;
  for (size_t c = 0; c < comps.size(); ++c) {
    const Component& comp = comps[c];
    const FieldOutput cr = finish_component(*states[c], grid, stats);
    states[c].reset();
    for (size_t i = 0; i < comp.face_id.size(); ++i)
      for (int k = 0; k < 3; ++k)
        result.mesh.uvs[3 * comp.face_id[i] + k] = cr.corner_uv[3 * i + k];
    for (int f : cr.flipped) result.flipped.push_back(comp.face_id[f]);
  }
  clock.lap("check");
  std::sort(result.flipped.begin(), result.flipped.end());
  stats.flips = static_cast<int>(result.flipped.size());
  for (const Vec2& p : result.mesh.uvs)
    stats.uv_extent = std::max({stats.uv_extent, std::fabs(p.u), std::fabs(p.v)});
  return result;
}

}  // namespace tmq
