#include "tools/metrics/tmesh_curves.h"

#include <algorithm>
#include <string>

#include "formats/errors.h"

namespace tmq {

Vec3 surface_position(const SeamlessMesh& mesh, int face, const std::array<double, 3>& b) {
  const auto& f = mesh.mesh.faces[face];
  const auto& P = mesh.mesh.positions;
  return b[0] * P[f[0]] + b[1] * P[f[1]] + b[2] * P[f[2]];
}

namespace {

void push_unique(std::vector<Vec3>& pts, Vec3 p) {
  if (pts.empty() || !(pts.back() == p)) pts.push_back(p);
}

}  // namespace

std::vector<std::vector<Vec3>> tmesh_arc_polylines(const SeamlessMesh& mesh, const TMesh& t) {
  const int F = mesh.num_faces();
  const auto& P = mesh.mesh.positions;
  auto fail = [&](int arc, const std::string& what) {
    throw ParseError("arc " + std::to_string(arc) + ": " + what + " (is this T-mesh traced from this mesh?)",
                     t.input);
  };
  if (t.mesh_faces != F)
    throw ParseError("the T-mesh was traced from a mesh with " + std::to_string(t.mesh_faces) + " faces, this one has " +
                         std::to_string(F),
                     t.input);
  std::vector<std::vector<Vec3>> out(t.arcs.size());
  for (size_t ai = 0; ai < t.arcs.size(); ++ai) {
    const TArc& a = t.arcs[ai];
    const int arc = static_cast<int>(ai);
    std::vector<Vec3>& pts = out[ai];
    const TNode& from = t.nodes[a.from];
    const TNode& to = t.nodes[a.to];
    if (from.face < 0 || from.face >= F || to.face < 0 || to.face >= F) fail(arc, "end node face out of range");
    push_unique(pts, surface_position(mesh, from.face, from.bary));
    const TraceKind kind = t.traces[a.trace].kind;
    if (kind == TraceKind::motorcycle) {
      int f = a.face, dir = a.dir;
      if (f < 0 || f >= F) fail(arc, "start face out of range");
      int fixed = 1 - dir % 2;  // the coordinate that stays constant along the iso-line
      double iso = a.uv[fixed];
      for (size_t i = 0; i < a.path.size(); ++i) {
        const int h = a.path[i];
        if (h < 0 || h >= 3 * F || face_of(h) != f)
          fail(arc, "halfedge " + std::to_string(h) + " is not in face " + std::to_string(f));
        const int k = h % 3, k1 = (k + 1) % 3;
        const Vec2 A = mesh.uv(3 * f + k), B = mesh.uv(3 * f + k1);
        const double den = B[fixed] - A[fixed];
        const double s = std::clamp(den != 0 ? (iso - A[fixed]) / den : 0.5, 0.0, 1.0);
        const auto& fv = mesh.mesh.faces[f];
        push_unique(pts, (1 - s) * P[fv[k]] + s * P[fv[k1]]);
        const int g = mesh.conn.twin[h];
        if (g < 0) {
          if (i + 1 == a.path.size()) break;
          fail(arc, "crosses the boundary halfedge " + std::to_string(h));
        }
        const Transition& T = mesh.transition[h];
        const Vec2 on_edge = (1 - s) * A + s * B;
        dir = (dir + T.r) % 4;
        fixed = 1 - dir % 2;
        iso = T.apply(on_edge)[fixed];
        f = face_of(g);
      }
    } else {
      // Boundary and feature arcs run along mesh edges.
      for (int h : a.path) {
        if (h < 0 || h >= 3 * F) fail(arc, "halfedge " + std::to_string(h) + " out of range");
        const auto& fv = mesh.mesh.faces[face_of(h)];
        const Vec3 p0 = P[fv[h % 3]], p1 = P[fv[(h % 3 + 1) % 3]];
        const Vec3 prev = pts.back();
        if (norm(prev - p0) <= norm(prev - p1)) push_unique(pts, p0), push_unique(pts, p1);
        else push_unique(pts, p1), push_unique(pts, p0);
      }
    }
    push_unique(pts, surface_position(mesh, to.face, to.bary));
  }
  return out;
}

}  // namespace tmq
