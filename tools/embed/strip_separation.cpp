#include "tools/embed/strip_separation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "tools/embed/strip_corners.h"
#include "tools/embed/strip_rejoin.h"
#include "tools/embed/vertex_wedges.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

// Fractions of the strip side tried for the edge point, largest first (exact: powers of 2).
constexpr int kMaxHalvings = 12;

Vec2 uv_at(const SeamlessMesh& M, int f, int k) { return M.uv(3 * f + (k % 3)); }

bool zero_area(const SeamlessMesh& M, int f) { return orient2d(uv_at(M, f, 0), uv_at(M, f, 1), uv_at(M, f, 2)) == 0; }

bool zero_step(const SeamlessMesh& M, const CurveSegment& g) {
  return g.along_edge && uv_at(M, g.face, g.from_corner) == uv_at(M, g.face, g.to_corner);
}

// The halfedge of an along-edge segment (the one in its face).
int along_halfedge(const CurveSegment& g) {
  return g.to_corner == (g.from_corner + 1) % 3 ? 3 * g.face + g.from_corner : 3 * g.face + g.to_corner;
}

// Where the end of L at its last point (a vertex) was moved as here: the index of the point it
// leaves the straight line at (the strip's far side, an edge point), the rest being the way to the
// vertex across the strip (chords through faces of zero area, and perhaps a part of an edge at
// the vertex); -1 when it was not.
int moved_tail(const SeamlessMesh& M, const TracedLine& L) {
  int i = static_cast<int>(L.segments.size()) - 1;
  if (i < 1 || L.points.back().kind != CurvePoint::Kind::vertex) return -1;
  const int last = i;
  if (L.segments[i].along_edge && L.points[i].kind == CurvePoint::Kind::edge) --i;
  while (i >= 0 && !L.segments[i].along_edge && zero_area(M, L.segments[i].face)) --i;
  if (i == last || i < 0 || L.points[i + 1].kind != CurvePoint::Kind::edge) return -1;
  return i + 1;
}

// r in 0..3 with rotate(a, r) == b exactly; -1 when there is none.
int rotation_between(Vec2 a, Vec2 b) {
  for (int r = 0; r < 4; ++r)
    if (rotate(a, r) == b) return r;
  return -1;
}

// One end at the cone, as a line from it.
struct End {
  int line = -1;
  bool at_start = false;
  TracedLine from_v;      // the line from the cone
  int w = -1;             // the vertex at the other end of its first edge (UV length 0)
  int face = -1;          // the face of its first segment with a UV length (at w)
  Vec2 p0, p1;            // that segment's line, in that face's chart (p0 at the cone's UV point)
  int far_vertex = -1;    // its other end: a vertex, or
  int far_edge = -1;      // an edge point (a halfedge of its edge), or neither: the boundary
  int tail = -1;          // where the straight piece from the cone ends, when the line goes on: the
                          // index of that point (a waypoint, or an edge point: moved_tail)
  int fan_index = -1;     // of `face` round w, counter-clockwise from the first face after the edge
  Transition to_fan;      // that face's chart -> the chart of the first face after the edge
};

// One side of the edge (v, w) of UV length 0, round w and round v away from it. Round w: the
// faces from the edge's face on that side (with halfedge v -> w on side a, w -> v on side b) as
// long as they have no area in the charts, to the first that has; the edges at w between them all
// run the same way in the charts (a strip's diagonal, its side). Round v the same: the edges at v
// from the edge's face on (the strip's diagonals and its side on v's side), along which an end
// can leave v for the point of the strip across.
struct Side {
  std::vector<int> faces;   // round w: the faces of zero area, from the edge's face on
  std::vector<int> edges;   // per face: its edge at w into the next (halfedge in that face)
  int h = -1;               // the edge into the first face with an area: the halfedge in that face
  std::vector<int> vfaces;  // round v: the faces of zero area, from the edge's face on
  std::vector<int> vedges;  // per face: its edge at v into the next, as the halfedge leaving v
};

