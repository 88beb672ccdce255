#include "tools/embed/strip_rejoin.h"

#include <cmath>

#include "formats/predicates.h"
#include "tools/embed/corner_bend.h"

namespace tmq::embed {

bool rejoin_old_line(const SeamlessMesh& M, int w, int h, Vec2 m, bool ccw, const WFan& fan, const TracedLine& from_v,
                     TracedLine* piece, Vec2* dir) {
  const std::vector<CurvePoint>& P = from_v.points;
  const std::vector<CurveSegment>& G = from_v.segments;
  if (G.size() < 3 || P.size() != G.size() + 1) return false;  // (the old line goes on after point 2)
  const CurvePoint& X = P[2];
  const int F = G[1].face, fs = h / 3;
  const auto itF = fan.find(F), itS = fan.find(fs);
  if (X.kind == CurvePoint::Kind::inside || itF == fan.end() || itS == fan.end()) return false;
  Vec2 xf;
  if (X.kind == CurvePoint::Kind::vertex) {
    const int c = corner_of(M.mesh, F, X.vertex);
    if (c < 0 || X.vertex == w) return false;
    xf = M.uv(3 * F + c);
  } else {
    xf = curve_point_uv(M, X, F);
    if (std::isnan(xf.u)) return false;
  }
  // in the common chart
  const Vec2 xc = itF->second.second.apply(xf), mc = itS->second.second.apply(m);
  {  // the chord leaves m into fs (the strip's side is an edge of fs)
    const Vec2 a = M.uv(h), b = M.uv(3 * fs + (h % 3 + 1) % 3);
    if (orient2d(a, b, itS->second.second.inverse().apply(xc)) <= 0) return false;
  }
  TracedLine out;
  const int th = M.conn.twin[h];
  const double l = lambda_on(M, h, m);
  out.points.push_back(th >= 0 ? edge_point(M, th, 1 - l) : edge_point(M, h, l));
  int f = fs;
  bool reached = false;
  Vec2 first_dir{0, 0};
  for (size_t steps = 0; steps <= fan.size() && !reached; ++steps) {
    const auto it = fan.find(f);
    const int c = corner_of(M.mesh, f, w);
    if (it == fan.end() || c < 0) return false;
    const Transition to_f = it->second.second.inverse();
    const Vec2 a = to_f.apply(mc), b = to_f.apply(xc);  // the chord's line in f's chart
    const int exit_h = ccw ? 3 * f + (c + 2) % 3 : 3 * f + c;  // the edge at w it leaves f by
    const int exit_corner = ccw ? (c + 2) % 3 : (c + 1) % 3, entry_corner = ccw ? (c + 1) % 3 : (c + 2) % 3;
    if (X.kind == CurvePoint::Kind::vertex) {
      if (M.mesh.faces[f][entry_corner] == X.vertex) return false;  // (along the strip's side)
      reached = M.mesh.faces[f][exit_corner] == X.vertex;
    } else {
      reached = M.conn.edge_of[3 * f + (c + 1) % 3] == M.conn.edge_of[X.halfedge];  // the edge opposite w
    }
    if (reached) {
      out.segments.push_back(CurveSegment{f, false, -1, -1, a, b});
      out.points.push_back(X);
      if (f == fs) first_dir = b - a;
      break;
    }
    if (f == F) return false;
    // across the edge at w strictly inside it, ahead on the chord
    const Vec2 e0 = M.uv(exit_h), e1 = M.uv(3 * f + (exit_h % 3 + 1) % 3), d = b - a;
    const int s0 = orient2d(a, b, e0), s1 = orient2d(a, b, e1);
    if (s0 == 0 || s1 == 0 || s0 == s1) return false;
    const double den = cross(e1 - e0, d);
    const double lam = cross(a - e0, d) / den, t = cross(e0 - a, e1 - e0) / cross(d, e1 - e0);
    if (!(lam > kRejoinGap && lam < 1 - kRejoinGap) || !(t > 0 && t < 1)) return false;
    out.segments.push_back(CurveSegment{f, false, -1, -1, a, b});
    out.points.push_back(edge_point(M, exit_h, lam));
    if (f == fs) first_dir = b - a;
    const int tw = M.conn.twin[exit_h];
    if (tw < 0) return false;
    f = tw / 3;
  }
  if (!reached) return false;
  out.segments.insert(out.segments.end(), G.begin() + 2, G.end());
  out.points.insert(out.points.end(), P.begin() + 3, P.end());
  out.hit_boundary = from_v.hit_boundary;
  *piece = std::move(out);
  *dir = first_dir;
  return true;
}

}  // namespace tmq::embed
