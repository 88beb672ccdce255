// Vertices within a geodesic distance along mesh edges (Dijkstra), for the
// tmq-param steps that gather over a ball round a vertex: the curvature at the
// scale of the target edge length (curvature.h) and the cone pairs near
// enough to cancel (cone_cancel.h).
#pragma once
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "formats/connectivity.h"
#include "formats/mesh.h"

namespace tmq {

class EdgeBalls {
 public:
  // Vertex adjacency with edge lengths, in edge order (deterministic).
  EdgeBalls(const TriMesh& mesh, const Connectivity& conn) : adj_(mesh.num_vertices()), dist_(mesh.num_vertices(), -1.0) {
    for (int e = 0; e < conn.num_edges(); ++e) {
      const int h = conn.edge_halfedge[e];
      const int a = mesh.faces[face_of(h)][h % 3], b = mesh.faces[face_of(h)][(h % 3 + 1) % 3];
      const double len = norm(mesh.positions[b] - mesh.positions[a]);
      adj_[a].push_back({b, len});
      adj_[b].push_back({a, len});
    }
  }
  bool isolated(int v) const { return adj_[v].empty(); }
  // visit(u, d) for every vertex u within `radius` of `source` (source first,
  // then by increasing distance d; ties in a fixed order).
  template <class Visit>
  void visit(int source, double radius, Visit&& visit) {
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    heap.push({0.0, source});
    dist_[source] = 0;
    touched_.push_back(source);
    while (!heap.empty()) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist_[u]) continue;
      visit(u, d);
      for (auto [w, len] : adj_[u]) {
        const double nd = d + len;
        if (nd > radius) continue;
        if (dist_[w] < 0 || nd < dist_[w]) {
          if (dist_[w] < 0) touched_.push_back(w);
          dist_[w] = nd;
          heap.push({nd, w});
        }
      }
    }
    for (int u : touched_) dist_[u] = -1;
    touched_.clear();
  }

 private:
  std::vector<std::vector<std::pair<int, double>>> adj_;
  std::vector<double> dist_;
  std::vector<int> touched_;
};

}  // namespace tmq