// The two sides and the fan of w between them (from side b's face with an area counter-clockwise
// to side a's).
struct Sides {
  Side a, b;
  std::map<int, std::pair<int, Transition>> fan;  // face at w -> (index from b's, its chart -> b's chart)
};

// Round vertex x from face f (side a: clockwise at w, counter-clockwise at v, i.e. away from the
// edge (v, w); side b the other way), through faces of zero area whose edges at x run one way in
// the charts. at_w: per face the edge out of it at x (in it); else per face the edge out of it as
// the halfedge leaving x. Returns the halfedge in the first face with an area (-1: none).
int walk_zero_faces(const SeamlessMesh& M, int x, int f, bool clockwise, bool leaving, std::vector<int>& faces,
                    std::vector<int>& edges) {
  Vec2 dir{0, 0};  // of the edges crossed, in the current face's chart
  for (int steps = 0; steps <= M.num_faces(); ++steps) {
    const int c = corner_of(M.mesh, f, x);
    if (c < 0) return -1;
    const int out = clockwise ? 3 * f + c : 3 * f + (c + 2) % 3;
    const Vec2 e = clockwise ? uv_at(M, f, c + 1) - uv_at(M, f, c) : uv_at(M, f, c + 2) - uv_at(M, f, c);
    if (e == Vec2{0, 0} || (!(dir == Vec2{0, 0}) && !(dot(dir, e) > 0))) return -1;
    const int g = M.conn.twin[out];
    if (g < 0) return -1;
    faces.push_back(f);
    edges.push_back(leaving ? (clockwise ? out : g) : out);
    dir = M.transition[out].apply_vector(e);
    if (!zero_area(M, g / 3)) return g;
    f = g / 3;
  }
  return -1;
}

bool sides_of(const SeamlessMesh& M, int v, int e, Sides& s) {
  const int h1 = M.conn.edge_halfedge[e];
  const int h2 = M.conn.twin[h1];
  if (h2 < 0) return false;
  const int hva = M.mesh.faces[h1 / 3][h1 % 3] == v ? h1 : h2, hwb = hva == h1 ? h2 : h1;
  const int w = M.mesh.faces[hwb / 3][hwb % 3];
  s.a.h = walk_zero_faces(M, w, hva / 3, true, false, s.a.faces, s.a.edges);
  s.b.h = walk_zero_faces(M, w, hwb / 3, false, false, s.b.faces, s.b.edges);
  if (s.a.h < 0 || s.b.h < 0) return false;
  if (walk_zero_faces(M, v, hva / 3, false, true, s.a.vfaces, s.a.vedges) < 0) s.a.vfaces.clear(), s.a.vedges.clear();
  if (walk_zero_faces(M, v, hwb / 3, true, true, s.b.vfaces, s.b.vedges) < 0) s.b.vfaces.clear(), s.b.vedges.clear();
  // counter-clockwise round w from b's face to a's
  const int fa = s.a.h / 3;
  int h = s.b.h;     // w -> y in b's face
  Transition to_fb;  // the current face's chart -> that face's chart
  for (int i = 0; i <= M.num_faces(); ++i) {
    const int f = h / 3;
    s.fan[f] = {i, to_fb};
    if (f == fa) return true;
    if (f == s.a.faces.front() || f == s.b.faces.front()) return false;
    const int p = prev_halfedge(h);  // arrives at w
    const int g = M.conn.twin[p];
    if (g < 0) return false;
    to_fb = M.transition[p].inverse().then(to_fb);
    h = g;
  }
  return false;
}

