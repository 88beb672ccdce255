#include "formats/validate.h"

#include <algorithm>
#include <cmath>

#include "formats/text_io.h"

namespace tmq {

std::string check_seamless_contract(const SeamlessMesh& S) {
  const TriMesh& m = S.mesh;
  const Connectivity& c = S.conn;
  const int nf = m.num_faces(), nh = 3 * nf, nv = m.num_vertices();
  const double g = S.report.grid;
  if (!(g > 0)) return "grid is not positive";
  if (static_cast<int>(m.uvs.size()) != nh) return "UV count differs from 3 x faces";
  if (static_cast<int>(S.transition.size()) != nh) return "transition count differs from 3 x faces";
  const double half = g / 2, limit = std::ldexp(g, 31);
  for (int k = 0; k < nh; ++k)
    for (int ax = 0; ax < 2; ++ax) {
      const double x = m.uvs[k][ax];
      const double q = x / half;
      if (!(std::fabs(x) <= limit) || q != std::nearbyint(q))
        return "corner " + std::to_string(k) + " (" + m.describe_face(k / 3) + ") coordinate " +
               format_double(x) + " is not a multiple of grid/2 = " + format_double(half) +
               " within 2^31 grid";
    }
  auto vertex_at = [&](int h) { return m.faces[h / 3][h % 3]; };
  for (int h = 0; h < nh; ++h) {
    const int t = c.twin[h];
    const Transition& T = S.transition[h];
    if (t < 0) {
      if (!T.is_identity()) return "boundary halfedge " + std::to_string(h) + " has a non-identity transition";
      continue;
    }
    if (!(S.transition[t] == T.inverse()))
      return "transition of halfedge " + std::to_string(t) + " is not the inverse of halfedge " + std::to_string(h);
    if (!(T.apply(m.uvs[h]) == m.uvs[next_halfedge(t)]) || !(T.apply(m.uvs[next_halfedge(h)]) == m.uvs[t]))
      return "transition of edge " + std::to_string(vertex_at(h)) + "-" +
             std::to_string(vertex_at(next_halfedge(h))) + " from " + m.describe_face(h / 3) + " to " +
             m.describe_face(t / 3) + " does not map the corner UVs exactly";
  }
  for (int v = 0; v < nv; ++v) {
    const int start = c.vertex_halfedge[v];
    if (start < 0 || c.vertex_on_boundary[v]) continue;
    Transition H;
    int h = start, n = 0;
    do {
      H = H.then(S.transition[prev_halfedge(h)]);
      h = c.twin[prev_halfedge(h)];
      if (++n > nh) return "fan of vertex " + std::to_string(v) + " does not close";
    } while (h != start);
    if (H.r == 0 && !H.is_identity())
      return "holonomy around vertex " + std::to_string(v) + " is a translation (" +
             format_double(H.t.u) + ", " + format_double(H.t.v) + "), not the identity";
    if (H.r != 0 && !(H.apply(m.uvs[start]) == m.uvs[start]))
      return "cone vertex " + std::to_string(v) + " is not at the fixed point of its holonomy";
  }
  std::vector<char> skip(c.num_edges(), 0);
  for (int e : S.report.unaligned_edges) skip[e] = 1;
  for (int e = 0; e < c.num_edges(); ++e) {
    const int h = c.edge_halfedge[e];
    const bool feature = e < static_cast<int>(S.edge_is_feature.size()) && S.edge_is_feature[e];
    if ((c.twin[h] >= 0 && !feature) || skip[e]) continue;
    for (int side : {h, c.twin[h]}) {
      if (side < 0) continue;
      const Vec2 a = m.uvs[side], b = m.uvs[next_halfedge(side)];
      if (a.u != b.u && a.v != b.v)
        return std::string(feature ? "feature" : "boundary") + " edge " + std::to_string(vertex_at(side)) + "-" +
               std::to_string(vertex_at(next_halfedge(side))) + " in " + m.describe_face(side / 3) +
               " is not an exact iso-line";
    }
  }
  return {};
}

}  // namespace tmq
