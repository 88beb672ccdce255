#include "tools/embed/quad_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/embed/fold_block.h"
#include "tools/embed/patch_param.h"
#include "tools/embed/quad_layout_param.h"
#include "tools/embed/quad_mend.h"

namespace tmq::embed {
namespace {

// A quad mesh as sampled at one resolution, mended, with its fold blocks.
struct Sampled {
  QuadMesh quads;
  MendStats mend;
  int fold_blocks = 0;
};

// MSJ_avg and msj_min of the quads (0 and 1 for none).
std::pair<double, double> msj_figures(const QuadMesh& q) {
  double sum = 0, mn = 1;
  for (double x : q.min_scaled_jacobian) sum += x, mn = std::min(mn, x);
  return {q.quads.empty() ? 0 : sum / static_cast<double>(q.quads.size()), mn};
}

}  // namespace

double bounding_box_diagonal(const SeamlessMesh& M) {
  if (M.mesh.positions.empty()) return 0;
  Vec3 lo = M.mesh.positions[0], hi = lo;
  for (const Vec3& p : M.mesh.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

QuadOutputs make_quad_mesh(const SeamlessMesh& M, const EmbedResult& E, const QuadOptions& opt, QuadStats* stats) {
  QuadOutputs out;
  const Layout& L = E.layout;
  auto t0 = Clock::now();
  out.split = split_mesh(M, L, E.arc_curves);
  const double split_ms = ms_since(t0);
  t0 = Clock::now();
  // the resolution asked for (before the maps: a density over the bound is refused at once)
  int k0;
  if (opt.edge_length > 0) k0 = resolution_for_edge_length(L, opt.edge_length);
  else k0 = resolution_for_quads(L, opt.target_quads > 0 ? opt.target_quads : std::max<long>(1, M.num_faces() / 2));
  const std::vector<FoldCorner> folds = find_fold_corners(L);
  k0 = std::max(k0, fold_min_resolution(L, folds));  // every fold block fits
  {  // one work bound for every way of asking for a density
    double cells = 0;
    for (const LayoutPatch& p : L.patches) cells += static_cast<double>(p.width) * p.height;
    const double quads = cells * k0 * k0;
    if (quads > kMaxQuads)
      throw UsageError("the quad mesh asked for (--quads / --edge-length) would have about " + format_double(std::round(quads)) +
                       " quads, more than the " + std::to_string(static_cast<long>(kMaxQuads)) + " tmq-embed writes; ask for fewer");
  }
  // the quad mesh at resolution k from the maps, mended, with its fold blocks
  auto quads_at = [&](const SplitCharts& ch, const std::vector<PatchParam>& pm, int k) {
    Sampled s;
    s.quads = sample_quads(M, L, out.split, ch, pm, k);
    mark_fold_cells(s.quads, L, folds);
    s.mend = mend_quads(s.quads, M, L, out.split, ch, pm);
    s.fold_blocks = write_fold_blocks(s.quads, M, L, pm, folds);
    return s;
  };
  std::optional<Sampled> at_k0;  // the kept maps' quads at k0, when the comparison below made them
  SplitCharts charts = split_charts(M, out.split);
  std::vector<PatchParam> params;
  for (size_t p = 0; p < L.patches.size(); ++p)
    params.push_back(parametrize_patch(out.split, charts, L, static_cast<int>(p), !opt.optimize_param));
  LayoutParamStats lps;
  int weighted_kept = -1;
  if (opt.optimize_param) {
    const LayoutParamEnergy plain{false, 0};
    const bool weighted = opt.param_energy.patch_aspect || opt.param_energy.reweights > 0;
    SplitCharts plain_charts = charts;
    std::vector<PatchParam> plain_params = params;
    LayoutParamSolver solver(out.split, charts, L, params);  // one pattern and analysis for both energies
    solver.run(charts, params, &lps, weighted ? opt.param_energy : plain);
    if (weighted) {
      // the weighted energy's map is kept only where its quads at k0 are better than the plain
      // Dirichlet energy's: a higher MSJ_avg, no inverted quad the plain map does not have, and a
      // minimum at least kWeightedMinShare of its (the weights can bunch an arc's samples)
      LayoutParamStats plain_stats;
      solver.run(plain_charts, plain_params, &plain_stats, plain);
      Sampled w = quads_at(charts, params, k0), pl = quads_at(plain_charts, plain_params, k0);
      const auto [wa, wm] = msj_figures(w.quads);
      const auto [pa, pm] = msj_figures(pl.quads);
      weighted_kept = wa > pa && (wm > 0 || !(pm > 0)) && wm >= kWeightedMinShare * pm;
      if (!weighted_kept) {
        charts = std::move(plain_charts), params = std::move(plain_params);
        plain_stats.reweights = lps.reweights;  // done, not kept
        lps = plain_stats;
      }
      at_k0 = std::move(weighted_kept ? w : pl);
    }
  }
  int flipped = 0;
  for (const PatchParam& pp : params) flipped += pp.flipped;
  const double param_ms = ms_since(t0);
  t0 = Clock::now();
  // where a quad is: the mean of its corners, as x, y, z with 4 significant digits
  auto centre_of = [](const QuadMesh& q, size_t i) {
    Vec3 c;
    for (int v : q.quads[i]) c = c + q.positions[v];
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.4g, %.4g, %.4g", c.x / 4, c.y / 4, c.z / 4);
    return std::string(buf);
  };
  // the first inverted quad at resolution k, described ("" when there is none)
  auto first_inverted = [&](const QuadMesh& q, int k) -> std::string {
    for (size_t i = 0; i < q.quads.size(); ++i) {
      const double s = q.min_scaled_jacobian[i];
      if (s > 0) continue;
      const int p = q.quad_patch[i];
      const LayoutPatch& P = L.patches[p];
      const auto angles = patch_corner_angles(params[p], out.split, P);
      std::string why;
      for (const FoldCorner& f : folds)  // a quad of a fold block (fold_block.h)
        for (int a = 0; a <= 1 && why.empty(); ++a)
          for (int b = 0; b <= 1 && why.empty(); ++b)
            if (f.patch == p && fold_cell(P, f.corner, k, a, b) == q.quad_cell[i])
              why = "; it is a quad of the fold block at node " + std::to_string(f.node) +
                    " (a cone of valence 1: its 3 quads in place of the 2 x 2 grid cells at the patch's corner " +
                    std::to_string(f.corner) + ")";
      for (int c = 0; c < 4 && why.empty(); ++c)
        if (angles[c].surface > 180) {
          const int node = P.corners[c];
          why = "; the patch's corner at node " + std::to_string(node) + " (" + to_string(L.nodes[node].kind) +
                ", valence " + std::to_string(L.nodes[node].valence) + ") spans " + format_tenths(angles[c].surface) +
                " degrees on the surface (" + format_tenths(angles[c].chart) +
                " in the parametrization), which no convex quad can fill: the parametrization's distortion there" +
                (angles[c].chart > 90.5 ? std::string(", widened by the separatrices' deviation from the iso-lines "
                                                      "(tmq-quantize solve --mesh removes the deviations that make a "
                                                      "corner reflex)")
                                        : std::string());
        }
      if (why.empty() && q.bend[i] > 90) {
        why = "; the surface under it folds: the normals of the input faces at its corners differ by " + format_tenths(q.bend[i]) +
              " degrees (a sharp fold of the input mesh that no arc of the layout follows)";
      }
      if (why.empty()) {
        why = "; its corners span";
        for (int c = 0; c < 4; ++c) why += (c ? ", " : " ") + format_tenths(angles[c].surface);
        why += " degrees on the surface (";
        for (int c = 0; c < 4; ++c) why += (c ? ", " : "") + format_tenths(angles[c].chart);
        why += " in the parametrization)";
      }
      return "quad " + std::to_string(i) + " of patch " + std::to_string(p) + " (cell (" +
             std::to_string(q.quad_cell[i][0]) + ", " + std::to_string(q.quad_cell[i][1]) + ") of its " +
             std::to_string(P.width * k) + " x " + std::to_string(P.height * k) +
             " grid) is inverted (minimum scaled Jacobian " + format_double(s) + " at its corner " +
             std::to_string(q.worst_corner[i]) + ", near (" + centre_of(q, i) + "))" + why;
    }
    return {};
  };
  // the asked resolution, else the next finer ones (a coarse quad across a strongly curved or
  // distorted patch can be non-convex where finer ones are not)
  const int k_last = k0 + std::max(k0, kMaxExtraResolution);
  int k = k0;
  int mended = 0, inverted_sampled = 0, fold_blocks = 0;
  std::string first_problem;
  for (;; ++k) {
    Sampled s = k == k0 && at_k0 ? std::move(*at_k0) : quads_at(charts, params, k);
    out.quads = std::move(s.quads);
    mended = s.mend.moved_vertices, inverted_sampled = s.mend.inverted_before, fold_blocks = s.fold_blocks;
    const std::string problem = first_inverted(out.quads, k);
    if (problem.empty()) break;
    if (first_problem.empty()) first_problem = problem;
    if (k == k_last)
      throw AlgorithmError(problem + (k > k0 ? " (at quad resolution " + std::to_string(k) + " per unit, after " +
                                                   std::to_string(k0) + " to " + std::to_string(k - 1) + ")"
                                             : std::string()));
  }
  const QuadMesh& q = out.quads;
  const auto [msj_avg, msj_min] = msj_figures(q);
  if (stats) {
    stats->k = k;
    stats->k_asked = k0;
    stats->raised_because = first_problem;
    stats->quads = static_cast<long>(q.quads.size());
    stats->vertices = static_cast<long>(q.positions.size());
    stats->split_faces = static_cast<long>(out.split.mesh.faces.size());
    stats->msj_avg = msj_avg;
    stats->msj_min = msj_min;
    stats->flipped_triangles = flipped;
    stats->param_unknowns = lps.unknowns;
    stats->param_arcs_blended = lps.arcs_blended;
    stats->param_patches_blended = lps.patches_blended;
    stats->param_reweights = lps.reweights;
    stats->param_weighted_kept = weighted_kept;
    stats->param_orthogonality = lps.orthogonality;
    stats->mended_vertices = mended;
    stats->inverted_sampled = inverted_sampled;
    stats->fold_blocks = fold_blocks;
    stats->split_ms = split_ms;
    stats->param_ms = param_ms;
    stats->sample_ms = ms_since(t0);
  }
  return out;
}

}  // namespace tmq::embed
