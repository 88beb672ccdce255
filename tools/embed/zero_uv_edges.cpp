#include "tools/embed/zero_uv_edges.h"

#include <algorithm>
#include <deque>
#include <map>

namespace tmq::embed {
namespace {

// Calls visit(step, other vertex) for every UV edge of length 0 leaving v (each
// once, in the face where its halfedge leaves v), counter-clockwise round v.
template <class Visit>
void for_zero_edges(const SeamlessMesh& M, int v, Visit visit) {
  const int h0 = M.conn.vertex_halfedge[v];
  for (int h = h0, steps = 0; h >= 0 && steps <= M.num_faces(); ++steps) {
    const int f = h / 3, c = h % 3, n = (c + 1) % 3;
    if (M.uv(h) == M.uv(3 * f + n)) visit(ZeroEdgeStep{f, c, n}, M.mesh.faces[f][n]);
    h = M.conn.twin[prev_halfedge(h)];
    if (h == h0) break;
  }
}

// Breadth-first search from a over the UV edges of length 0; stops at b (when b >= 0).
std::map<int, ZeroEdgeStep> search(const SeamlessMesh& M, int a, int b, std::vector<int>* order) {
  std::map<int, ZeroEdgeStep> reached{{a, ZeroEdgeStep{}}};
  std::deque<int> queue{a};
  if (order) order->push_back(a);
  while (!queue.empty() && !(b >= 0 && reached.count(b))) {
    const int x = queue.front();
    queue.pop_front();
    for_zero_edges(M, x, [&](const ZeroEdgeStep& s, int w) {
      if (reached.count(w)) return;
      reached[w] = s;
      queue.push_back(w);
      if (order) order->push_back(w);
    });
  }
  return reached;
}

}  // namespace

bool has_zero_uv_edge(const SeamlessMesh& M, int v) {
  bool any = false;
  for_zero_edges(M, v, [&](const ZeroEdgeStep&, int) { any = true; });
  // an edge arriving at v whose halfedge from v is missing (the boundary) cannot have
  // length 0: tmq-trace refuses boundary edges of UV length 0
  return any;
}

std::vector<int> zero_uv_cluster(const SeamlessMesh& M, int v) {
  std::vector<int> order;
  search(M, v, -1, &order);
  return order;
}

bool zero_uv_path(const SeamlessMesh& M, int a, int b, std::vector<ZeroEdgeStep>* path) {
  if (path) path->clear();
  if (a == b) return true;
  const std::map<int, ZeroEdgeStep> reached = search(M, a, b, nullptr);
  if (!reached.count(b)) return false;
  if (path) {
    for (int x = b; x != a;) {
      const ZeroEdgeStep& s = reached.at(x);
      path->push_back(s);
      x = M.mesh.faces[s.face][s.from_corner];
    }
    std::reverse(path->begin(), path->end());
  }
  return true;
}

int cluster_corner(const SeamlessMesh& M, int f, int v) {
  const int c = corner_of(M.mesh, f, v);
  if (c >= 0 || !has_zero_uv_edge(M, v)) return c;
  const std::vector<int> cluster = zero_uv_cluster(M, v);
  for (int w : cluster) {
    const int k = corner_of(M.mesh, f, w);
    if (k >= 0) return k;
  }
  return -1;
}

}  // namespace tmq::embed
