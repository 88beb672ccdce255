#include "tools/embed/face_maps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"

namespace tmq::embed {

double default_eps(const TMesh& t) {
  double perimeter = 1;
  for (const TPatch& p : t.patches) perimeter = std::max(perimeter, 2 * (p.width + p.height));
  double eps = 1;
  while (eps > 1e-3 / perimeter) eps /= 2;
  return eps;
}

FaceMaps map_tmesh_faces(const TMesh& t, const SeamlessMesh& mesh, double eps) {
  if (!t.quantized()) throw AlgorithmError("the face maps need a quantized T-mesh (an arc has no q)");
  FaceMaps r;
  r.eps = eps > 0 ? eps : default_eps(t);
  r.on_surface = tmesh_on_surface(t, mesh);
  SplitOptions so;
  so.point_ids = &r.on_surface.point_ids;
  so.degenerate = &r.on_surface.degenerate;
  r.split = split_mesh(mesh, r.on_surface.layout, r.on_surface.curves, so);
  r.charts = split_charts(mesh, r.split);
  r.arc_length.resize(t.arcs.size());
  for (size_t a = 0; a < t.arcs.size(); ++a)
    r.arc_length[a] = static_cast<double>(t.arcs[a].q) + r.eps * t.arcs[a].length;
  for (size_t p = 0; p < t.patches.size(); ++p) {
    if (r.on_surface.degenerate[p]) {  // no faces: a segment or a point of the new parametrization
      r.faces.emplace_back();
      continue;
    }
    PatchParam pp = parametrize_patch(r.split, r.charts, r.on_surface.layout, static_cast<int>(p), &r.arc_length);
    for (size_t k = 0; k < pp.tris.size(); ++k) {
      const auto& tri = pp.tris[k];
      if (pp.flipped > 0 || orient2d(pp.uv[tri[0]], pp.uv[tri[1]], pp.uv[tri[2]]) <= 0)
        throw AlgorithmError("the map of T-mesh patch " + std::to_string(p) + " onto its rectangle has a triangle of area <= 0 (" +
                             std::to_string(pp.flipped) + " of " + std::to_string(pp.tris.size()) + ")");
    }
    r.faces.push_back(std::move(pp));
  }
  // seamless: every split edge has one length in the maps of all patches that have it (the
  // transitions between the new charts are rigid). Not so where a patch of width 0 lies between
  // two coinciding traces whose arcs are quantized differently along it: one curve of the
  // surface would have two lengths.
  std::map<std::pair<int, int>, std::pair<double, int>> edge_length;  // split edge -> (length, patch)
  for (size_t p = 0; p < r.faces.size(); ++p) {
    const PatchParam& pp = r.faces[p];
    for (const auto& tri : pp.tris)
      for (int k = 0; k < 3; ++k) {
        const int a = pp.global[tri[k]], b = pp.global[tri[(k + 1) % 3]];
        if (a < 0 || b < 0) continue;
        const double l = norm(pp.uv[tri[(k + 1) % 3]] - pp.uv[tri[k]]);
        auto [it, fresh] = edge_length.emplace(std::minmax(a, b), std::make_pair(l, static_cast<int>(p)));
        if (!fresh && !(std::fabs(it->second.first - l) <= 1e-9 * (1 + l)))
          throw AlgorithmError("the face maps are not seamless: T-mesh patches " + std::to_string(it->second.second) +
                               " and " + std::to_string(p) + " give a split edge the lengths " + format_double(it->second.first) +
                               " and " + format_double(l) +
                               " (a patch of width 0 between coinciding traces whose arcs are quantized differently along it)");
      }
  }
  return r;
}

}  // namespace tmq::embed
