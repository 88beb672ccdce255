#include "tools/param/param.h"

#include <algorithm>
#include <chrono>
#include <complex>
#include <cstdio>
#include <ctime>
#include <cmath>
#include <memory>
#include <sstream>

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

// Everything one component's solution needs until the output is written
// (the solver keeps references to the other members: held by pointer).
struct ComponentState {
  const Component* comp = nullptr;
  Connectivity conn;
  FaceFrames frames;
  CutGraph cut;
  Wedges wedges;
  CombedField combed;
  IsoLines iso;
  std::vector<char> is_cone;  // per vertex, of the field solved
  std::unique_ptr<SeamlessSolver> solver;
  StiffeningResult best;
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
  const FaceFrames& frames = st->frames;
  const FieldConstraints& constraints = cf.constraints;
  const std::vector<char>& feature = cf.feature;
  const ConeSet cones = compute_cones(mesh, conn, frames, angle);
  clock.lap("cones");
  IsoRelaxation relaxed = relax_iso_edges(mesh, conn, frames, angle, constraints, feature);
  release_isolated_creases(mesh, conn, feature, 1.0 / h, relaxed);  // shorter than one target edge
  stats.released_features += static_cast<int>(relaxed.released.size());
  stats.released_isolated += relaxed.isolated;
  stats.cusps += relaxed.cusps;
  stats.turned_boundary_edges += static_cast<int>(relaxed.turned.size());
  for (int e = 0; e < conn.num_edges(); ++e)
    if (feature[e] && relaxed.edge_is_iso[e]) {
      const int he = conn.edge_halfedge[e];
      out_features.push_back({comp.vertex_id[mesh.faces[face_of(he)][he % 3]],
                              comp.vertex_id[mesh.faces[face_of(he)][(he % 3 + 1) % 3]]});
    }
  clock.lap("iso-lines");
  st->cut = compute_cut_graph(mesh, conn, cones.is_cone);
  st->wedges = compute_wedges(mesh, conn, st->cut);
  const CutGraph& cut = st->cut;
  const Wedges& wedges = st->wedges;
  check_cut_mesh_is_disk(mesh, conn, cut, wedges);
  stats.cut_edges += cut.num_cut_edges;
  stats.chains += static_cast<int>(cut.chains.size());
  stats.wedges += wedges.count();
  clock.lap("cut graph");
  st->combed = comb_field(mesh, conn, frames, angle, cut);
  clock.lap("comb");
  st->iso = assign_iso_lines(conn, frames, angle, st->combed.angle, constraints, relaxed);
  st->is_cone = cones.is_cone;
  st->solver = std::make_unique<SeamlessSolver>(mesh, conn, frames, st->combed, cut, wedges,
                                                cones.is_cone, st->iso);
  SeamlessSolver& solver = *st->solver;
  stats.constraint_rows += solver.stats().num_rows;
  stats.dependent_rows += solver.stats().num_dependent;
  stats.free_unknowns += solver.stats().num_free;
  stats.iso_edges += solver.stats().num_iso_edges;
  clock.lap("constraints");
  StiffeningOptions so;
  so.max_rounds = options.stiffening_rounds;
  st->best = solve_with_stiffening(solver, mesh, conn, frames, wedges, h, so);
  stats.flips_per_round.push_back(st->best.flips_per_round);
  clock.lap("poisson");
  return st;
}

// The dyadic grid of an output whose largest |uv coordinate| is `extent`:
// twice the one make_seamless_mesh() snaps to (formats/seamless.h), so that
// its sanitization leaves it unchanged (0 for extent 0).
double dyadic_grid(double extent) {
  if (!(extent > 0)) return 0;
  int ex;
  const double mant = std::frexp(extent, &ex);
  return std::ldexp(1.0, (mant == 0.5 ? ex - 1 : ex) - 29);
}

double uv_extent(const ComponentState& st) {
  double extent = 0;
  for (const Vec2& p : st.best.uv) extent = std::max({extent, std::fabs(p.u), std::fabs(p.v)});
  return extent;
}

// The solution's uvs per wedge: on the grid when Q is dyadic and that folds no
// more (exact = true), else as solved; flipped: the faces that fold.
std::vector<Vec2> output_uv(const ComponentState& st, double grid, std::vector<int>& flipped,
                            bool& exact) {
  std::vector<Vec2> uv = st.best.uv;
  flipped = st.best.flipped;
  exact = false;
  if (grid > 0 && st.solver->dyadic_shift() >= 0) {
    std::vector<Vec2> rounded = st.solver->uv_of(st.solver->round_to_grid(st.best.y, grid));
    std::vector<int> f2 = flipped_faces(st.comp->mesh, st.wedges, rounded);
    if (f2.size() <= flipped.size()) {
      uv = std::move(rounded);
      flipped = std::move(f2);
      exact = true;
    }
  }
  return uv;
}