bool end_of(const SeamlessMesh& M, int v, const TracedLine& line, bool at_start, End& e) {
  if (line.points.empty() || line.segments.size() < 2) return false;
  const CurvePoint& p = at_start ? line.points.front() : line.points.back();
  if (p.kind != CurvePoint::Kind::vertex || p.vertex != v) return false;
  e.at_start = at_start;
  e.from_v = at_start ? line : reversed(M, line);
  const TracedLine& L = e.from_v;
  if (!zero_step(M, L.segments[0]) || zero_step(M, L.segments[1])) return false;
  if (L.points[1].kind != CurvePoint::Kind::vertex) return false;
  e.w = L.points[1].vertex;
  const CurveSegment& g = L.segments[1];
  if (corner_of(M.mesh, g.face, e.w) < 0 || g.p0 == g.p1) return false;
  e.face = g.face, e.p0 = g.p0, e.p1 = g.p1;
  // the first piece (line_tracer.h: every segment of one traced piece is on the line from its start
  // to its target) ends at a waypoint: the first vertex at its target, with more than edges of UV
  // length 0 after it
  for (size_t k = 2; k < L.points.size(); ++k) {
    const CurvePoint& q = L.points[k];
    const CurveSegment& x = L.segments[k - 1];
    if (q.kind != CurvePoint::Kind::vertex || zero_step(M, x)) continue;
    const int c = corner_of(M.mesh, x.face, q.vertex);
    if (c < 0 || !(uv_at(M, x.face, c) == x.p1)) continue;
    bool more = false;
    for (size_t i = k; i < L.segments.size(); ++i) more = more || !zero_step(M, L.segments[i]);
    if (more) {
      e.far_vertex = q.vertex;
      e.tail = static_cast<int>(k);
      return true;
    }
    break;
  }
  if (L.hit_boundary) return true;
  e.tail = moved_tail(M, L);
  if (e.tail >= 0) {
    e.far_edge = L.points[e.tail].halfedge;
    return true;
  }
  if (L.points.back().kind != CurvePoint::Kind::vertex) return false;
  e.far_vertex = L.points.back().vertex;
  return true;
}

// The nearest point of another line on the edges of the given faces (each at the UV point: a
// corner at v or w) but the edge of UV length 0, as its distance in the charts from the UV point
// over `unit`; 2 when none is nearer than two units; -1 when another line runs along one of those
// edges but those in `free_edges` (edges at v an end may leave along: their lines are counted in
// *blocked, by the edge).
double nearest_other(const SeamlessMesh& M, const std::vector<int>& faces, int v, int w, int zero_edge, double unit,
                     const std::vector<TracedLine>& lines, int self, const std::vector<int>& free_edges,
                     std::vector<char>* blocked) {
  double best = 2;
  blocked->assign(free_edges.size(), 0);
  for (const int g : faces) {
    const int kc = corner_of(M.mesh, g, v) >= 0 ? corner_of(M.mesh, g, v) : corner_of(M.mesh, g, w);
    if (kc < 0) return -1;
    const Vec2 P = uv_at(M, g, kc);
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * g + k, e = M.conn.edge_of[h];
      if (e == zero_edge) continue;
      int free_index = -1;
      for (size_t i = 0; i < free_edges.size(); ++i)
        if (M.conn.edge_of[free_edges[i]] == e) free_index = static_cast<int>(i);
      for (size_t s = 0; s < lines.size(); ++s) {
        if (static_cast<int>(s) == self) continue;
        const TracedLine& L = lines[s];
        for (const CurveSegment& x : L.segments)
          if (x.along_edge && M.conn.edge_of[along_halfedge(x)] == e) {
            if (free_index < 0) return -1;
            (*blocked)[free_index] = 1;
          }
        for (const CurvePoint& p : L.points) {
          if (p.kind != CurvePoint::Kind::edge || M.conn.edge_of[p.halfedge] != e) continue;
          const double l = p.halfedge == h ? p.lambda : 1 - p.lambda;
          const Vec2 x = (1 - l) * uv_at(M, g, k) + l * uv_at(M, g, k + 1);
          best = std::min(best, norm(x - P) / unit);
        }
      }
    }
  }
  return best;
}

