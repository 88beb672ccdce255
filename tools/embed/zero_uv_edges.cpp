#include "tools/embed/zero_uv_edges.h"

#include <algorithm>
#include <deque>
#include <map>

#include "formats/predicates.h"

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

int zero_uv_distance(const SeamlessMesh& M, int a, int b) {
  std::vector<ZeroEdgeStep> path;
  if (!zero_uv_path(M, a, b, &path)) return -1;
  return static_cast<int>(path.size());
}

std::vector<EdgeAlong> edges_along(const SeamlessMesh& M, int f0, int c0, Vec2 d) {
  std::vector<EdgeAlong> out{{f0, c0, Transition{}}};
  const Vec2 origin{0, 0};
  auto uv = [&](int f, int k) { return M.uv(3 * f + k % 3); };
  // d along the chart vector e: the same direction (exactly), not zero
  auto along = [&](Vec2 dd, Vec2 e) { return !(e == origin) && orient2d(origin, dd, e) == 0 && dot(dd, e) > 0; };
  const int limit = 4 * M.num_faces() + 8;
  // clockwise: into the face across the first edge (its second edge there is this first edge), or,
  // when the first edge has UV length 0, on round the vertex at its other end
  {
    int f = f0, c = c0, steps = 0;
    Transition T;
    for (; steps < limit; ++steps) {
      const int h = 3 * f + c;
      if (uv(f, c + 1) == uv(f, c)) {
        c = (c + 1) % 3;
      } else {
        const int g = M.conn.twin[h];
        if (g < 0) break;
        T = T.then(M.transition[h]);
        f = g / 3, c = (g % 3 + 1) % 3;
      }
      if (f == f0 && c == c0) break;  // round the whole point (no corner of positive angle)
      const Vec2 dd = T.apply_vector(d), e1 = uv(f, c + 1) - uv(f, c);
      if (along(dd, e1)) out.push_back({f, c, T});
      else if (!(e1 == origin)) break;  // a corner of positive angle: the run ends
    }
  }
  // counter-clockwise: while the corner's second edge runs along d or has UV length 0
  {
    int f = f0, c = c0, steps = 0;
    Transition T;
    for (; steps < limit; ++steps) {
      const Vec2 dd = T.apply_vector(d), e2 = uv(f, c + 2) - uv(f, c);
      if (e2 == origin) {
        c = (c + 2) % 3;
        continue;
      }
      if (!along(dd, e2)) break;
      const int hp = 3 * f + (c + 2) % 3;  // arrives at the vertex
      const int g = M.conn.twin[hp];
      if (g < 0) break;
      T = T.then(M.transition[hp]);
      f = g / 3, c = g % 3;
      if (f == f0 && c == c0) break;
      bool seen = false;
      for (const EdgeAlong& x : out) seen = seen || (x.face == f && x.corner == c);
      if (seen) break;
      out.push_back({f, c, T});
    }
  }
  return out;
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
