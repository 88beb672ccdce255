#include "tools/metrics/quad_base_complex.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "formats/union_find.h"

namespace tmq {

namespace {

std::uint64_t key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

QuadBaseComplex quad_base_complex(const PolygonMesh& mesh, const std::vector<Vec3>& valence1_nodes) {
  QuadBaseComplex r;
  const int nf = static_cast<int>(mesh.faces.size());
  r.face_patch.assign(nf, -1);
  // Halfedge h = 4 * (quad index) + corner; quads holds the face ids.
  std::vector<int> quads;
  for (int f = 0; f < nf; ++f)
    if (mesh.faces[f].size() == 4) quads.push_back(f);
  r.quads = static_cast<long>(quads.size());
  const int nh = 4 * static_cast<int>(quads.size());
  auto from = [&](int h) { return mesh.faces[quads[h / 4]][h % 4]; };
  auto to = [&](int h) { return mesh.faces[quads[h / 4]][(h % 4 + 1) % 4]; };
  auto next = [](int h) { return (h / 4) * 4 + (h % 4 + 1) % 4; };
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(static_cast<size_t>(nh) * 2);
  for (int h = 0; h < nh; ++h) {
    if (from(h) == to(h)) {
      r.manifold = false;
      r.problem = "face " + std::to_string(quads[h / 4]) + " has a repeated vertex";
      return r;
    }
    if (!directed.emplace(key(from(h), to(h)), h).second) {
      r.manifold = false;
      r.problem = "edge " + std::to_string(from(h) + 1) + "-" + std::to_string(to(h) + 1) + " of face " +
                  std::to_string(quads[h / 4]) + " is used twice in the same direction (non-manifold or flipped)";
      return r;
    }
  }
  std::vector<int> twin(nh, -1);
  for (int h = 0; h < nh; ++h) {
    auto it = directed.find(key(to(h), from(h)));
    if (it != directed.end()) twin[h] = it->second;
  }
  // Quads per vertex and boundary vertices.
  const int nv = static_cast<int>(mesh.positions.size());
  std::vector<int> faces_at(nv, 0);
  std::vector<char> on_boundary(nv, 0);
  for (int h = 0; h < nh; ++h) {
    ++faces_at[from(h)];
    if (twin[h] < 0) on_boundary[from(h)] = on_boundary[to(h)] = 1;
  }
  // Fold blocks: c (2 quads) whose two quads share a vertex w with 3 quads, c at a node of valence 1.
  std::vector<int> fold_partner(nv, -1);  // c -> w and w -> c
  std::vector<char> fold_c(nv, 0);
  if (!valence1_nodes.empty()) {
    double size = 0;
    for (const Vec3& x : mesh.positions) size = std::max({size, std::abs(x.x), std::abs(x.y), std::abs(x.z)});
    const double tol = 1e-9 * std::max(size, 1.0);
    std::vector<std::vector<int>> quads_at(nv);
    for (int h = 0; h < nh; ++h) quads_at[from(h)].push_back(h / 4);
    for (int c = 0; c < nv; ++c) {
      if (on_boundary[c] || faces_at[c] != 2 || fold_partner[c] >= 0) continue;
      bool at_node = false;
      for (const Vec3& x : valence1_nodes)
        if (norm(mesh.positions[c] - x) <= tol) at_node = true;
      if (!at_node) continue;
      const auto& q0 = mesh.faces[quads[quads_at[c][0]]];
      const auto& q1 = mesh.faces[quads[quads_at[c][1]]];
      for (int w : q0)
        if (w != c && !on_boundary[w] && faces_at[w] == 3 && fold_partner[w] < 0 &&
            std::find(q1.begin(), q1.end(), w) != q1.end()) {
          fold_partner[c] = w, fold_partner[w] = c, fold_c[c] = 1;
          ++r.fold_blocks;
          break;
        }
    }
  }
  auto in_fold = [&](int v) { return fold_partner[v] >= 0; };
  auto irregular = [&](int v) {
    if (in_fold(v)) return false;
    return on_boundary[v] ? faces_at[v] != 2 : faces_at[v] != 4;
  };
  std::vector<char> sep(nh, 0);
  auto mark = [&](int h) {
    sep[h] = 1;
    if (twin[h] >= 0) sep[twin[h]] = 1;
  };
  for (int h = 0; h < nh; ++h)
    if (twin[h] < 0) sep[h] = 1;
  std::vector<char> counted(nv, 0);
  for (int h = 0; h < nh; ++h) {
    const int v = from(h);
    if (!counted[v] && irregular(v)) {
      counted[v] = 1;
      ++r.irregular_vertices;
    }
  }
  r.irregular_vertices += r.fold_blocks;
  // Walk every edge line leaving an irregular vertex. A walk is reversible, so
  // it ends at an irregular or boundary vertex; the step bound only guards
  // against inconsistent input.
  for (int h0 = 0; h0 < nh; ++h0) {
    const int v0 = from(h0);
    if (!irregular(v0) && !(fold_c[v0] && to(h0) != fold_partner[v0])) continue;
    int h = h0;
    for (int steps = 0; steps <= nh; ++steps) {
      if (sep[h] && steps > 0) break;  // joined an already traced line
      mark(h);
      const int w = to(h);
      if (irregular(w) || on_boundary[w] || in_fold(w)) break;
      const int t = twin[next(h)];
      if (t < 0) break;
      h = next(t);
    }
  }
  for (int h = 0; h < nh; ++h)
    if (sep[h] && (twin[h] < 0 || h < twin[h])) ++r.separatrix_edges;
  UnionFind<> uf(static_cast<int>(quads.size()));
  for (int h = 0; h < nh; ++h)
    if (!sep[h] && twin[h] >= 0) uf.unite(h / 4, twin[h] / 4);
  std::unordered_map<int, int> root_patch;
  for (int q = 0; q < static_cast<int>(quads.size()); ++q) {
    auto [it, fresh] = root_patch.emplace(uf.find(q), static_cast<int>(root_patch.size()));
    r.face_patch[quads[q]] = it->second;
  }
  r.patches = static_cast<long>(root_patch.size());
  return r;
}

}  // namespace tmq