// Is a cone or boundary corner of face f (but the line's own ends) in the sliver between the old
// line (from P) and the new one (from m), both toward T (or, to the boundary, along dir), in f's chart?
bool singular_in_sliver(const SeamlessMesh& M, int f, Vec2 P, Vec2 m, Vec2 T, bool boundary, int v, int far_vertex) {
  for (int k = 0; k < 3; ++k) {
    const int u = M.mesh.faces[f][k];
    const VertexKind kind = M.vertex_kind[u];
    if (u == v || u == far_vertex || (kind != VertexKind::cone && kind != VertexKind::boundary_corner)) continue;
    const Vec2 x = uv_at(M, f, k);
    if (x == P || (!boundary && x == T)) continue;
    if (boundary) {
      const Vec2 dir = T - m;  // (T is m + the direction here)
      const int s1 = orient2d(P, P + dir, x), s2 = orient2d(m, m + dir, x);
      if (s1 * s2 <= 0 && dot(x - P, dir) >= 0) return true;
    } else {
      const int o = orient2d(P, m, T);
      if (o == 0) continue;
      const int a = orient2d(P, m, x) * o, b = orient2d(m, T, x) * o, c = orient2d(T, P, x) * o;
      if (a >= 0 && b >= 0 && c >= 0) return true;
    }
  }
  return false;
}

// The halfedge of mesh edge e in face f (-1: f has no such edge).
int halfedge_in(const SeamlessMesh& M, int e, int f) {
  for (int k = 0; k < 3; ++k)
    if (M.conn.edge_of[3 * f + k] == e) return 3 * f + k;
  return -1;
}

// A way to move an end: its whole line (as the separatrix runs) and where it leaves the cone.
struct Option {
  TracedLine line;
  TracedLine from_v;
  double at = 0;  // round v on the surface (vertex_wedges.h's positions)
};

