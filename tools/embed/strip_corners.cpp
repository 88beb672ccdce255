#include "tools/embed/strip_corners.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "formats/errors.h"
#include "tools/embed/corner_split.h"
#include "tools/embed/strip_separation.h"
#include "tools/embed/vertex_wedges.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

constexpr double kDeg = M_PI / 180;
// No need to move ends once every corner is this narrow (as corner_split.cpp).
constexpr double kGoodWedge = 150 * kDeg;

// The corner whose first edge is the first segment of L with a UV length (a mesh edge from the
// cone's UV point), as (face, corner); false when that segment runs inside a face.
bool first_edge_corner(const SeamlessMesh& M, const TracedLine& L, int& face, int& corner) {
  for (const CurveSegment& g : L.segments) {
    if (!g.along_edge) return false;
    const Vec2 a = M.uv(3 * g.face + g.from_corner), b = M.uv(3 * g.face + g.to_corner);
    if (a == b) continue;
    if (g.to_corner == (g.from_corner + 1) % 3) {
      face = g.face, corner = g.from_corner;
      return true;
    }
    // the edge is the second of its corner here: the first in the face across it
    const int t = M.conn.twin[3 * g.face + g.to_corner];
    if (t < 0) return false;
    face = t / 3, corner = t % 3;
    return true;
  }
  return false;
}

}  // namespace

CurveEnd first_end(const SeamlessMesh& M, int id, const TracedLine& L) {
  const CurveSegment& g = L.segments.front();
  if (!g.along_edge) return {id, g.face, g.p1 - g.p0, 0, zero_area_chord_direction(M, L, true)};
  int f = g.face;
  Vec2 d = M.uv(3 * g.face + g.to_corner) - M.uv(3 * g.face + g.from_corner);
  if (g.to_corner != (g.from_corner + 1) % 3) {
    const int t = M.conn.twin[3 * g.face + g.to_corner];  // the edge from the cone, in the face across it
    if (t >= 0) {
      f = t / 3;
      d = M.uv(3 * f + (t % 3 + 1) % 3) - M.uv(t);
    }
  }
  return {id, f, d, 0};
}

bool strip_end_back(const SeamlessMesh& M, int v, const TracedLine& L, int start_vertex, StripConeEnd* e) {
  if (L.segments.empty()) return false;
  auto zero = [&](const CurveSegment& g) {
    return g.along_edge && M.uv(3 * g.face + g.from_corner) == M.uv(3 * g.face + g.to_corner);
  };
  int k = static_cast<int>(L.segments.size()) - 1;
  while (k > 0 && zero(L.segments[k])) --k;
  const CurveSegment& g = L.segments[k];
  const CurvePoint& y = L.points[k + 1];
  if (zero(g) || y.kind != CurvePoint::Kind::vertex) return false;
  const int cy = g.along_edge ? g.to_corner : corner_of(M.mesh, g.face, y.vertex);
  if (cy < 0) return false;
  e->start = LineStart{};
  e->start.vertex = v;
  e->start.halfedge = 3 * g.face + cy;
  e->start.direction = g.p0 - g.p1;  // the whole displacement back, in the piece's face's chart
  e->start.rotate = 1;
  e->start.target = start_vertex;
  e->line = reversed(M, L);
  return true;
}

bool shares_an_edge(const SeamlessMesh& M, const std::vector<TracedLine>& lines, int s) {
  auto edges_of = [&](const TracedLine& Lt) {
    std::set<int> e;
    for (const CurveSegment& g : Lt.segments)
      if (g.along_edge)
        e.insert(M.conn.edge_of[g.to_corner == (g.from_corner + 1) % 3 ? 3 * g.face + g.from_corner : 3 * g.face + g.to_corner]);
    return e;
  };
  const std::set<int> mine = edges_of(lines[s]);
  for (size_t o = 0; o < lines.size(); ++o) {
    if (static_cast<int>(o) == s) continue;
    for (int e : edges_of(lines[o]))
      if (mine.count(e)) return true;
  }
  return false;
}

std::vector<StripEndMove> split_strip_cone_corners(const SeamlessMesh& M, int v, const std::vector<StripConeEnd>& ends,
                                                   double split_from, const std::string& name) {
  if (M.conn.vertex_on_boundary[v] || ends.size() < 2) return {};
  for (const StripConeEnd& e : ends)
    if (e.line.segments.empty() || e.line.points.front().vertex != v) return {};
  std::vector<CurveEnd> curves;
  for (size_t i = 0; i < ends.size(); ++i) curves.push_back(first_end(M, static_cast<int>(i), ends[i].line));
  std::vector<FanPosition> at;
  try {
    at = end_positions(M, v, curves);
  } catch (const AlgorithmError&) {
    return {};  // an end does not leave the cone itself
  }
  double total3 = 0;
  fan_edges(M, v, &total3, nullptr);
  // the options: per end, its line retraced along each other edge of its run
  struct Option {
    int end;
    double at;
    TracedLine line;
  };
  std::vector<Option> options;
  for (size_t i = 0; i < ends.size(); ++i) {
    int f = -1, c = -1;
    if (!first_edge_corner(M, ends[i].line, f, c)) continue;
    const Vec2 d = M.uv(3 * f + (c + 1) % 3) - M.uv(3 * f + c);
    for (const EdgeAlong& x : edges_along(M, f, c, d)) {
      if (x.face == f && x.corner == c) continue;
      LineStart st = ends[i].start;
      st.first_face = x.face, st.first_corner = x.corner;
      TracedLine line;
      try {
        line = trace_line(M, st, name);
      } catch (const AlgorithmError&) {
        continue;
      }
      if (line.segments.empty() || line.points.front().vertex != v) continue;
      std::vector<FanPosition> p;
      try {
        p = end_positions(M, v, {first_end(M, static_cast<int>(i), line)});
      } catch (const AlgorithmError&) {
        continue;
      }
      if (std::fabs(p[0].surface - at[i].surface) < 1e-9) continue;  // leaves the cone by the same edge
      options.push_back({static_cast<int>(i), p[0].surface, std::move(line)});
    }
  }
  if (options.empty()) return {};
  std::vector<int> order(ends.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return at[a].surface < at[b].surface; });
  std::vector<double> pos, cand;
  for (int i : order) pos.push_back(at[i].surface);
  for (const Option& o : options) cand.push_back(o.at);
  const CornerSplit split = split_corners(pos, total3, cand, 2 * M_PI, kGoodWedge,
                                          [&](int j, int k) { return options[k].end == order[j]; });
  if (split.widest_before / kDeg < split_from || !(split.widest_after < split.widest_before - 1e-9)) return {};
  std::vector<StripEndMove> moves;
  for (size_t j = 0; j < order.size(); ++j)
    if (split.pick[j] >= 0) moves.push_back({order[j], options[split.pick[j]].line});
  return moves;
}

}  // namespace tmq::embed
