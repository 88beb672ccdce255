#include "tools/param/param_cancel.h"

#include <algorithm>
#include <complex>
#include <functional>
#include <memory>

#include "tools/param/cone_cancel.h"
#include "tools/param/cone_select.h"
#include "tools/param/cones.h"
#include "tools/param/param_align.h"
#include "tools/param/curvature.h"
#include "tools/param/stepwise_cancel.h"

namespace tmq::param {

KeptSolution solve_with_cancellation(const Component& comp, int component, const ComponentField& cf,
                                     const ParamOptions& options, double h, ParamStats& stats,
                                     StageClock& clock) {
  const TriMesh& mesh = comp.mesh;
  ParamStats kept;
  FeatureEdgeList kept_features;
  std::shared_ptr<ComponentState> st;  // the solution kept so far (none yet)
  auto solve_all_cones = [&] {
    st = solve_component(comp, cf, cf.field.angle, options, h, kept, clock, kept_features);
  };
  double energy = cf.field.energy;
  int chosen_candidate = -1;  // --alpha: the kept candidate's index in stats.cone_candidates
  bool aligned_each = false;  // --align-each-stage: every candidate aligned too
  if (options.cancel_cones > 0 && cf.cancellable) {
    const ConeSet cones = compute_cones(mesh, cf.conn, cf.frames, cf.field.angle);
    StepwiseCancelOptions sco;
    sco.max_radius = options.cancel_cones / h;
    sco.step = options.cancel_step / h;
    std::vector<std::complex<double>> q;  // principal directions, for --realign
    if (options.realign > 0 && cf.cfo.curvature_weight > 0)
      q = principal_direction_field(mesh, cf.conn, cf.frames, cf.cfo.curvature);
    bool keep_holonomy = options.keep_handle_holonomy;  // of the pass (--alpha-both-holonomies)
    double stage_radius = 0;  // of the stage being tried (--alpha)
    int trial_pairs = 0;      // pairs cancelled in the field of the last field_for call
    auto field_for = [&](const std::vector<int>& target) {
      trial_pairs = 0;
      for (size_t v = 0; v < target.size(); ++v) trial_pairs += cones.valence[v] != 4 && target[v] == 4;
      trial_pairs /= 2;
      std::vector<double> angle =
          field_with_cones(mesh, cf.conn, cf.frames, cf.field.angle, target, options.cancel_smoothing,
                           keep_holonomy ? HandleHolonomy::keep : HandleHolonomy::nearest)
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
    KeptSolution chosen;  // the component's best candidate so far
    AlignOutcome chosen_align;  // --align-each-stage: the alignment of an aligned chosen candidate
    int chosen_index = -1;  // among this component's candidates
    // Lays out `s`: `chosen` when it is the component's best candidate so far;
    // true when it is the best of the current pass.
    auto evaluate = [&](const std::shared_ptr<ComponentState>& s, const ParamStats& s_stats,
                        const FeatureEdgeList& s_features, double s_energy,
                        double radius, int pairs, AlignOutcome* al = nullptr, int round = 0) {
      ConeCandidate c;
      c.component = component;
      c.radius = radius * h;
      c.pairs = pairs;
      c.each_trial = each_trial;
      c.holonomy_kept = keep_holonomy;
      c.aligned = al ? al->kept : 0;
      c.align_round = round;
      // An aligned candidate is wanted only when it is the best of the pass (the
      // aligned ones are all in the first): its rounds stop once it has more patches.
      long reject_above = -1;
      if (al && options.reject_aligned_early) {
        const std::vector<ConeCandidate> v(stats.cone_candidates.begin() + pass_first,
                                           stats.cone_candidates.end());
        const int b = pick_cone_candidate(v);
        if (b >= 0) reject_above = v[b].count.patches;
      }
      c.count = count_layout_patches(component_output(*s, s_features), options.select_alpha, reject_above);
      stats.cone_candidates.push_back(c);
      auto best_from = [&](size_t from) {
        const std::vector<ConeCandidate> v(stats.cone_candidates.begin() + from,
                                           stats.cone_candidates.end());
        return pick_cone_candidate(v) == static_cast<int>(v.size()) - 1;
      };
      clock.lap("select");
      if (best_from(first)) {
        chosen = {s, s_stats, s_features, s_energy};
        chosen_align = al ? std::move(*al) : AlignOutcome{};
        chosen_index = static_cast<int>(stats.cone_candidates.size() - 1 - first);
      }
      return best_from(pass_first);
    };
    auto accept = [&](const std::vector<double>& angle) {
      ParamStats part;
      FeatureEdgeList features;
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
    // --align-each-stage: the candidate just laid out, aligned, is one more
    // candidate; with --align-rounds N, its aligned solution aligned again (the
    // pairs found on it), up to N candidates.
    const bool align_each = select && options.align_cones_deg > 0 && options.align_each_stage;
    aligned_each = align_each;
    auto evaluate_aligned = [&](double radius, int pairs) {
      std::shared_ptr<ComponentState> from = st;
      for (int round = 1; round <= options.align_rounds; ++round) {
        AlignOutcome al = align_component(*from, component, options, stats, clock);
        if (!al.st) return;
        from = al.st;
        evaluate(from, kept, kept_features, energy, radius, pairs, &al, round);
      }
    };
    if (select) {
      solve_all_cones();
      evaluate(st, kept, kept_features, energy, 0, 0);
      if (align_each) evaluate_aligned(0, 0);
    }
    const KeptSolution all_cones = {st, kept, kept_features, energy};
    StepwiseCancelCallbacks cb;
    if (select) {
      cb.stage_begins = [&](double radius) { stage_radius = radius; };
      cb.after_stage = [&](double radius, int pairs) {
        evaluate(st, kept, kept_features, energy, radius, pairs);
        if (align_each) evaluate_aligned(radius, pairs);
      };
    }
    const std::function<void(double, int)> stage_done = cb.after_stage;
    StepwiseCancelResult r = cancel_stepwise(mesh, cf.conn, cones, sco, field_for, accept, cb);
    // A pass of the cancellation from all the cones again (the candidates of
    // every pass count; `after` lays out each stage's end, or nothing).
    auto pass_from_all_cones = [&](bool trials, const std::function<void(double, int)>& after) {
      each_trial = trials;
      pass_first = stats.cone_candidates.size();
      st = all_cones.st;
      kept = all_cones.stats;
      kept_features = all_cones.features;
      energy = all_cones.energy;
      cb.after_stage = after;
      const StepwiseCancelResult rn = cancel_stepwise(mesh, cf.conn, cones, sco, field_for, accept, cb);
      r.trials += rn.trials;
      r.refused += rn.refused;
      if (chosen_index < 0) r.pairs = rn.pairs;
    };
    // --alpha-each-trial: every trial laid out, kept only when it is the best of
    // its pass.
    if (select && options.select_each_trial) pass_from_all_cones(true, nullptr);
    // --alpha-both-holonomies: the stages (and their alignments) with the other
    // choice of the handle loops' holonomy (cone_cancel.h). The field with all
    // its cones is the same in both and is not laid out again; without a handle
    // (genus 0) both choices are one field, and there is no second pass.
    const int genus = (2 - (mesh.num_vertices() - cf.conn.num_edges() + mesh.num_faces())) / 2;
    if (select && options.select_both_holonomies && genus > 0) {
      keep_holonomy = !keep_holonomy;
      pass_from_all_cones(false, stage_done);
    }
    if (chosen_index >= 0) {
      chosen_candidate = static_cast<int>(first) + chosen_index;
      stats.cone_candidates[first + chosen_index].chosen = true;
      st = chosen.st;
      kept = std::move(chosen.stats);
      kept_features = std::move(chosen.features);
      energy = chosen.energy;
      stats.cancelled_cone_pairs += stats.cone_candidates[first + chosen_index].pairs;
      if (chosen_align.kept > 0) add_align_stats(stats, chosen_align);
    } else {
      stats.cancelled_cone_pairs += static_cast<int>(r.pairs.size());
    }
    stats.cancel_trials += r.trials;
    stats.cancel_refused += r.refused;
  }
  if (!st) solve_all_cones();
  return {std::move(st), std::move(kept), std::move(kept_features), energy, chosen_candidate, aligned_each};
}

}  // namespace tmq::param