// The ways end e can leave v on side a (toward_a) or b: to the point m of the strip across at the
// largest fraction that works, by a chord through the edge's face or along one of the side's
// edges at v (then across the strip at m), and from m straight on.
std::vector<Option> side_options(const SeamlessMesh& M, int v, int zero_edge, const Sides& S, const End& e, bool toward_a,
                                 const std::vector<TracedLine>& lines, const std::string& name) {
  std::vector<Option> options;
  const Side& side = toward_a ? S.a : S.b;
  const int h = side.h;  // in face fs: y -> w (side a), or w -> y (side b)
  const int fs = h / 3, g = side.faces.front(), w = e.w;
  const Vec2 wuv = toward_a ? uv_at(M, fs, h % 3 + 1) : M.uv(h), yuv = toward_a ? M.uv(h) : uv_at(M, fs, h % 3 + 1);
  const int kv = corner_of(M.mesh, g, v);
  const double unit = norm(yuv - wuv);
  std::vector<int> faces = side.faces;
  faces.insert(faces.end(), side.vfaces.begin() + (side.vfaces.empty() ? 0 : 1), side.vfaces.end());
  std::vector<char> blocked;
  const double room = nearest_other(M, faces, v, w, zero_edge, unit, lines, e.line, side.vedges, &blocked);
  if (room <= 0) return options;
  // fs's chart -> the chart of each face round w (from the last back to the first), then round v
  std::vector<Transition> to_face(side.faces.size()), to_vface(side.vfaces.size());
  {
    Transition T = M.transition[h];
    for (int i = static_cast<int>(side.faces.size()) - 1; i >= 0; --i) {
      to_face[i] = T;
      if (i > 0) T = T.then(M.transition[side.edges[i - 1]].inverse());
    }
    T = to_face[0];
    for (size_t i = 0; i < side.vfaces.size(); ++i) {
      to_vface[i] = T;  // vfaces[0] is faces[0]
      const int out = halfedge_in(M, M.conn.edge_of[side.vedges[i]], side.vfaces[i]);
      T = T.then(M.transition[out]);
    }
  }
  // e's chart -> fs's chart, round w
  const Transition to_fs = e.to_fan.then(S.fan.at(fs).second.inverse());
  const bool boundary = e.far_vertex < 0 && e.far_edge < 0;
  const Vec2 T = to_fs.apply(e.p1), dir = to_fs.apply_vector(e.p1 - e.p0);
  auto inside_edge = [&](int x, Vec2 mm) {  // mm strictly inside the edge of halfedge x (in its face's chart)
    const Vec2 a = M.uv(x), b = uv_at(M, x / 3, x % 3 + 1);
    return orient2d(a, b, mm) == 0 && dot(mm - a, b - a) > 0 && dot(mm - b, a - b) > 0;
  };
  double t = 0.5;
  for (int halvings = 0; halvings < kMaxHalvings; ++halvings, t *= 0.5) {
    if (!(2 * t < room)) continue;
    const Vec2 step = t * (yuv - wuv);
    const Vec2 m = wuv + step;
    if (!(m - wuv == step) || orient2d(wuv, yuv, m) != 0) {  // not exact in the chart
      continue;
    }
    // m inside every edge round w the chords cross (they all run the way of the last from w)
    bool inside = true;
    for (size_t i = 0; i + 1 < side.faces.size() && inside; ++i) inside = inside_edge(side.edges[i], to_face[i].apply(m));
    if (!inside) continue;
    // back onto the old line where it leaves its first face at w (strip_rejoin.h), else straight
    // from m to the old line's far end (its vertex, its waypoint or its moved tail)
    TracedLine piece;
    Vec2 piece_dir;
    const bool rejoined = rejoin_old_line(M, w, h, m, !toward_a, S.fan, e.from_v, &piece, &piece_dir);
    if (!rejoined) {
      LineStart st;
      st.vertex = -1;
      st.edge = h;
      st.at = m;
      st.direction = boundary ? dir : T - m;
      st.target = e.far_vertex;
      st.target_edge = e.far_edge;
      try {
        piece = trace_line(M, st, name);
      } catch (const AlgorithmError&) {
        continue;
      }
      if (boundary != piece.hit_boundary || piece.segments.empty()) continue;
      // no cone in the sliver between the old line and the new one: every face either touches
      bool sliver = false;
      for (const CurveSegment& x : piece.segments) {
        if (x.p0 == x.p1) continue;
        const int r = rotation_between(st.direction, x.p1 - x.p0);
        if (r < 0) continue;
        const Vec2 P = x.p0 + rotate(wuv - m, r);
        sliver = sliver || singular_in_sliver(M, x.face, P, x.p0, x.p1, boundary, v, e.far_vertex);
      }
      const Vec2 m_e = to_fs.inverse().apply(m), d_e = e.p1 - e.p0;
      const size_t old_end = e.tail >= 0 ? static_cast<size_t>(e.tail) : e.from_v.segments.size();
      for (size_t i = 1; i < old_end && !sliver; ++i) {
        const CurveSegment& x = e.from_v.segments[i];
        if (x.p0 == x.p1) continue;
        const int r = rotation_between(d_e, x.p1 - x.p0);
        if (r < 0) continue;
        const Vec2 mm = x.p0 + rotate(m_e - e.p0, r);
        sliver = singular_in_sliver(M, x.face, x.p0, mm, boundary ? mm + (x.p1 - x.p0) : x.p1, boundary, v, e.far_vertex);
      }
      if (sliver) continue;
      piece_dir = st.direction;
    }
    // the part from the strip's far side on: chords across the strip at m through the faces round
    // w but the first (on the piece's line), then the piece (and the old chord at the other end)
    TracedLine rest;
    for (size_t i = 1; i < side.faces.size(); ++i) {
      const int f = side.faces[i];
      const Vec2 mm = to_face[i].apply(m);
      rest.points.push_back(edge_point(M, side.edges[i - 1], lambda_on(M, side.edges[i - 1], to_face[i - 1].apply(m))));
      rest.segments.push_back(CurveSegment{f, false, -1, -1, mm, to_face[i].apply(m + piece_dir)});
    }
    rest.points.insert(rest.points.end(), piece.points.begin(), piece.points.end());
    rest.segments.insert(rest.segments.end(), piece.segments.begin(), piece.segments.end());
    if (!rejoined && e.tail >= 0) {  // the piece ends at the point the rest of the old line starts at
      rest.segments.insert(rest.segments.end(), e.from_v.segments.begin() + e.tail, e.from_v.segments.end());
      rest.points.insert(rest.points.end(), e.from_v.points.begin() + e.tail + 1, e.from_v.points.end());
    }
    rest.hit_boundary = piece.hit_boundary;
    CurvePoint pv;
    pv.kind = CurvePoint::Kind::vertex, pv.vertex = v;
    auto finish = [&](TracedLine L) {
      L.points.insert(L.points.end(), rest.points.begin(), rest.points.end());
      L.segments.insert(L.segments.end(), rest.segments.begin(), rest.segments.end());
      L.hit_boundary = rest.hit_boundary;
      Option o;
      o.from_v = L;
      o.line = e.at_start ? std::move(L) : reversed(M, L);
      options.push_back(std::move(o));
    };
    // (1) a chord from v through the edge's face to m
    {
      TracedLine L;
      pv.at = corner_point(M, g, kv);
      L.points.push_back(pv);
      L.segments.push_back(CurveSegment{g, false, -1, -1, uv_at(M, g, kv), to_face[0].apply(m)});
      finish(std::move(L));
    }
    // (2) along an edge at v (side.vedges[j], leaving v) to the point at m on it, then across the
    // strip at m through the faces round v back to the edge's face, to the point at m on its edge at w
    for (size_t j = 0; j < side.vedges.size(); ++j) {
      if (blocked[j]) break;  // (and those beyond: the way across the strip from them crosses that line)
      const int x = side.vedges[j], fx = x / 3;
      const int ex = M.conn.edge_of[x];
      const Transition to_fx = fx == side.vfaces[j]                                      ? to_vface[j]
                               : j + 1 < side.vfaces.size() && side.vfaces[j + 1] == fx ? to_vface[j + 1]
                                                                                      : to_vface[j].then(M.transition[halfedge_in(M, ex, side.vfaces[j])]);
      const Vec2 mx = to_fx.apply(m);
      if (!inside_edge(x, mx)) break;
      TracedLine L;
      pv.at = corner_point(M, fx, x % 3);
      L.points.push_back(pv);
      L.segments.push_back(CurveSegment{fx, true, x % 3, (x % 3 + 1) % 3, M.uv(x), mx});
      L.points.push_back(edge_point(M, x, lambda_on(M, x, mx)));
      bool ok = true;
      for (int i = static_cast<int>(j); i >= 0 && ok; --i) {  // through vfaces[i], out by its edge toward the edge (v, w)
        const int f = side.vfaces[i];
        const Vec2 mm = to_vface[i].apply(m);
        L.segments.push_back(CurveSegment{f, false, -1, -1, mm, to_vface[i].apply(m + piece_dir)});
        if (i == 0) break;
        const int out = halfedge_in(M, M.conn.edge_of[side.vedges[i - 1]], f);
        ok = out >= 0 && inside_edge(out, mm);
        if (ok) L.points.push_back(edge_point(M, out, lambda_on(M, out, mm)));
      }
      if (!ok) break;
      // (out of the edge's face, vfaces[0] = faces[0], by its edge at w: the first point of `rest`)
      finish(std::move(L));
    }
    return options;
  }
  return options;
}

}  // namespace