// The component alone as tmq-param would write it with the solution `st`
// (its own grid; `features`: the feature edges kept as iso-lines, input ids).
TriMesh component_output(const ComponentState& st, const std::vector<std::array<int, 2>>& features) {
  const Component& comp = *st.comp;
  TriMesh m = comp.mesh;
  std::vector<int> flipped;
  bool exact = false;
  const std::vector<Vec2> uv = output_uv(st, dyadic_grid(uv_extent(st)), flipped, exact);
  m.uvs.resize(3 * m.num_faces());
  for (int c = 0; c < 3 * m.num_faces(); ++c) m.uvs[c] = uv[st.wedges.corner_wedge[c]];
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
  ConeAlignOptions ao;
  ao.max_angle_deg = options.align_cones_deg;
  ao.max_along = options.align_distance;
  std::vector<ConeAlignment> pairs =
      find_cone_alignments(mesh, st.conn, st.combed, st.wedges, st.best.uv, st.is_cone, ao);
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
    auto solver = std::make_unique<SeamlessSolver>(mesh, st.conn, st.frames, st.combed, st.cut,
                                                   st.wedges, st.is_cone, st.iso, rows);
    StiffeningOptions so;
    so.max_rounds = options.stiffening_rounds;
    StiffeningResult best = solve_with_stiffening(*solver, mesh, st.conn, st.frames, st.wedges, h, so);
    ++stats.align_solves;
    clock.lap("align");
    if (best.flipped.size() > st.best.flipped.size()) {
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
      const Vec2 d = carried_offset(st.conn, st.combed, st.wedges, best.uv, pairs[i].row);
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
    a->cut = st.cut;
    a->wedges = st.wedges;
    a->combed = st.combed;
    a->iso = st.iso;
    a->is_cone = st.is_cone;
    // The solver refers to st's members: rebuilt on the copy's.
    a->solver = std::make_unique<SeamlessSolver>(mesh, a->conn, a->frames, a->combed, a->cut,
                                                 a->wedges, a->is_cone, a->iso, rows);
    a->best = std::move(best);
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
      AlignOutcome align;  // --align-each-stage: the alignment of an aligned candidate (st null)
    } chosen;
    int chosen_index = -1;  // among this component's candidates
    // Lays out `s`: `chosen` when it is the component's best candidate so far;
    // true when it is the best of the current pass.
    auto evaluate = [&](const std::shared_ptr<ComponentState>& s, const ParamStats& s_stats,
                        const std::vector<std::array<int, 2>>& s_features, double s_energy,
                        double radius, int pairs, AlignOutcome* al = nullptr, int round = 0) {
      ConeCandidate c;
      c.component = component;
      c.radius = radius * h;
      c.pairs = pairs;
      c.each_trial = each_trial;
      c.aligned = al ? al->kept : 0;
      c.align_round = round;
      c.count = count_layout_patches(component_output(*s, s_features), options.select_alpha);
      stats.cone_candidates.push_back(c);
      auto best_from = [&](size_t from) {
        const std::vector<ConeCandidate> v(stats.cone_candidates.begin() + from,
                                           stats.cone_candidates.end());
        return pick_cone_candidate(v) == static_cast<int>(v.size()) - 1;
      };
      clock.lap("select");
      if (best_from(first)) {
        chosen = {s, s_stats, s_features, s_energy, al ? std::move(*al) : AlignOutcome{}};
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
      if (!trial->best.flipped.empty() && !st) solve_all_cones();
      if (st && trial->best.flipped.size() > st->best.flipped.size()) return false;
      const double e = cross_field_energy(mesh, cf.conn, cf.frames, angle);
      // --alpha with each trial laid out: kept only when its layout is the best so far.
      if (each_trial && !evaluate(trial, part, features, e, stage_radius, trial_pairs)) return false;
      st = std::move(trial);
      kept = std::move(part);
      kept_features = std::move(features);
      energy = e;
      return true;
    };
    // --align-each-stage: the candidate just laid out, aligned, is one more
    // candidate; with --align-rounds N, its aligned solution aligned again (the
    // pairs found on it), up to N candidates.
    const bool align_each = select && options.align_cones_deg > 0 && options.align_each_stage;
    auto evaluate_aligned = [&](double radius, int pairs) {
      std::shared_ptr<ComponentState> from = st;
      for (int round = 1; round <= options.align_rounds; ++round) {
        AlignOutcome al = align_component(*from, component, options, h, stats, clock);
        if (!al.st) return;
        from = std::move(al.st);
        evaluate(from, kept, kept_features, energy, radius, pairs, &al, round);
      }
    };
    if (select) {
      solve_all_cones();
      evaluate(st, kept, kept_features, energy, 0, 0);
      if (align_each) evaluate_aligned(0, 0);
    }
    const Snapshot all_cones = {st, kept, kept_features, energy, AlignOutcome{}};
    StepwiseCancelCallbacks cb;
    if (select) {
      cb.stage_begins = [&](double radius) { stage_radius = radius; };
      cb.after_stage = [&](double radius, int pairs) {
        evaluate(st, kept, kept_features, energy, radius, pairs);
        if (align_each) evaluate_aligned(radius, pairs);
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
      if (chosen.align.kept > 0) {
        stats.align_kept += chosen.align.kept;
        stats.align_dependent += chosen.align.dependent;
        stats.align_residual = std::max(stats.align_residual, chosen.align.residual);
        for (std::string& p : chosen.align.pairs) stats.align_pairs.push_back(std::move(p));
      }
    } else {
      stats.cancelled_cone_pairs += static_cast<int>(r.pairs.size());
    }
    stats.cancel_trials += r.trials;
    stats.cancel_refused += r.refused;
  }
  if (!st) solve_all_cones();
  if (options.align_cones_deg > 0 && !(options.align_each_stage && options.select_alpha > 0 &&
                                        options.cancel_cones > 0 && cf.cancellable)) {
    // --align-cones on the solution kept (with --align-each-stage every candidate was aligned); with --alpha a candidate too: kept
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

// Per component: per corner uvs, flipped faces (sub ids).
struct ComponentResult {
  std::vector<Vec2> corner_uv;
  std::vector<int> flipped;
};

// Phase 2: the solution on the exact grid (when Q is dyadic), checks, stats.
ComponentResult finish_component(ComponentState& st, double grid, ParamStats& stats) {
  const TriMesh& mesh = st.comp->mesh;
  const Connectivity& conn = st.conn;
  const Wedges& wedges = st.wedges;
  const CombedField& combed = st.combed;
  const IsoLines& iso = st.iso;
  std::vector<int> flipped;
  bool exact = false;
  const std::vector<Vec2> uv = output_uv(st, grid, flipped, exact);
  if (exact) ++stats.exact_components;
  ComponentResult out;
  out.corner_uv.resize(3 * mesh.num_faces());
  for (int c = 0; c < 3 * mesh.num_faces(); ++c) out.corner_uv[c] = uv[wedges.corner_wedge[c]];
  out.flipped = std::move(flipped);
  // Checks on the result: seam residual, boundary / feature alignment.
  for (int hh = 0; hh < 3 * mesh.num_faces(); ++hh) {
    const int t = conn.twin[hh];
    if (t < hh) continue;  // boundary (-1) or seen from the other side
    const int r = combed.rotation[hh];
    // the oriented edge a -> b: in face(hh) from corner hh to next(hh); in
    // face(t) from corner next(t) to t
    const Vec2 ef = out.corner_uv[next_halfedge(hh)] - out.corner_uv[hh];
    const Vec2 eg = out.corner_uv[t] - out.corner_uv[next_halfedge(t)];
    stats.seam_residual = std::max(stats.seam_residual, norm(rotate(ef, r) - eg));
  }
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int hh = iso.halfedge[e];
    if (hh < 0) continue;
    const int axis = iso.axis[e];
    stats.boundary_misalignment =
        std::max(stats.boundary_misalignment,
                 std::fabs(out.corner_uv[hh][axis] - out.corner_uv[next_halfedge(hh)][axis]));
  }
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
  // One dyadic grid for the whole output (dyadic_grid).
  double extent = 0;
  for (const auto& st : states) extent = std::max(extent, uv_extent(*st));
  const double grid = dyadic_grid(extent);
  stats.grid = grid;
  for (size_t c = 0; c < comps.size(); ++c) {
    const Component& comp = comps[c];
    ComponentResult cr = finish_component(*states[c], grid, stats);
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

std::string format_param_stats_lines(const ParamStats& s) {
  std::ostringstream o;
  auto line = [&](const std::string& key, const std::string& value) {
    o << "tmq-param: stats: " << key << " " << value << "\n";
  };
  auto count = [](const std::map<int, int>& m) {
    int n = 0;
    for (auto [k, c] : m) n += c;
    return n;
  };
  line("faces", std::to_string(s.faces));
  line("vertices", std::to_string(s.vertices));
  line("components", std::to_string(s.components));
  line("cones", std::to_string(count(s.cones)));
  for (auto [k, c] : s.cones) line("cones_valence_" + std::to_string(k), std::to_string(c));
  line("cancelled_cone_pairs", std::to_string(s.cancelled_cone_pairs));
  line("cancel_trials", std::to_string(s.cancel_trials));
  line("cancel_refused", std::to_string(s.cancel_refused));
  if (s.select_alpha > 0) {
    line("select_alpha", format_double(s.select_alpha));
    for (size_t i = 0; i < s.cone_candidates.size(); ++i) {
      const ConeCandidate& c = s.cone_candidates[i];
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.3f", c.count.seconds);
      line("candidate_" + std::to_string(i),
           "component " + std::to_string(c.component) + " K " + format_double(c.radius) + " pairs " +
               std::to_string(c.pairs) + " cones " + std::to_string(c.count.cones) + " patches " +
               (c.count.ok ? std::to_string(c.count.patches) : std::string("none")) + " d_max " +
               (c.count.ok ? format_double(c.count.d_max) : std::string("none")) + " seconds " + secs +
               (c.each_trial ? " trial" : "") +
               (c.aligned > 0 ? " aligned " + std::to_string(c.aligned) : "") +
               (c.align_round > 1 ? " round " + std::to_string(c.align_round) : "") +
               (c.chosen ? " chosen" : ""));
    }
  }
  if (s.align_cones_deg > 0) {
    line("align_cones", format_double(s.align_cones_deg));
    line("align_found", std::to_string(s.align_found));
    line("align_kept", std::to_string(s.align_kept));
    line("align_dependent", std::to_string(s.align_dependent));
    line("align_solves", std::to_string(s.align_solves));
    line("align_residual", format_double(s.align_residual));
    for (size_t i = 0; i < s.align_pairs.size(); ++i)
      line("align_pair_" + std::to_string(i), s.align_pairs[i]);
  }
  line("boundary_corners", std::to_string(count(s.boundary_corners)));
  line("feature_edges", std::to_string(s.feature_edges));
  line("feature_graph_dropped", std::to_string(s.feature_graph_dropped));
  line("feature_graph_strips", std::to_string(s.feature_graph_strips));
  line("feature_graph_bridged", std::to_string(s.feature_graph_bridged));
  line("released_features", std::to_string(s.released_features));
  line("cut_edges", std::to_string(s.cut_edges));
  line("edge_length", format_double(s.edge_length));
  int solves = 0;
  for (const auto& r : s.flips_per_round) solves = std::max(solves, static_cast<int>(r.size()));
  line("solves", std::to_string(solves));
  line("flips", std::to_string(s.flips));
  line("seam_residual", format_double(s.seam_residual));
  line("uv_extent", format_double(s.uv_extent));
  double total = 0, total_cpu = 0;
  for (const auto& st : s.seconds) {
    std::string key = st.stage;
    for (char& c : key)
      if (c == ' ' || c == '-') c = '_';
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", 1000 * st.wall);
    line("time_" + key + "_ms", buf);
    total += st.wall;
    total_cpu += st.cpu;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", 1000 * total);
  line("time_total_ms", buf);
  std::snprintf(buf, sizeof buf, "%.3f", 1000 * total_cpu);
  line("cpu_total_ms", buf);
  return o.str();
}

std::string format_param_stats(const ParamStats& s) {
  std::ostringstream o;
  auto hist = [](const std::map<int, int>& m) {
    std::string t;
    for (auto [k, n] : m) t += (t.empty() ? "" : ", ") + std::to_string(k) + ":" + std::to_string(n);
    return t.empty() ? std::string("none") : t;
  };
  int ncones = 0, ncorners = 0;
  for (auto [k, n] : s.cones) ncones += n;
  for (auto [k, n] : s.boundary_corners) ncorners += n;
  o << "  faces " << s.faces << ", vertices " << s.vertices << ", components " << s.components
    << ", boundary edges " << s.boundary_edges << ", feature edges " << s.feature_edges << "\n";
  if (!s.feature_graph_changes.empty()) {
    o << "  feature graph: " << s.feature_graph_dropped << " feature edges dropped ("
      << s.feature_graph_caps << " sliver caps, " << s.feature_graph_doubled << " doubled creases, "
      << s.feature_graph_spur_edges << " spur edges, " << s.feature_graph_parallel_edges
      << " beside a parallel chain in " << s.feature_graph_strips << " sliver strips, "
      << s.feature_graph_straightened << " caps straightened), " << s.feature_graph_bridged
      << " added (joins and bridges)\n";
    for (const std::string& c : s.feature_graph_changes) o << "    " << c << "\n";
  }
  o << "  target edge length " << format_double(s.edge_length) << " (h = " << format_double(s.h)
    << ")\n";
  o << "  cross field: " << s.fixed_faces << " fixed faces, energy " << format_double(s.field_energy)
    << ", " << s.field_iterations << " inverse iterations\n";
  o << "  cones " << ncones << " by valence {" << hist(s.cones) << "}, boundary corners "
    << ncorners << " by valence {" << hist(s.boundary_corners) << "}, "
    << s.cancelled_cone_pairs << " cone pairs cancelled (" << s.cancel_trials << " trials, "
    << s.cancel_refused << " refused: cones unreached or more folds)\n";
  if (s.select_alpha > 0) {
    o << "  cone sets laid out at alpha " << format_double(s.select_alpha) << " (fewest patches kept):";
    if (s.cone_candidates.empty()) o << " none (no component where cones are cancelled)";
    o << "\n";
    for (const ConeCandidate& c : s.cone_candidates) {
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.2f", c.count.seconds);
      o << "    component " << c.component << (c.each_trial ? " trial" : "")
        << (c.aligned > 0 ? " aligned " + std::to_string(c.aligned) : std::string())
        << (c.align_round > 1 ? " round " + std::to_string(c.align_round) : std::string()) << " K "
        << format_double(c.radius) << ": " << c.pairs
        << " pairs cancelled, " << c.count.cones << " cones, ";
      if (c.count.ok)
        o << c.count.patches << " patches, d_max " << format_double(c.count.d_max);
      else
        o << "no layout (" << c.count.problem << ")";
      o << ", " << secs << " s" << (c.chosen ? "  <- kept" : "") << "\n";
    }
  }
  if (s.align_cones_deg > 0)
    o << "  cone alignment within " << format_double(s.align_cones_deg) << " degrees: "
      << s.align_found << " pairs found, " << s.align_kept << " kept (" << s.align_dependent
      << " already implied), " << s.align_solves << " solves, residual "
      << format_double(s.align_residual) << "\n";
  o << "  iso-lines: " << s.iso_edges << " boundary/feature edges, " << s.released_features
    << " feature edges released (" << s.released_features - s.released_isolated << " would fold, "
    << s.released_isolated << " of isolated creases shorter than one target edge), " << s.turned_boundary_edges
    << " boundary edges turned at cusps, " << s.cusps << " cusps left\n";
  o << "  cut: " << s.cut_edges << " edges in " << s.chains << " chains, " << s.wedges
    << " cut-mesh vertices\n";
  o << "  constraints: " << s.constraint_rows << " rows (" << s.dependent_rows
    << " dependent, removed), " << s.free_unknowns << " free unknowns\n";
  // Flip counts per solve: every component when there are few, else the sums.
  o << "  flips per solve:";
  if (s.flips_per_round.size() <= 4) {
    for (size_t c = 0; c < s.flips_per_round.size(); ++c) {
      o << (c ? " |" : "");
      for (int n : s.flips_per_round[c]) o << " " << n;
    }
  } else {
    size_t rounds = 0;
    for (const auto& r : s.flips_per_round) rounds = std::max(rounds, r.size());
    for (size_t i = 0; i < rounds; ++i) {
      int sum = 0;
      for (const auto& r : s.flips_per_round) sum += r.empty() ? 0 : r[std::min(i, r.size() - 1)];
      o << " " << sum;
    }
    o << " (sums over " << s.flips_per_round.size() << " components)";
  }
  o << "\n  flipped faces " << s.flips << "\n";
  o << "  exact dyadic output (grid " << format_double(s.grid) << "): " << s.exact_components
    << " of " << s.components << " components\n";
  o << "  seam residual " << format_double(s.seam_residual) << " (relative to UV extent "
    << format_double(s.uv_extent) << ": "
    << format_double(s.uv_extent > 0 ? s.seam_residual / s.uv_extent : 0) << ")"
    << ", boundary/feature misalignment " << format_double(s.boundary_misalignment) << "\n";
  o << "  time (wall / cpu seconds):";
  double total = 0, total_cpu = 0;
  for (const auto& st : s.seconds) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " %s %.3f/%.3f", st.stage.c_str(), st.wall, st.cpu);
    o << buf;
    total += st.wall;
    total_cpu += st.cpu;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, ", total %.3f/%.3f\n", total, total_cpu);
  o << buf;
  return o.str();
}

}  // namespace tmq
