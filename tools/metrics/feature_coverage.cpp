#include "tools/metrics/feature_coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace tmq {

namespace {

double point_segment_distance(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(p - a, ab) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

}  // namespace

FeatureCoverage feature_edges_on_layout(const SeamlessMesh& m, const Layout& layout) {
  FeatureCoverage r;
  const auto& P = m.mesh.positions;
  std::vector<std::array<int, 2>> edges;
  for (int e = 0; e < m.conn.num_edges(); ++e) {
    if (!m.edge_is_feature[e]) continue;
    const int h = m.conn.edge_halfedge[e];
    const auto& f = m.mesh.faces[h / 3];
    edges.push_back({f[h % 3], f[(h % 3 + 1) % 3]});
  }
  r.feature_edges = static_cast<long>(edges.size());
  if (edges.empty()) return r;
  Vec3 lo = P.front(), hi = P.front();
  for (const Vec3& p : P) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double tol = 1e-7 * std::max(norm(hi - lo), 1e-300);
  // Midpoints in a hash grid with cells of the mean feature edge length.
  double mean = 0;
  for (const auto& e : edges) mean += norm(P[e[1]] - P[e[0]]);
  const double cell = std::max(mean / static_cast<double>(edges.size()), 1e3 * tol);
  auto key = [&](long i, long j, long k) {
    return (static_cast<std::uint64_t>(i & 0x1fffff) << 42) | (static_cast<std::uint64_t>(j & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(k & 0x1fffff);
  };
  auto idx = [&](double x, double o) { return static_cast<long>(std::floor((x - o) / cell)); };
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  std::vector<Vec3> mid(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    mid[i] = 0.5 * (P[edges[i][0]] + P[edges[i][1]]);
    grid[key(idx(mid[i].x, lo.x), idx(mid[i].y, lo.y), idx(mid[i].z, lo.z))].push_back(static_cast<int>(i));
  }
  std::vector<char> covered(edges.size(), 0);
  for (const LayoutArc& a : layout.arcs)
    for (size_t s = 0; s + 1 < a.polyline.size(); ++s) {
      const Vec3 p = a.polyline[s].x, q = a.polyline[s + 1].x;
      const long i0 = idx(std::min(p.x, q.x) - tol, lo.x), i1 = idx(std::max(p.x, q.x) + tol, lo.x);
      const long j0 = idx(std::min(p.y, q.y) - tol, lo.y), j1 = idx(std::max(p.y, q.y) + tol, lo.y);
      const long k0 = idx(std::min(p.z, q.z) - tol, lo.z), k1 = idx(std::max(p.z, q.z) + tol, lo.z);
      if ((i1 - i0 + 1) * (j1 - j0 + 1) * (k1 - k0 + 1) > 1000000) continue;  // a segment far longer than any edge
      for (long i = i0; i <= i1; ++i)
        for (long j = j0; j <= j1; ++j)
          for (long k = k0; k <= k1; ++k) {
            auto it = grid.find(key(i, j, k));
            if (it == grid.end()) continue;
            for (int e : it->second)
              if (!covered[e] && point_segment_distance(mid[e], p, q) <= tol) covered[e] = 1;
          }
    }
  for (size_t i = 0; i < edges.size(); ++i)
    if (!covered[i]) {
      if (!r.uncovered) r.first_uncovered = edges[i];
      ++r.uncovered;
    }
  return r;
}

}  // namespace tmq
