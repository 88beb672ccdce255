#include "tools/embed/chord_grid.h"

#include <cmath>
#include <string>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError("the chord route: " + m); }

}  // namespace

ChordGrid::ChordGrid(const TMesh& t, const QuantizedLayout& l, const SeamlessMesh& M)
    : t_(t), fr_(l.frames), M_(M), step_(M.report.grid / 2), feature_node_(t.nodes.size(), 0) {
  if (!(step_ > 0)) fail("the mesh has no sanitization grid");
  for (const TArc& a : t.arcs)
    if (t.traces[a.trace].kind == TraceKind::feature) feature_node_[a.from] = feature_node_[a.to] = 1;
}

bool ChordGrid::on_feature(const GridKey& k) const {
  if (k.first >= 0) return t_.traces[t_.arcs[k.first].trace].kind == TraceKind::feature;
  return feature_node_[-1 - k.first] != 0;
}

double ChordGrid::grid_offset(int a, long kk, const char* why) const {
  const TArc& arc = t_.arcs[a];
  // on the sanitization grid in the chart of the arc's start face (there the start's coordinates
  // may have a bit more)
  const int axis = arc.dir % 2;
  const double sign = arc.dir < 2 ? 1 : -1;
  const double x = arc.uv[axis] + sign * arc.length * static_cast<double>(kk) / static_cast<double>(arc.q);
  const double o = sign * (std::round(x / step_) * step_ - arc.uv[axis]);
  if (!(o > 0 && o < arc.length))
    fail("arc " + std::to_string(a) + " (parametric length " + format_double(arc.length) + ", q " +
         std::to_string(arc.q) + ") has no room for its grid point " + std::to_string(kk) + why);
  return o;
}

GridView ChordGrid::view(int P, long I, long J) const {
  const long W = fr_.wq[P], H = fr_.hq[P];
  int s;
  long k;
  if (J == 0 && I < W) s = 0, k = I;
  else if (I == W && J < H) s = 1, k = J;
  else if (J == H && I > 0) s = 2, k = W - I;
  else s = 3, k = H - J;
  const auto& side = t_.patches[P].sides[s];
  long qoff = 0;
  for (const HalfArc& ha : side) {
    const TArc& a = t_.arcs[ha.arc];
    if (k > qoff && k < qoff + a.q) {
      const long kk = ha.forward ? k - qoff : qoff + a.q - k;
      return located(ha, {ha.arc, kk}, grid_offset(ha.arc, kk, " (a patch of width 0 in the input)"));
    }
    qoff += a.q;
  }
  // a node: of the run of nodes at this offset, the one of smallest id, seen along a half-arc at it
  int best = -1;
  HalfArc best_ha;
  bool best_at_start = true, best_motorcycle = false;
  qoff = 0;
  auto consider = [&](int node, const HalfArc& ha, bool at_start) {
    const bool moto = t_.traces[t_.arcs[ha.arc].trace].kind == TraceKind::motorcycle;
    if (best < 0 || node < best || (node == best && moto && !best_motorcycle))
      best = node, best_ha = ha, best_at_start = at_start, best_motorcycle = moto;
  };
  for (const HalfArc& ha : side) {
    const long q = t_.arcs[ha.arc].q;
    if (qoff == k) consider(half_arc_from(t_, ha), ha, true);
    if (qoff + q == k) consider(half_arc_to(t_, ha), ha, false);
    qoff += q;
  }
  if (best < 0) fail("patch " + std::to_string(P) + " has no grid point at offset " + std::to_string(k) + " of side " +
                     std::to_string(s) + ": a bug, please report");
  const TArc& a = t_.arcs[best_ha.arc];
  return located(best_ha, {-1 - best, 0}, best_at_start == best_ha.forward ? 0.0 : a.length);
}

GridView ChordGrid::arc_point(int a, long kk, bool from_left) const {
  const TArc& arc = t_.arcs[a];
  const HalfArc ha{a, from_left};
  if (kk <= 0) return located(ha, {-1 - arc.from, 0}, 0.0);
  if (kk >= arc.q) return located(ha, {-1 - arc.to, 0}, arc.length);
  return located(ha, {a, kk}, grid_offset(a, kk, ""));
}

// The point at distance o along the arc of half-arc ha (a side of a patch), from the arc's `from`:
// on a motorcycle arc, in the face of its path that holds it.
GridView ChordGrid::located(const HalfArc& ha, GridKey key, double o) const {
  const TArc& a = t_.arcs[ha.arc];
  if (t_.traces[a.trace].kind != TraceKind::motorcycle) return located_on_edges(ha, key, o);
  int f = a.face;
  Vec2 p = a.uv + o * direction_vector(a.dir);
  Transition start_to_face;
  auto inside = [&](int g, Vec2 x) {
    const Vec2 u0 = M_.uv(3 * g), u1 = M_.uv(3 * g + 1), u2 = M_.uv(3 * g + 2);
    return orient2d(u0, u1, u2) > 0 && orient2d(u0, u1, x) >= 0 && orient2d(u1, u2, x) >= 0 && orient2d(u2, u0, x) >= 0;
  };
  for (size_t i = 0;; ++i) {
    if (f >= 0 && f < M_.num_faces() && inside(f, p)) break;
    if (i >= a.path.size() || a.path[i] / 3 != f || M_.conn.twin[a.path[i]] < 0)
      fail("the point " + format_double(o) + " along arc " + std::to_string(ha.arc) +
           " lies in no face of positive area along the arc");
    const int h = a.path[i];
    p = M_.transition[h].apply(p);
    start_to_face = start_to_face.then(M_.transition[h]);
    f = M_.conn.twin[h] / 3;
  }
  GridView v;
  v.key = key;
  v.at = {f, p};
  v.face_to_patch = start_to_face.inverse().then(ha.forward ? fr_.face_to_left[ha.arc] : fr_.face_to_right[ha.arc]);
  return v;
}

