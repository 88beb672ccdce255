#include "tools/embed/face_maps.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "formats/errors.h"
#include "formats/predicates.h"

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
  r.split = split_mesh(mesh, r.on_surface.layout, r.on_surface.curves);
  r.charts = split_charts(mesh, r.split);
  r.arc_length.resize(t.arcs.size());
  for (size_t a = 0; a < t.arcs.size(); ++a)
    r.arc_length[a] = static_cast<double>(t.arcs[a].q) + r.eps * t.arcs[a].length;
  for (size_t p = 0; p < t.patches.size(); ++p) {
    PatchParam pp = parametrize_patch(r.split, r.charts, r.on_surface.layout, static_cast<int>(p), &r.arc_length);
    for (size_t k = 0; k < pp.tris.size(); ++k) {
      const auto& tri = pp.tris[k];
      if (pp.flipped > 0 || orient2d(pp.uv[tri[0]], pp.uv[tri[1]], pp.uv[tri[2]]) <= 0)
        throw AlgorithmError("the map of T-mesh patch " + std::to_string(p) + " onto its rectangle has a triangle of area <= 0 (" +
                             std::to_string(pp.flipped) + " of " + std::to_string(pp.tris.size()) + ")");
    }
    r.faces.push_back(std::move(pp));
  }
  return r;
}

}  // namespace tmq::embed
