#include "tools/embed/corner_split.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/embed/vertex_wedges.h"

namespace tmq::embed {
namespace {

constexpr double kDeg = M_PI / 180;
// Ends move at most this far round the cone (surface and charts), and no two
// ends come closer than kMinWedge.
constexpr double kMaxMove = 120 * kDeg, kMaxChartMove = 150 * kDeg, kMinWedge = 1e-6;
// A waypoint lies at most this share of the way from the cone to the route's next point: the rest
// of the route keeps (most of) its direction, and the patches along it their shape.
constexpr double kMaxShare = 0.5;
// The widest corner a split aims for: no need to move ends once every corner is this narrow.
constexpr double kGoodWedge = 150 * kDeg;

// x - y wrapped into (-total/2, total/2]
double wrapped(double d, double total) {
  d = std::fmod(d, total);
  if (d > total / 2) d -= total;
  if (d <= -total / 2) d += total;
  return d;
}

struct Option {
  double at = 0;  // unwrapped position (near the end's own)
  int candidate = -1;
  double move = 0;
};

}  // namespace

CornerSplit split_corners(const std::vector<double>& ends, double total, const std::vector<double>& candidates,
                          double max_move, double good, const std::function<bool(int, int)>& allowed) {
  CornerSplit out;
  const int k = static_cast<int>(ends.size());
  out.pick.assign(k, -1);
  if (k == 0) return out;
  for (int i = 0; i < k; ++i)
    out.widest_before = std::max(out.widest_before, i + 1 < k ? ends[i + 1] - ends[i] : ends[0] + total - ends[i]);
  out.widest_after = out.widest_before;
  if (k == 1) return out;
  std::vector<std::vector<Option>> opt(k);
  for (int i = 0; i < k; ++i) {
    opt[i].push_back({ends[i], -1, 0});
    for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
      const double d = wrapped(candidates[c] - ends[i], total);
      if (d != 0 && std::fabs(d) <= max_move && (!allowed || allowed(i, c))) opt[i].push_back({ends[i] + d, c, std::fabs(d)});
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  // 1. the narrowest widest corner reachable (minimax over chains with the first option fixed)
  double best_widest = inf;
  for (const Option& first : opt[0]) {
    std::vector<double> cur{0};
    std::vector<Option> prev{first};
    for (int i = 1; i < k; ++i) {
      std::vector<double> next(opt[i].size(), inf);
      for (size_t b = 0; b < opt[i].size(); ++b)
        for (size_t a = 0; a < prev.size(); ++a) {
          const double wedge = opt[i][b].at - prev[a].at;
          if (!(wedge > kMinWedge) || cur[a] == inf) continue;
          next[b] = std::min(next[b], std::max(cur[a], wedge));
        }
      cur = next;
      prev = opt[i];
    }
    for (size_t a = 0; a < prev.size(); ++a) {
      const double wedge = first.at + total - prev[a].at;
      if (wedge > kMinWedge && cur[a] < inf) best_widest = std::min(best_widest, std::max(cur[a], wedge));
    }
  }
  if (best_widest == inf) return out;
  const double bound = std::max(best_widest, std::min(good, out.widest_before)) + 1e-12;
  // 2. with every corner within the bound: fewest moved ends, then the least total move
  struct Cost {
    int moved = 0;
    double move = 0;
    bool operator<(const Cost& o) const { return moved != o.moved ? moved < o.moved : move < o.move - 1e-12; }
  };
  const Cost none{std::numeric_limits<int>::max(), inf};
  Cost best = none;
  for (size_t f = 0; f < opt[0].size(); ++f) {
    const Option& first = opt[0][f];
    std::vector<std::vector<Cost>> cost(k);
    std::vector<std::vector<int>> from(k);
    cost[0].assign(opt[0].size(), none);
    cost[0][f] = {first.candidate >= 0 ? 1 : 0, first.move};
    from[0].assign(opt[0].size(), -1);
    for (int i = 1; i < k; ++i) {
      cost[i].assign(opt[i].size(), none);
      from[i].assign(opt[i].size(), -1);
      for (size_t b = 0; b < opt[i].size(); ++b)
        for (size_t a = 0; a < opt[i - 1].size(); ++a) {
          if (cost[i - 1][a].moved == none.moved) continue;
          const double wedge = opt[i][b].at - opt[i - 1][a].at;
          if (!(wedge > kMinWedge) || wedge > bound) continue;
          const Cost c{cost[i - 1][a].moved + (opt[i][b].candidate >= 0 ? 1 : 0), cost[i - 1][a].move + opt[i][b].move};
          if (c < cost[i][b]) cost[i][b] = c, from[i][b] = static_cast<int>(a);
        }
    }
    for (size_t a = 0; a < opt[k - 1].size(); ++a) {
      const double wedge = first.at + total - opt[k - 1][a].at;
      if (cost[k - 1][a].moved == none.moved || !(wedge > kMinWedge) || wedge > bound) continue;
      if (!(cost[k - 1][a] < best)) continue;
      best = cost[k - 1][a];
      std::vector<int> chain(k);
      chain[k - 1] = static_cast<int>(a);
      for (int i = k - 1; i > 0; --i) chain[i - 1] = from[i][chain[i]];
      double widest = 0;
      for (int i = 0; i < k; ++i) {
        out.pick[i] = opt[i][chain[i]].candidate;
        const double next = i + 1 < k ? opt[i + 1][chain[i + 1]].at : opt[0][chain[0]].at + total;
        widest = std::max(widest, next - opt[i][chain[i]].at);
      }
      out.widest_after = widest;
    }
  }
  return out;
}

std::vector<EndMove> split_cone_corners(const SeamlessMesh& M, int v, const std::vector<SeparatrixEnd>& ends,
                                        double split_from, double* widest_before, double* widest_after,
                                        const std::function<bool(int)>& passed) {
  std::vector<EndMove> moves;
  if (widest_before) *widest_before = 0;
  if (widest_after) *widest_after = 0;
  if (M.conn.vertex_on_boundary[v] || ends.size() < 2) return moves;
  std::vector<CurveEnd> curve;
  for (size_t i = 0; i < ends.size(); ++i) curve.push_back({static_cast<int>(i), ends[i].face, ends[i].direction, 0});
  const std::vector<FanPosition> at = end_positions(M, v, curve);
  double total3 = 0, total2 = 0;
  const std::vector<FanEdge> edges = fan_edges(M, v, &total3, &total2);
  std::vector<int> order(ends.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return at[a].surface < at[b].surface; });
  std::vector<double> pos;
  for (int i : order) pos.push_back(at[i].surface);
  std::vector<int> cand_edge;
  std::vector<double> cand;
  for (size_t e = 0; e < edges.size(); ++e) {
    const int w = edges[e].vertex;
    if (M.vertex_kind[w] == VertexKind::cone || M.vertex_kind[w] == VertexKind::boundary_corner ||
        M.conn.vertex_on_boundary[w] || (passed && passed(w)))
      continue;
    bool taken = false;  // an end runs along it already
    for (double p : pos) taken = taken || std::fabs(wrapped(edges[e].at.surface - p, total3)) < 1e-9;
    if (taken) continue;
    cand_edge.push_back(static_cast<int>(e));
    cand.push_back(edges[e].at.surface);
  }
  // the waypoint of end i (an index in ends) moved to fan edge e; false when the move is not possible
  auto waypoint = [&](int i, const FanEdge& edge, Waypoint& W) {
    const SeparatrixEnd& E = ends[i];
    const double chart_move = wrapped(edge.at.chart - at[i].chart, total2);
    const double surface_move = wrapped(edge.at.surface - at[i].surface, total3);
    if (std::fabs(chart_move) > kMaxChartMove || (chart_move > 0) != (surface_move > 0)) return false;
    // the rotation from the development into the end face's chart
    int r = 0;
    double best = -2;
    for (int q = 0; q < 4; ++q) {
      const Vec2 d = rotate(E.dev_direction, q);
      const double c = dot(d, E.direction) / (norm(d) * norm(E.direction));
      if (c > best) best = c, r = q;
    }
    const int ri = (4 - r) % 4;
    const int cv = corner_of(M.mesh, E.face, v);
    const Transition face_to_dev{ri, E.dev_cone - rotate(M.uv(3 * E.face + cv), ri)};
    // walk round v from the end's face to the edge's face: chart of the current face -> end face's
    Transition A;
    int h = 3 * E.face + cv;
    const bool ccw = surface_move > 0;
    for (size_t steps = 0; h / 3 != edge.face; ++steps) {
      if (steps > edges.size() || h < 0) return false;
      if (ccw) {
        const int nh = M.conn.twin[prev_halfedge(h)];
        if (nh < 0) return false;
        A = M.transition[nh].then(A);
        h = nh;
      } else {
        const int tw = M.conn.twin[h];
        if (tw < 0) return false;
        A = M.transition[tw].then(A);
        h = next_halfedge(tw);
      }
    }
    W.vertex = edge.vertex;
    W.face = edge.face;
    W.face_to_dev = A.then(face_to_dev);
    W.dev = W.face_to_dev.apply(M.uv(3 * edge.face + (h % 3 + 1) % 3));
    // between the cone and the next point of the route, along it, in the first part of the way
    const Vec2 along = E.dev_next - E.dev_cone;
    const double x = dot(W.dev - E.dev_cone, along);
    return x > 0 && x < kMaxShare * dot(along, along);
  };
  auto allowed = [&](int j, int c) {
    if (!ends[order[j]].movable) return false;
    Waypoint W;
    return waypoint(order[j], edges[cand_edge[c]], W);
  };
  const CornerSplit split = split_corners(pos, total3, cand, kMaxMove, kGoodWedge, allowed);
  if (widest_before) *widest_before = split.widest_before / kDeg;
  if (widest_after) *widest_after = split.widest_before / kDeg;
  if (split.widest_before / kDeg < split_from || !(split.widest_after < split.widest_before - 1e-9)) return moves;
  for (size_t j = 0; j < order.size(); ++j) {
    if (split.pick[j] < 0) continue;
    Waypoint W;
    if (!waypoint(order[j], edges[cand_edge[split.pick[j]]], W)) return {};
    moves.push_back({order[j], W});
  }
  if (widest_after) *widest_after = split.widest_after / kDeg;
  return moves;
}

}  // namespace tmq::embed