// The same for a boundary or feature arc: it runs along its path's mesh edges (each halfedge
// along the arc, its face on the arc's left; an iso-line in that face's chart), so the point is
// on one of them (or at a vertex), exact in that face's chart. The chart of the arc's start face
// -> that face's is the one rigid map of the arc onto itself: rotation from the two directions,
// translation from one point.
GridView ChordGrid::located_on_edges(const HalfArc& ha, GridKey key, double o) const {
  const TArc& a = t_.arcs[ha.arc];
  const std::string name = std::string(t_.traces[a.trace].kind == TraceKind::boundary ? "boundary" : "feature") +
                           " arc " + std::to_string(ha.arc);
  if (a.path.empty()) fail(name + " runs along no mesh edge");
  const auto& F = M_.mesh.faces;
  auto origin = [&](int h) { return F[h / 3][h % 3]; };
  auto target = [&](int h) { return F[h / 3][(h % 3 + 1) % 3]; };
  for (size_t i = 0; i + 1 < a.path.size(); ++i)
    if (target(a.path[i]) != origin(a.path[i + 1]))
      fail(name + ": its halfedges " + std::to_string(a.path[i]) + " and " + std::to_string(a.path[i + 1]) +
           " do not chain: a bug, please report");
  // off: the distance of the arc's `from` past the origin of its first halfedge
  const int h0 = a.path.front();
  const Vec2 A0 = M_.uv(h0), B0 = M_.uv(3 * (h0 / 3) + (h0 % 3 + 1) % 3);
  auto along = [](Vec2 x, Vec2 y) { return std::fabs(y.u - x.u) + std::fabs(y.v - x.v); };
  int from_vertex = -1;
  if (a.face >= 0 && a.face < M_.num_faces())
    for (int k = 0; k < 3; ++k)
      if (M_.uv(3 * a.face + k) == a.uv) from_vertex = F[a.face][k];
  double off;
  if (from_vertex == origin(h0)) off = 0;
  else if (from_vertex == target(h0)) off = along(A0, B0);
  else if (a.face == h0 / 3) off = along(A0, a.uv);
  else if (M_.conn.twin[h0] >= 0 && a.face == M_.conn.twin[h0] / 3)
    off = along(A0, M_.transition[M_.conn.twin[h0]].apply(a.uv));
  else fail(name + " does not start on its first mesh edge: a bug, please report");
  const Vec2 dv = direction_vector(a.dir);
  double t = off + o, before = -off;  // before: the distance from `from` to the current halfedge's origin
  for (size_t i = 0; i < a.path.size(); ++i) {
    const int h = a.path[i];
    const Vec2 A = M_.uv(h), B = M_.uv(3 * (h / 3) + (h % 3 + 1) % 3);
    const double len = along(A, B);
    if (t > len && i + 1 < a.path.size()) {
      t -= len;
      before += len;
      continue;
    }
    if (!(len > 0) || (B.u != A.u && B.v != A.v))
      fail(name + ": its mesh edge at halfedge " + std::to_string(h) + " is no iso-line of positive length in its chart");
    const Vec2 e{B.u > A.u ? 1.0 : B.u < A.u ? -1.0 : 0.0, B.v > A.v ? 1.0 : B.v < A.v ? -1.0 : 0.0};
    int r = -1;
    for (int q = 0; q < 4; ++q)
      if (rotate(dv, q) == e) r = q;
    if (r < 0 || t < 0 || t > len)
      fail("the point " + format_double(o) + " along " + name + " is on none of its mesh edges: a bug, please report");
    Transition start_to_face;
    start_to_face.r = r;
    start_to_face.t = A - rotate(a.uv + before * dv, r);
    GridView v;
    v.key = key;
    v.at = {h / 3, A + t * e};
    if (t == len) v.at.uv = B;
    v.face_to_patch = start_to_face.inverse().then(ha.forward ? fr_.face_to_left[ha.arc] : fr_.face_to_right[ha.arc]);
    return v;
  }
  fail(name + " has no mesh edge: a bug, please report");
}

GridPoint chord_grid_point(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& M, int P, long I, long J) {
  const GridView v = ChordGrid(t, layout, M).view(P, I, J);
  return {v.at, v.face_to_patch};
}

}  // namespace tmq::embed
