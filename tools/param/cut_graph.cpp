#include "tools/param/cut_graph.h"

#include <deque>
#include <string>

#include "formats/errors.h"

namespace tmq {

std::vector<int> vertex_fan(const Connectivity& conn, int v) {
  std::vector<int> fan;
  const int start = conn.vertex_halfedge[v];
  if (start < 0) return fan;
  int h = start;
  do {
    fan.push_back(h);
    h = conn.twin[prev_halfedge(h)];
  } while (h >= 0 && h != start);
  return fan;
}

namespace {
int end_vertex(const TriMesh& m, int h) { return m.faces[face_of(h)][(h % 3 + 1) % 3]; }
}  // namespace

CutGraph compute_cut_graph(const TriMesh& mesh, const Connectivity& conn,
                           const std::vector<char>& is_cone) {
  const int nf = mesh.num_faces(), nv = mesh.num_vertices(), ne = conn.num_edges();
  CutGraph cg;
  cg.parent_halfedge.assign(nf, -1);
  std::vector<char> in_tree(ne, 0), seen(nf, 0);
  if (nf > 0) {
    std::deque<int> queue{0};
    seen[0] = 1;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      cg.face_order.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int t = conn.twin[3 * f + k];
        if (t < 0 || seen[face_of(t)]) continue;
        seen[face_of(t)] = 1;
        cg.parent_halfedge[face_of(t)] = t;
        in_tree[conn.edge_of[t]] = 1;
        queue.push_back(face_of(t));
      }
    }
  }
  if (static_cast<int>(cg.face_order.size()) != nf)
    throw AlgorithmError("cut graph: the mesh is not connected (internal error)", mesh.source);
  cg.edge_is_cut.assign(ne, 0);
  cg.cut_degree.assign(nv, 0);
  auto edge_ends = [&](int e) {
    const int h = conn.edge_halfedge[e];
    return std::pair<int, int>(mesh.faces[face_of(h)][h % 3], end_vertex(mesh, h));
  };
  for (int e = 0; e < ne; ++e) {
    if (in_tree[e] || conn.twin[conn.edge_halfedge[e]] < 0) continue;
    cg.edge_is_cut[e] = 1;
    auto [a, b] = edge_ends(e);
    ++cg.cut_degree[a];
    ++cg.cut_degree[b];
  }
  // Prune dangling branches.
  auto prunable = [&](int v) {
    return cg.cut_degree[v] == 1 && !is_cone[v] && !conn.vertex_on_boundary[v];
  };
  std::deque<int> queue;
  for (int v = 0; v < nv; ++v)
    if (prunable(v)) queue.push_back(v);
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    if (!prunable(v)) continue;
    for (int h : vertex_fan(conn, v)) {
      const int e = conn.edge_of[h];
      if (!cg.edge_is_cut[e]) continue;
      cg.edge_is_cut[e] = 0;
      --cg.cut_degree[v];
      const int w = end_vertex(mesh, h);
      --cg.cut_degree[w];
      if (prunable(w)) queue.push_back(w);
      break;
    }
  }
  for (int e = 0; e < ne; ++e) cg.num_cut_edges += cg.edge_is_cut[e];
  // Chains.
  cg.edge_chain.assign(ne, -1);
  cg.edge_chain_halfedge.assign(ne, -1);
  std::vector<char> node(nv, 0);
  for (int v = 0; v < nv; ++v)
    node[v] = cg.cut_degree[v] > 0 &&
              (cg.cut_degree[v] != 2 || is_cone[v] || conn.vertex_on_boundary[v]);
  auto walk_from = [&](int v) {
    for (int h0 : vertex_fan(conn, v)) {
      if (!cg.edge_is_cut[conn.edge_of[h0]] || cg.edge_chain[conn.edge_of[h0]] >= 0) continue;
      CutChain chain;
      const int id = static_cast<int>(cg.chains.size());
      int h = h0;
      while (true) {
        const int e = conn.edge_of[h];
        cg.edge_chain[e] = id;
        cg.edge_chain_halfedge[e] = h;
        chain.halfedges.push_back(h);
        const int w = end_vertex(mesh, h);
        if (node[w]) break;
        int next = -1;
        for (int g : vertex_fan(conn, w))
          if (cg.edge_is_cut[conn.edge_of[g]] && conn.edge_of[g] != e) next = g;
        if (next < 0 || cg.edge_chain[conn.edge_of[next]] >= 0) break;
        h = next;
      }
      cg.chains.push_back(std::move(chain));
    }
  };
  for (int v = 0; v < nv; ++v)
    if (node[v]) walk_from(v);
  // Closed chains without any node (cannot happen for a disk cut, but stay safe).
  for (int v = 0; v < nv; ++v)
    if (cg.cut_degree[v] > 0) {
      bool unassigned = false;
      for (int h : vertex_fan(conn, v))
        if (cg.edge_is_cut[conn.edge_of[h]] && cg.edge_chain[conn.edge_of[h]] < 0) unassigned = true;
      if (unassigned) {
        node[v] = 1;
        walk_from(v);
      }
    }
  return cg;
}

Wedges compute_wedges(const TriMesh& mesh, const Connectivity& conn, const CutGraph& cut) {
  const int nv = mesh.num_vertices();
  Wedges w;
  w.corner_wedge.assign(3 * mesh.num_faces(), -1);
  for (int v = 0; v < nv; ++v) {
    const std::vector<int> fan = vertex_fan(conn, v);
    const int m = static_cast<int>(fan.size());
    if (m == 0) continue;
    int first = 0;
    if (!conn.vertex_on_boundary[v]) {
      for (int i = 0; i < m; ++i)
        if (cut.edge_is_cut[conn.edge_of[fan[i]]]) {
          first = i;
          break;
        }
    }
    for (int j = 0; j < m; ++j) {
      const int h = fan[(first + j) % m];
      if (j == 0 || cut.edge_is_cut[conn.edge_of[h]]) {
        w.wedge_vertex.push_back(v);
        w.wedge_corner.push_back(h);
      }
      w.corner_wedge[h] = w.count() - 1;
    }
  }
  return w;
}

void check_cut_mesh_is_disk(const TriMesh& mesh, const Connectivity& conn, const CutGraph& cut,
                            const Wedges& wedges) {
  const long chi = static_cast<long>(wedges.count()) - (conn.num_edges() + cut.num_cut_edges) +
                   mesh.num_faces();
  if (chi != 1)
    throw AlgorithmError("cut graph: the cut mesh has Euler characteristic " +
                             std::to_string(chi) + ", not 1: it is not a disk (internal error)",
                         mesh.source);
}

}  // namespace tmq
