#include "formats/development.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "formats/errors.h"

namespace tmq {

double deviation_degrees(Vec2 d) {
  const double a = std::abs(d.u), b = std::abs(d.v);
  const double major = std::max(a, b), minor = std::min(a, b);
  if (!(major > 0)) return 0;
  return std::atan(minor / major) * 180 / M_PI;
}

namespace {

// UV of point p in the chart of `face` when every vertex p depends on (non-zero
// barycentric coordinate) is a corner of `face`.
std::optional<Vec2> uv_in_face(const SeamlessMesh& m, const SurfacePoint& p, int face) {
  if (p.face == face) {
    Vec2 uv{};
    for (int k = 0; k < 3; ++k) uv = uv + p.bary[k] * m.uv(3 * face + k);
    return uv;
  }
  Vec2 uv{};
  for (int k = 0; k < 3; ++k) {
    if (p.bary[k] == 0) continue;
    const int c = corner_of(m.mesh, face, m.mesh.faces[p.face][k]);
    if (c < 0) return std::nullopt;
    uv = uv + p.bary[k] * m.uv(3 * face + c);
  }
  return uv;
}

// The transition from the chart of face f to that of face g: across a shared
// edge, or around a shared vertex (walking its fan; around a regular vertex
// both ways agree). nullopt when they share no vertex.
std::optional<Transition> transition_between(const SeamlessMesh& m, int f, int g) {
  if (f == g) return Transition{};
  for (int k = 0; k < 3; ++k) {
    const int h = 3 * f + k, t = m.conn.twin[h];
    if (t >= 0 && face_of(t) == g) return m.transition[h];
  }
  for (int k = 0; k < 3; ++k) {
    const int v = m.mesh.faces[f][k];
    if (corner_of(m.mesh, g, v) < 0) continue;
    // Walk counter-clockwise around v: from the face of halfedge h (leaving v),
    // cross the previous halfedge (entering v) to its twin's face.
    for (int way = 0; way < 2; ++way) {
      Transition acc;
      int face = f;
      for (int step = 0; step < 64; ++step) {
        const int c = corner_of(m.mesh, face, v);
        // way 0: cross the edge entering v (prev halfedge); way 1: the edge leaving v.
        const int h = way == 0 ? 3 * face + (c + 2) % 3 : 3 * face + c;
        const int t = m.conn.twin[h];
        if (t < 0) break;
        acc = acc.then(m.transition[h]);
        face = face_of(t);
        if (face == g) return acc;
        if (face == f) break;
      }
    }
  }
  return std::nullopt;
}

}  // namespace

Vec2 developed_displacement(const SeamlessMesh& m, const std::vector<SurfacePoint>& pts, const std::string& what) {
  if (pts.size() < 2) return {};
  const int F = m.num_faces();
  for (const SurfacePoint& p : pts)
    if (p.face < 0 || p.face >= F) throw ParseError(what + ": face " + std::to_string(p.face) + " out of range", m.mesh.source);
  int cur = pts[0].face;
  if (uv_in_face(m, pts[0], pts[1].face)) cur = pts[1].face;
  int rot = 0;  // quarter turns from the current chart into the starting chart
  Vec2 total{};
  Vec2 p_uv = *uv_in_face(m, pts[0], cur);
  for (size_t i = 1; i < pts.size(); ++i) {
    const SurfacePoint& q = pts[i];
    std::optional<Vec2> q_uv = uv_in_face(m, q, cur);
    if (!q_uv) {
      const std::optional<Transition> T = transition_between(m, cur, q.face);
      if (!T)
        throw ParseError(what + ": consecutive points in faces " + std::to_string(cur) + " and " +
                             std::to_string(q.face) + " that share no vertex",
                         m.mesh.source);
      p_uv = T->apply(p_uv);
      rot = (rot + 4 - T->r) % 4;
      cur = q.face;
      q_uv = uv_in_face(m, q, cur);
    }
    total = total + rotate(*q_uv - p_uv, rot);
    p_uv = *q_uv;
  }
  return total;
}

}  // namespace tmq
