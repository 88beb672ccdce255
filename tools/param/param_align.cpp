#include "tools/param/param_align.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "formats/text_io.h"
#include "tools/param/cone_align.h"
#include "tools/param/cone_select.h"
#include "tools/param/conformal_refine.h"
#include "tools/param/flips.h"
#include "tools/param/seamless_solve.h"

namespace tmq::param {

namespace {

// How often the pairs near the folds of an aligned solve are dropped and the
// rest solved again, before halving.
constexpr int kAlignRetries = 4;

}  // namespace

AlignOutcome align_component(const ComponentState& st, int component, const ParamOptions& options,
                             ParamStats& stats, StageClock& clock) {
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
    StiffeningResult best =
        solve_with_stiffening(*solver, mesh, st.conn, st.frames, s.wedges, s.face_h, so);
    if (options.conformal_iterations > 0)
      refine_conformal(*solver, mesh, st.conn, st.frames, s.wedges, s.face_h,
                       options.conformal_iterations, so, best,
                       options.refine_target);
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
    as.face_h = s.face_h;
    // The solver refers to st's members: rebuilt on the copy's.
    as.solver = std::make_unique<SeamlessSolver>(mesh, a->conn, a->frames, as.combed, as.cut,
                                                 as.wedges, as.cones.is_cone, as.iso, rows);
    as.best = std::move(best);
    out.st = std::move(a);
    return out;
  }
  return out;
}


void align_kept_solution(KeptSolution& k, int component, const ParamOptions& options,
                         ParamStats& stats, StageClock& clock) {
  // With --alpha a candidate too: kept only when its layout has fewer patches
  // than the stage it aligns.
  AlignOutcome al = align_component(*k.st, component, options, stats, clock);
  bool keep = static_cast<bool>(al.st);
  if (keep && k.candidate >= 0) {
    ConeCandidate c = stats.cone_candidates[k.candidate];
    c.each_trial = false;
    c.aligned = al.kept;
    c.chosen = false;
    const ConeCandidate& was = stats.cone_candidates[k.candidate];
    // Kept only with fewer patches than `was`: its rounds stop at as many.
    const long reject_above = options.reject_aligned_early && was.count.ok ? was.count.patches - 1 : -1;
    c.count = count_layout_patches(component_output(*al.st, k.features), options.select_alpha, reject_above);
    clock.lap("select");
    keep = c.count.ok && (!was.count.ok || c.count.patches < was.count.patches);
    if (keep) {
      stats.cone_candidates[k.candidate].chosen = false;
      c.chosen = true;
    }
    stats.cone_candidates.push_back(c);
  }
  if (keep) {
    k.st = std::move(al.st);
    add_align_stats(stats, al);
  }
}

void add_align_stats(ParamStats& stats, AlignOutcome& al) {
  stats.align_kept += al.kept;
  stats.align_dependent += al.dependent;
  stats.align_residual = std::max(stats.align_residual, al.residual);
  for (std::string& p : al.pairs) stats.align_pairs.push_back(std::move(p));
}

}  // namespace tmq::param
