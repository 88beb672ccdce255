#include "tools/gen/quad_mesh.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "formats/errors.h"

namespace tmq {

namespace {

std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

std::string edge_name(int a, int b) { return std::to_string(a) + "-" + std::to_string(b); }

// Undirected edges of a polygon list, numbered by first appearance; the n-1
// (or 1) new vertices of each edge are allocated in that order.
class EdgeVertices {
 public:
  // Registers edge (a,b) if new; returns its id.
  int add(int a, int b) {
    auto key = edge_key(std::min(a, b), std::max(a, b));
    auto [it, inserted] = id_.emplace(key, static_cast<int>(ends_.size()));
    if (inserted) ends_.push_back({std::min(a, b), std::max(a, b)});
    return it->second;
  }
  int find(int a, int b) const {
    auto it = id_.find(edge_key(std::min(a, b), std::max(a, b)));
    return it == id_.end() ? -1 : it->second;
  }

  // Splits every edge into n: appends its n-1 interior vertices (in edge
  // order, i/n from its smaller end, i = 1..n-1) to `positions`, which holds
  // the edges' end points.
  void split(std::vector<Vec3>& positions, int n) {
    n_ = n;
    first_ = static_cast<int>(positions.size());
    for (const auto& e : ends_)
      for (int i = 1; i < n; ++i)
        positions.push_back(lerp(positions[e[0]], positions[e[1]], static_cast<double>(i) / n));
  }
  // After split(): the vertex i steps (0..n) from a towards b on edge (a,b).
  int point(int a, int b, int i) const {
    if (i == 0) return a;
    if (i == n_) return b;
    const int s = a < b ? i : n_ - i;
    return first_ + find(a, b) * (n_ - 1) + (s - 1);
  }
  // Throws AlgorithmError for a feature edge that is not one of the edges.
  void check_features(const std::vector<std::array<int, 2>>& feature_edges) const {
    for (const auto& fe : feature_edges)
      if (find(fe[0], fe[1]) < 0)
        throw AlgorithmError("feature edge " + edge_name(fe[0], fe[1]) + " is not a mesh edge");
  }

