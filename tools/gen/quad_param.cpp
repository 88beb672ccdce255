#include "tools/gen/quad_param.h"

#include <algorithm>
#include <set>
#include <string>

#include "formats/errors.h"

namespace tmq {

std::vector<std::array<Vec2, 4>> layout_quad_charts(const QuadMesh& mesh,
                                                    const QuadTopology& topo,
                                                    const std::vector<double>& edge_length) {
  const int nq = mesh.num_quads();
  // The quad's own frame: (0,0), (w,0), (w,h), (0,h).
  auto local = [&](int q) {
    const double w = edge_length[topo.edge_of[4 * q + 0]];
    const double h = edge_length[topo.edge_of[4 * q + 1]];
    if (!(w >= 0) || !(h >= 0) || w != edge_length[topo.edge_of[4 * q + 2]] ||
        h != edge_length[topo.edge_of[4 * q + 3]])
      throw AlgorithmError("quad " + std::to_string(q) +
                           ": edge lengths are not those of a rectangle");
    return std::array<Vec2, 4>{Vec2{0, 0}, Vec2{w, 0}, Vec2{w, h}, Vec2{0, h}};
  };
  std::vector<std::array<Vec2, 4>> uv(nq);
  std::vector<char> placed(nq, 0);
  // Quarter turns of each placed quad's frame: halfedge k of quad q points in
  // direction (k + turn[q]) % 4 (0 +u, 1 +v, 2 -u, 3 -v). Taken from the
  // combinatorics, not from the edge vectors, so that a zero-length edge (a
  // strip of width 0) still gives its neighbour the right rotation.
  std::vector<int> turn(nq, 0);
  std::vector<int> queue;
  queue.reserve(nq);
  for (int root = 0; root < nq; ++root) {
    if (placed[root]) continue;
    uv[root] = local(root);
    placed[root] = 1;
    queue.assign(1, root);
    for (size_t head = 0; head < queue.size(); ++head) {
      const int q = queue[head];
      for (int k = 0; k < 4; ++k) {
        const int t = topo.twin[4 * q + k];
        if (t < 0 || placed[t / 4]) continue;
        const int p = t / 4, kp = t % 4;
        // Halfedge kp of p runs from corner kp to kp+1, i.e. from q's corner
        // k+1 to q's corner k.
        const std::array<Vec2, 4> L = local(p);
        const Vec2 target_from = uv[q][(k + 1) % 4], target_to = uv[q][k];
        const Vec2 d_local = L[(kp + 1) % 4] - L[kp];
        const Vec2 d_target = target_to - target_from;
        // halfedge kp of p runs opposite to halfedge k of q
        const int r = ((k + turn[q] + 2 - kp) % 4 + 4) % 4;
        if (!(rotate(d_local, r) == d_target))
          throw AlgorithmError("edge " + std::to_string(mesh.quads[q][k]) + "-" +
                               std::to_string(mesh.quads[q][(k + 1) % 4]) +
                               ": the two quads disagree on its length or axis");
        const Vec2 shift = target_from - rotate(L[kp], r);
        for (int i = 0; i < 4; ++i) uv[p][i] = rotate(L[i], r) + shift;
        turn[p] = r;
        placed[p] = 1;
        queue.push_back(p);
      }
    }
  }
  return uv;
}

TriMesh triangulate_quads(const QuadMesh& mesh, const std::vector<std::array<Vec2, 4>>& charts) {
  TriMesh t;
  t.positions = mesh.positions;
  t.faces.reserve(2 * mesh.quads.size());
  if (!charts.empty()) t.uvs.reserve(6 * mesh.quads.size());
  // Edges already present (quad edges, diagonals used so far): a quad whose
  // diagonal a-c is one of them (two quads sharing three vertices, around a
  // valence-2 vertex) is split along b-d instead, else the triangle mesh would
  // have an edge of four triangles.
  std::set<std::pair<int, int>> used;
  auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  for (const auto& c : mesh.quads)
    for (int k = 0; k < 4; ++k) used.insert(key(c[k], c[(k + 1) % 4]));
  for (size_t q = 0; q < mesh.quads.size(); ++q) {
    const auto& c = mesh.quads[q];
    const int s = used.count(key(c[0], c[2])) && !used.count(key(c[1], c[3])) ? 1 : 0;
    auto k = [&](int i) { return (i + s) % 4; };
    used.insert(key(c[k(0)], c[k(2)]));
    t.faces.push_back({c[k(0)], c[k(1)], c[k(2)]});
    t.faces.push_back({c[k(0)], c[k(2)], c[k(3)]});
    if (!charts.empty()) {
      const auto& u = charts[q];
      t.uvs.insert(t.uvs.end(), {u[k(0)], u[k(1)], u[k(2)], u[k(0)], u[k(2)], u[k(3)]});
    }
  }
  t.feature_edges = mesh.feature_edges;
  return t;
}

}  // namespace tmq
