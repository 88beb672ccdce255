#include "tools/embed/quad_pipeline.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/embed/patch_param.h"

namespace tmq::embed {
QuadOutputs make_quad_mesh(const SeamlessMesh& M, const EmbedResult& E, const QuadOptions& opt, QuadStats* stats) {
  QuadOutputs out;
  const Layout& L = E.layout;
  auto t0 = Clock::now();
  out.split = split_mesh(M, L, E.arc_curves);
  const double split_ms = ms_since(t0);
  t0 = Clock::now();
  const SplitCharts charts = split_charts(M, out.split);
  std::vector<PatchParam> params;
  int flipped = 0;
  for (size_t p = 0; p < L.patches.size(); ++p) {
    params.push_back(parametrize_patch(out.split, charts, L, static_cast<int>(p)));
    flipped += params.back().flipped;
  }
  const double param_ms = ms_since(t0);
  t0 = Clock::now();
  int k;
  if (opt.edge_length > 0) k = resolution_for_edge_length(L, opt.edge_length);
  else k = resolution_for_quads(L, opt.target_quads > 0 ? opt.target_quads : std::max<long>(1, M.num_faces() / 2));
  out.quads = sample_quads(M, L, out.split, charts, params, k);
  const QuadMesh& q = out.quads;
  double sum = 0, mn = 1;
  for (size_t i = 0; i < q.quads.size(); ++i) {
    const double s = q.min_scaled_jacobian[i];
    if (!(s > 0)) {
      const int p = q.quad_patch[i];
      std::string why;
      const auto angles = patch_corner_angles(params[p], out.split, L.patches[p]);
      for (int c = 0; c < 4 && why.empty(); ++c)
        if (angles[c].surface > 180) {
          const int node = L.patches[p].corners[c];
          why = "; the patch's corner at node " + std::to_string(node) + " (" + to_string(L.nodes[node].kind) +
                ", valence " + std::to_string(L.nodes[node].valence) + ") spans " +
                format_double(std::round(angles[c].surface * 10) / 10) + " degrees on the surface (" +
                format_double(std::round(angles[c].chart * 10) / 10) +
                " in the parametrization), which no convex quad can fill" +
                (angles[c].chart > 90.5 ? std::string(": the separatrices there deviate from the iso-lines (a smaller --alpha "
                                                      "in tmq-trace bounds that)")
                                        : std::string(": the parametrization's distortion there"));
        }
      throw AlgorithmError("quad " + std::to_string(i) + " of patch " + std::to_string(p) +
                           " is inverted (minimum scaled Jacobian " + format_double(s) + ")" + why);
    }
    sum += s;
    mn = std::min(mn, s);
  }
  if (stats) {
    stats->k = k;
    stats->quads = static_cast<long>(q.quads.size());
    stats->vertices = static_cast<long>(q.positions.size());
    stats->split_faces = static_cast<long>(out.split.mesh.faces.size());
    stats->msj_avg = q.quads.empty() ? 0 : sum / static_cast<double>(q.quads.size());
    stats->msj_min = mn;
    stats->flipped_triangles = flipped;
    stats->split_ms = split_ms;
    stats->param_ms = param_ms;
    stats->sample_ms = ms_since(t0);
  }
  return out;
}

}  // namespace tmq::embed