 private:
  std::unordered_map<std::uint64_t, int> id_;
  std::vector<std::array<int, 2>> ends_;  // (min, max)
  int n_ = 1, first_ = 0;
};

}  // namespace

int QuadTopology::euler_characteristic() const {
  return num_used_vertices - num_edges() + static_cast<int>(twin.size() / 4);
}

QuadTopology build_quad_topology(const QuadMesh& mesh) {
  const int nq = mesh.num_quads();
  const int nv = mesh.num_vertices();
  QuadTopology t;
  t.twin.assign(4 * nq, -1);
  t.edge_of.assign(4 * nq, -1);
  t.valence.assign(nv, 0);
  t.on_boundary.assign(nv, 0);
  std::unordered_map<std::uint64_t, int> directed;  // (from,to) -> halfedge
  directed.reserve(4 * static_cast<size_t>(nq));
  for (int q = 0; q < nq; ++q) {
    const auto& c = mesh.quads[q];
    for (int k = 0; k < 4; ++k) {
      if (c[k] < 0 || c[k] >= nv)
        throw AlgorithmError("quad " + std::to_string(q) + ": vertex index " +
                             std::to_string(c[k]) + " out of range");
      for (int l = k + 1; l < 4; ++l)
        if (c[k] == c[l])
          throw AlgorithmError("quad " + std::to_string(q) + " repeats vertex " +
                               std::to_string(c[k]));
      const int a = c[k], b = c[(k + 1) % 4];
      if (!directed.emplace(edge_key(a, b), 4 * q + k).second)
        throw AlgorithmError("edge " + edge_name(a, b) +
                             " is used twice in the same direction (quad " + std::to_string(q) +
                             "): inconsistent orientation or non-manifold edge");
      ++t.valence[a];
    }
  }
  for (int h = 0; h < 4 * nq; ++h) {
    const int q = h / 4, k = h % 4;
    const int a = mesh.quads[q][k], b = mesh.quads[q][(k + 1) % 4];
    auto it = directed.find(edge_key(b, a));
    if (it != directed.end()) t.twin[h] = it->second;
    if (t.edge_of[h] < 0) {
      t.edge_of[h] = static_cast<int>(t.edge_halfedge.size());
      if (t.twin[h] >= 0) t.edge_of[t.twin[h]] = t.edge_of[h];
      t.edge_halfedge.push_back(h);
    }
    if (t.twin[h] < 0) {
      ++t.num_boundary_edges;
      t.on_boundary[a] = t.on_boundary[b] = 1;
    }
  }
  // One fan per vertex: rotating h -> twin[prev(h)] from the outgoing boundary
  // halfedge (or any outgoing halfedge) must visit every corner of the vertex.
  std::vector<int> start(nv, -1);
  for (int h = 0; h < 4 * nq; ++h) {
    const int v = mesh.quads[h / 4][h % 4];
    if (start[v] < 0 || t.twin[h] < 0) start[v] = h;
  }
  auto prev = [](int h) { return h - h % 4 + (h % 4 + 3) % 4; };
  for (int v = 0; v < nv; ++v) {
    if (start[v] < 0) continue;
    ++t.num_used_vertices;
    int count = 0, h = start[v];
    do {
      ++count;
      h = t.twin[prev(h)];
    } while (h >= 0 && h != start[v] && count <= t.valence[v]);
    if (count != t.valence[v])
      throw AlgorithmError("vertex " + std::to_string(v) + " is non-manifold: its " +
                           std::to_string(t.valence[v]) + " quads form more than one fan");
  }
  // Boundary loops: each boundary vertex has exactly one outgoing boundary
  // halfedge (one fan), so following them partitions the boundary into loops.
  std::vector<char> seen(4 * nq, 0);
  for (int h = 0; h < 4 * nq; ++h) {
    if (t.twin[h] >= 0 || seen[h]) continue;
    ++t.num_boundary_loops;
    int g = h;
    while (!seen[g]) {
      seen[g] = 1;
      const int to = mesh.quads[g / 4][(g % 4 + 1) % 4];
      g = start[to];  // the outgoing boundary halfedge of `to`
    }
  }
  return t;
}

ValenceHistogram valence_histogram(const QuadTopology& topo) {
  ValenceHistogram h;
  for (size_t v = 0; v < topo.valence.size(); ++v) {
    const int k = topo.valence[v];
    if (k == 0) continue;
    if (topo.on_boundary[v]) {
      h.index_sum += 2 - k;
      if (k != 2) ++h.boundary_corners[k];
    } else {
      h.index_sum += 4 - k;
      if (k != 4) ++h.interior_cones[k];
    }
  }
  return h;
}

QuadMesh subdivide_quads(const QuadMesh& mesh, int n) {
  if (n < 1) throw AlgorithmError("subdivide_quads: n must be >= 1, got " + std::to_string(n));
  if (n == 1) return mesh;
  QuadMesh out;
  out.positions = mesh.positions;
  EdgeVertices edges;
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k) edges.add(q[k], q[(k + 1) % 4]);
  edges.split(out.positions, n);
  std::vector<int> grid((n + 1) * (n + 1));
  for (const auto& q : mesh.quads) {
    const int base = out.num_vertices();
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i) {
        const double s = static_cast<double>(i) / n, t = static_cast<double>(j) / n;
        out.positions.push_back(lerp(lerp(mesh.positions[q[0]], mesh.positions[q[1]], s),
                                     lerp(mesh.positions[q[3]], mesh.positions[q[2]], s), t));
      }
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        int v;
        if (j == 0) v = edges.point(q[0], q[1], i);
        else if (j == n) v = edges.point(q[3], q[2], i);
        else if (i == 0) v = edges.point(q[0], q[3], j);
        else if (i == n) v = edges.point(q[1], q[2], j);
        else v = base + (j - 1) * (n - 1) + (i - 1);
        grid[j * (n + 1) + i] = v;
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        out.quads.push_back({grid[j * (n + 1) + i], grid[j * (n + 1) + i + 1],
                             grid[(j + 1) * (n + 1) + i + 1], grid[(j + 1) * (n + 1) + i]});
  }
  edges.check_features(mesh.feature_edges);
  for (const auto& fe : mesh.feature_edges)
    for (int i = 0; i < n; ++i)
      out.feature_edges.push_back({edges.point(fe[0], fe[1], i), edges.point(fe[0], fe[1], i + 1)});
  return out;
}