std::vector<SharedEdgeMove> separate_shared_zero_edges(const SeamlessMesh& M, int v, const std::vector<TracedLine>& lines,
                                                       const std::vector<char>& movable, const std::string& name) {
  std::vector<SharedEdgeMove> moves;
  if (M.conn.vertex_on_boundary[v] || !has_zero_uv_edge(M, v)) return moves;
  std::map<int, std::vector<End>> by_edge;  // first edge of UV length 0 -> the ends leaving along it
  struct AtV {
    int line;
    bool at_start;
    double at;
  };
  std::vector<CurveEnd> curves;  // every end at v, as vertex_wedges.h measures it
  std::vector<std::pair<int, bool>> curve_of;
  for (size_t i = 0; i < lines.size(); ++i) {
    const TracedLine& L = lines[i];
    if (L.points.empty() || L.segments.empty()) continue;
    const bool s0 = L.points.front().kind == CurvePoint::Kind::vertex && L.points.front().vertex == v;
    const bool s1 = L.points.back().kind == CurvePoint::Kind::vertex && L.points.back().vertex == v;
    if (s0 && s1) return moves;  // a loop at v: left alone
    for (const bool at_start : {true, false}) {
      if (!(at_start ? s0 : s1)) continue;
      curves.push_back(first_end(M, static_cast<int>(curves.size()), at_start ? L : reversed(M, L)));
      curve_of.push_back({static_cast<int>(i), at_start});
      End e;
      e.line = static_cast<int>(i);
      if (!movable[i] || !end_of(M, v, L, at_start, e)) continue;
      by_edge[M.conn.edge_of[along_halfedge(e.from_v.segments[0])]].push_back(std::move(e));
    }
  }
  std::vector<AtV> at;
  double total = 0;
  try {
    const std::vector<FanPosition> pos = end_positions(M, v, curves);
    for (size_t i = 0; i < pos.size(); ++i) at.push_back({curve_of[i].first, curve_of[i].second, pos[i].surface});
  } catch (const AlgorithmError&) {
    return moves;  // an end does not leave v itself
  }
  fan_edges(M, v, &total, nullptr);
  std::vector<TracedLine> now = lines;
  for (auto& [edge, ends] : by_edge) {
    if (ends.size() < 2 || ends.size() > 3) continue;
    Sides S;
    if (!sides_of(M, v, edge, S)) continue;
    const int g0 = S.a.faces.front(), w = M.mesh.faces[g0][(corner_of(M.mesh, g0, v) + 1) % 3];
    bool ok = true;
    for (End& e : ends) {
      auto it = S.fan.find(e.face);
      if (it == S.fan.end() || e.w != w) {
        ok = false;
        break;
      }
      e.fan_index = it->second.first;
      e.to_fan = it->second.second;
    }
    if (!ok) continue;
    // counter-clockwise round w: by face, then by direction inside a face
    std::stable_sort(ends.begin(), ends.end(), [](const End& x, const End& y) {
      if (x.fan_index != y.fan_index) return x.fan_index < y.fan_index;
      return orient2d(Vec2{0, 0}, x.p1 - x.p0, y.p1 - y.p0) > 0;
    });
    const End& first = ends.front();  // onto side b (clockwise of the edge round v)
    const End& last = ends.back();    // onto side a (counter-clockwise)
    const std::vector<Option> oa = side_options(M, v, edge, S, last, true, now, name);
    const std::vector<Option> ob = side_options(M, v, edge, S, first, false, now, name);
    // the positions of the others round v, in order, and the group's at the edge (first, middle, last)
    auto index_of = [&](const End& e) {
      for (size_t i = 0; i < at.size(); ++i)
        if (at[i].line == e.line && at[i].at_start == e.at_start) return static_cast<int>(i);
      return -1;
    };
    const int ia = index_of(last), ib = index_of(first), im = ends.size() == 3 ? index_of(ends[1]) : -1;
    if (ia < 0 || ib < 0 || (ends.size() == 3 && im < 0)) continue;
    const double edge_at = at[ia].at;
    // the cyclic order to keep: by position, the group's ends in their order at the edge
    auto order_of = [&](const std::vector<double>& p) {
      std::vector<int> idx(p.size());
      for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
      auto rank = [&](int i) { return i == ib ? 0 : i == im ? 1 : i == ia ? 2 : 1; };
      std::stable_sort(idx.begin(), idx.end(), [&](int x, int y) { return p[x] != p[y] ? p[x] < p[y] : rank(x) < rank(y); });
      return idx;
    };
    std::vector<double> base;
    for (const AtV& x : at) base.push_back(x.at);
    const std::vector<int> want = order_of(base);
    auto cyclic_equal = [](const std::vector<int>& x, const std::vector<int>& y) {
      if (x.size() != y.size()) return false;
      const size_t n = x.size();
      for (size_t s = 0; s < n; ++s) {
        bool eq = true;
        for (size_t i = 0; i < n && eq; ++i) eq = x[(i + s) % n] == y[i];
        if (eq) return true;
      }
      return false;
    };
    // of the choices that leave at most one end on the edge and keep the order, the one with the
    // narrowest widest corner round v
    int best_a = -2, best_b = -2;
    double best = 1e300;
    for (int ka = -1; ka < static_cast<int>(oa.size()); ++ka)
      for (int kb = -1; kb < static_cast<int>(ob.size()); ++kb) {
        const int on_edge = (ka < 0) + (kb < 0) + (im >= 0);
        if (on_edge > 1) continue;
        std::vector<double> p = base;
        auto place = [&](int i, const Option& o) {
          std::vector<CurveEnd> c{first_end(M, 0, o.from_v)};
          try {
            p[i] = end_positions(M, v, c)[0].surface;
          } catch (const AlgorithmError&) {
            p[i] = -1;
          }
        };
        if (ka >= 0) place(ia, oa[ka]);
        if (kb >= 0) place(ib, ob[kb]);
        if ((ka >= 0 && p[ia] < 0) || (kb >= 0 && p[ib] < 0)) continue;
        // strictly off the edge on its own side
        auto ccw = [&](double x) { return std::fmod(x - edge_at + 2 * total, total); };  // from the edge
        if (ka >= 0 && !(ccw(p[ia]) > 0 && ccw(p[ia]) < total / 2)) continue;
        if (kb >= 0 && !(ccw(p[ib]) > total / 2)) continue;
        const std::vector<int> got = order_of(p);
        if (!cyclic_equal(got, want)) continue;
        double widest = 0;
        for (size_t i = 0; i < got.size(); ++i) {
          const double x = p[got[i]], y = i + 1 < got.size() ? p[got[i + 1]] : p[got[0]] + total;
          widest = std::max(widest, y - x);
        }
        if (widest < best - 1e-12) best = widest, best_a = ka, best_b = kb;
      }
    if (best_a < -1) continue;
    for (const auto& [e, k, o] : {std::tuple<const End*, int, const std::vector<Option>*>{&last, best_a, &oa},
                                  std::tuple<const End*, int, const std::vector<Option>*>{&first, best_b, &ob}}) {
      if (k < 0) continue;
      now[e->line] = (*o)[k].line;
      moves.push_back({e->line, e->at_start, (*o)[k].line});
    }
  }
  return moves;
}

Vec3 zero_area_chord_direction(const SeamlessMesh& M, const TracedLine& L, bool at_start) {
  if (L.segments.empty() || L.points.size() < 2) return {0, 0, 0};
  const CurveSegment& g = at_start ? L.segments.front() : L.segments.back();
  if (g.along_edge || !zero_area(M, g.face)) return {0, 0, 0};
  const size_t n = L.points.size();
  return at_start ? L.points[1].at.x - L.points[0].at.x : L.points[n - 2].at.x - L.points[n - 1].at.x;
}

}  // namespace tmq::embed
