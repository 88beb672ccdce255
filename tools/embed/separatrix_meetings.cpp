#include "tools/embed/separatrix_meetings.h"

#include <gmpxx.h>

#include <algorithm>
#include <map>
#include <utility>

#include "formats/errors.h"
#include "formats/predicates.h"

namespace tmq::embed {
namespace {

// ---- exact rational helpers
struct QPoint {
  mpq_class u, v;
};
// Intersection of the lines (a0,a1) and (b0,b1); false when parallel. t: parameter along a.
bool intersect(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, QPoint& X, double& t) {
  mpq_class ax(a0.u), ay(a0.v), dax = mpq_class(a1.u) - ax, day = mpq_class(a1.v) - ay;
  mpq_class bx(b0.u), by(b0.v), dbx = mpq_class(b1.u) - bx, dby = mpq_class(b1.v) - by;
  mpq_class den = dax * dby - day * dbx;
  if (sgn(den) == 0) return false;
  mpq_class s = ((bx - ax) * dby - (by - ay) * dbx) / den;
  X.u = ax + s * dax;
  X.v = ay + s * day;
  t = s.get_d();
  return true;
}
int orient_q(Vec2 a, Vec2 b, const QPoint& X) {
  mpq_class ax(a.u), ay(a.v);
  mpq_class c = (mpq_class(b.u) - ax) * (X.v - ay) - (mpq_class(b.v) - ay) * (X.u - ax);
  return sgn(c);
}
bool collinear(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) { return orient2d(a0, a1, b0) == 0 && orient2d(a0, a1, b1) == 0; }

}  // namespace

std::vector<Meeting> find_meetings(const SeamlessMesh& M, const std::vector<TracedLine>& lines,
                                   const std::function<std::string(int)>& sep_name) {
  const int S = static_cast<int>(lines.size());
  std::vector<Meeting> meetings;
  std::map<int, std::vector<std::pair<int, int>>> vertex_hits, edge_hits, edge_along, face_chords;
  for (int s = 0; s < S; ++s) {
    const TracedLine& L = lines[s];
    if (L.points.empty()) continue;
    const int np = static_cast<int>(L.points.size());
    for (int j = 1; j < np; ++j) {
      const CurvePoint& p = L.points[j];
      if (j == np - 1) continue;  // the end: a singularity or the boundary
      if (p.kind == CurvePoint::Kind::vertex) vertex_hits[p.vertex].push_back({s, j});
      else edge_hits[M.conn.edge_of[p.halfedge]].push_back({s, j});
    }
    for (int i = 0; i < static_cast<int>(L.segments.size()); ++i) {
      const CurveSegment& g = L.segments[i];
      if (g.along_edge) {
        int h = (g.to_corner == (g.from_corner + 1) % 3) ? 3 * g.face + g.from_corner : 3 * g.face + g.to_corner;
        edge_along[M.conn.edge_of[h]].push_back({s, i});
      } else {
        face_chords[g.face].push_back({s, i});
      }
    }
  }
  auto add = [&](int s0, Pos p0, int s1, Pos p1, const SurfacePoint& at) {
    Meeting m;
    m.s[0] = s0, m.s[1] = s1, m.pos[0] = p0, m.pos[1] = p1, m.at = at;
    meetings.push_back(m);
  };
  for (auto& [v, hits] : vertex_hits)
    for (size_t a = 0; a < hits.size(); ++a)
      for (size_t b = a + 1; b < hits.size(); ++b)
        add(hits[a].first, {2L * hits[a].second, 0}, hits[b].first, {2L * hits[b].second, 0},
            lines[hits[a].first].points[hits[a].second].at);
  // The line of separatrix s through its point j on the edge of in_halfedge, in the chart of
  // face(in_halfedge): that of the segment arriving there, or, where that one runs along the edge
  // (a part of an edge, or a chord through a face of zero area in the charts: an end moved across a
  // strip of width 0, strip_separation.h), that of the segment leaving it.
  auto hit_line = [&](int s, int j, int in_halfedge, Vec2& q0, Vec2& q1) {
    const CurvePoint& p = lines[s].points[j];
    const CurveSegment* g = &lines[s].segments[j - 1];
    const int e = M.conn.edge_of[p.halfedge];
    auto in_face = [&](int f) {  // the halfedge of the edge in face f (-1: none)
      for (int k = 0; k < 3; ++k)
        if (M.conn.edge_of[3 * f + k] == e) return 3 * f + k;
      return -1;
    };
    int h = g->face == p.halfedge / 3 ? p.halfedge : in_face(g->face);
    auto on_edge = [&](const CurveSegment& x, int hx) {
      if (hx < 0) return false;
      const Vec2 a = M.uv(hx), b = M.uv(3 * (hx / 3) + (hx % 3 + 1) % 3);
      return x.along_edge || (orient2d(a, b, x.p0) == 0 && orient2d(a, b, x.p1) == 0);
    };
    if (on_edge(*g, h) && static_cast<size_t>(j) < lines[s].segments.size()) {
      const CurveSegment* n = &lines[s].segments[j];
      const int hn = in_face(n->face);
      if (hn >= 0 && !on_edge(*n, hn)) g = n, h = hn;
    }
    q0 = g->p0, q1 = g->p1;
    if (h >= 0 && h != in_halfedge) {  // the twin: into the chart of face(in_halfedge)
      const Transition& T = M.transition[h];
      q0 = T.apply(q0), q1 = T.apply(q1);
    }
  };
  for (auto& [e, hits] : edge_hits) {
    for (size_t a = 0; a < hits.size(); ++a)
      for (size_t b = a + 1; b < hits.size(); ++b) {
        const int h = lines[hits[a].first].points[hits[a].second].halfedge;
        Vec2 a0, a1, b0, b1;
        hit_line(hits[a].first, hits[a].second, h, a0, a1);
        hit_line(hits[b].first, hits[b].second, h, b0, b1);
        QPoint X;
        double tt;
        if (!intersect(a0, a1, b0, b1, X, tt)) {
          if (collinear(a0, a1, b0, b1))
            throw OverlapError(sep_name(hits[a].first) + " and " + sep_name(hits[b].first) + " overlap (they run on one line)",
                               hits[a].first, hits[b].first);
          continue;
        }
        const Vec2 ua = M.uv(h), ub = M.uv(3 * (h / 3) + (h % 3 + 1) % 3);
        if (orient_q(ua, ub, X) != 0) continue;
        add(hits[a].first, {2L * hits[a].second, 0}, hits[b].first, {2L * hits[b].second, 0},
            lines[hits[a].first].points[hits[a].second].at);
      }
    auto al = edge_along.find(e);
    if (al == edge_along.end()) continue;
    for (auto [s1, i1] : al->second)
      for (auto [s2, j2] : hits) {
        const CurveSegment& g = lines[s1].segments[i1];
        const CurvePoint& p = lines[s2].points[j2];
        const int va = M.mesh.faces[g.face][g.from_corner];
        auto mu_of = [&](const CurvePoint& q) {
          const int hv = M.mesh.faces[q.halfedge / 3][q.halfedge % 3];
          return hv == va ? q.lambda : 1 - q.lambda;
        };
        const double mu = mu_of(p);
        // a segment along part of the edge (from or to a point on it, strip_separation.h): the
        // points on the edge beyond it, and its own ends, are not on it
        if (s1 == s2 && (j2 == i1 || j2 == i1 + 1)) continue;
        const CurvePoint &q0 = lines[s1].points[i1], &q1 = lines[s1].points[i1 + 1];
        const double lo = q0.kind == CurvePoint::Kind::edge ? mu_of(q0) : 0, hi = q1.kind == CurvePoint::Kind::edge ? mu_of(q1) : 1;
        if (mu < std::min(lo, hi) || mu > std::max(lo, hi)) continue;
        add(s1, {2L * i1 + 1, mu}, s2, {2L * j2, 0}, p.at);
      }
  }
  for (auto& [e, al] : edge_along)
    if (al.size() > 1)
      throw OverlapError(sep_name(al[0].first) + " and " + sep_name(al[1].first) + " run along the same mesh edge",
                         al[0].first, al[1].first);
  for (auto& [f, chords] : face_chords)
    for (size_t a = 0; a < chords.size(); ++a)
      for (size_t b = a + 1; b < chords.size(); ++b) {
        const CurveSegment& g1 = lines[chords[a].first].segments[chords[a].second];
        const CurveSegment& g2 = lines[chords[b].first].segments[chords[b].second];
        QPoint X;
        double t1, t2;
        if (!intersect(g1.p0, g1.p1, g2.p0, g2.p1, X, t1)) {
          if (collinear(g1.p0, g1.p1, g2.p0, g2.p1))
            throw OverlapError(sep_name(chords[a].first) + " and " + sep_name(chords[b].first) + " overlap in face " + std::to_string(f),
                               chords[a].first, chords[b].first);
          continue;
        }
        const Vec2 u0 = M.uv(3 * f), u1 = M.uv(3 * f + 1), u2 = M.uv(3 * f + 2);
        if (orient_q(u0, u1, X) <= 0 || orient_q(u1, u2, X) <= 0 || orient_q(u2, u0, X) <= 0) continue;
        QPoint Y;
        intersect(g2.p0, g2.p1, g1.p0, g1.p1, Y, t2);
        add(chords[a].first, {2L * chords[a].second + 1, t1}, chords[b].first, {2L * chords[b].second + 1, t2},
            face_point(M, f, {X.u.get_d(), X.v.get_d()}));
      }
  return meetings;
}

}  // namespace tmq::embed