QuadMesh catmull_clark_split(const PolyMesh& mesh) {
  QuadMesh out;
  out.positions = mesh.positions;
  EdgeVertices edges;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& p = mesh.faces[f];
    if (p.size() < 3)
      throw AlgorithmError("catmull_clark_split: face " + std::to_string(f) + " has " +
                           std::to_string(p.size()) + " vertices");
    for (size_t k = 0; k < p.size(); ++k) edges.add(p[k], p[(k + 1) % p.size()]);
  }
  edges.split(out.positions, 2);  // the edge midpoints
  const int first_face_vertex = static_cast<int>(out.positions.size());
  for (const auto& p : mesh.faces) {
    Vec3 c{};
    for (int v : p) c = c + mesh.positions[v];
    out.positions.push_back((1.0 / static_cast<double>(p.size())) * c);
  }
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& p = mesh.faces[f];
    const size_t k = p.size();
    for (size_t i = 0; i < k; ++i) {
      const int next_mid = edges.point(p[i], p[(i + 1) % k], 1);
      const int prev_mid = edges.point(p[(i + k - 1) % k], p[i], 1);
      out.quads.push_back({p[i], next_mid, first_face_vertex + static_cast<int>(f), prev_mid});
    }
  }
  edges.check_features(mesh.feature_edges);
  for (const auto& fe : mesh.feature_edges) {
    const int mid = edges.point(fe[0], fe[1], 1);
    out.feature_edges.push_back({fe[0], mid});
    out.feature_edges.push_back({mid, fe[1]});
  }
  return out;
}

PolyMesh subdivide_triangles(const PolyMesh& mesh, int f) {
  if (f < 1) throw AlgorithmError("subdivide_triangles: f must be >= 1, got " + std::to_string(f));
  for (size_t i = 0; i < mesh.faces.size(); ++i)
    if (mesh.faces[i].size() != 3)
      throw AlgorithmError("subdivide_triangles: face " + std::to_string(i) + " is not a triangle");
  if (f == 1) return mesh;
  PolyMesh out;
  out.positions = mesh.positions;
  EdgeVertices edges;
  for (const auto& t : mesh.faces)
    for (int k = 0; k < 3; ++k) edges.add(t[k], t[(k + 1) % 3]);
  edges.check_features(mesh.feature_edges);
  edges.split(out.positions, f);
  // Lattice point (i, j), i + j <= f: a + i/f (b - a) + j/f (c - a).
  std::vector<int> grid((f + 1) * (f + 1), -1);
  for (const auto& t : mesh.faces) {
    const Vec3 A = mesh.positions[t[0]], B = mesh.positions[t[1]], C = mesh.positions[t[2]];
    for (int j = 0; j <= f; ++j)
      for (int i = 0; i + j <= f; ++i) {
        int v;
        if (j == 0) v = edges.point(t[0], t[1], i);
        else if (i == 0) v = edges.point(t[0], t[2], j);
        else if (i + j == f) v = edges.point(t[1], t[2], j);
        else {
          v = static_cast<int>(out.positions.size());
          const double s = static_cast<double>(i) / f, r = static_cast<double>(j) / f;
          out.positions.push_back(A + s * (B - A) + r * (C - A));
        }
        grid[j * (f + 1) + i] = v;
      }
    for (int j = 0; j < f; ++j)
      for (int i = 0; i + j < f; ++i) {
        out.faces.push_back({grid[j * (f + 1) + i], grid[j * (f + 1) + i + 1],
                             grid[(j + 1) * (f + 1) + i]});
        if (i + j < f - 1)
          out.faces.push_back({grid[j * (f + 1) + i + 1], grid[(j + 1) * (f + 1) + i + 1],
                               grid[(j + 1) * (f + 1) + i]});
      }
  }
  for (const auto& fe : mesh.feature_edges)
    for (int i = 0; i < f; ++i)
      out.feature_edges.push_back({edges.point(fe[0], fe[1], i), edges.point(fe[0], fe[1], i + 1)});
  return out;
}

void project_to_sphere(std::vector<Vec3>& positions, double radius) {
  for (Vec3& p : positions) {
    const double len = norm(p);
    if (len > 0) p = (radius / len) * p;
  }
}

}  // namespace tmq
