#include "tools/gen/sliver_caps.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "tools/gen/splitmix.h"

namespace tmq {

namespace {
Vec3 unit_normal(const TriMesh& m, int f) {
  const auto& F = m.faces[f];
  const Vec3 n = cross(m.positions[F[1]] - m.positions[F[0]], m.positions[F[2]] - m.positions[F[0]]);
  return (1.0 / norm(n)) * n;
}
}  // namespace

std::vector<SliverCap> inject_sliver_caps(TriMesh& mesh, int count, std::uint64_t seed) {
  std::vector<SliverCap> out;
  if (count <= 0) return out;
  const Connectivity conn = build_connectivity(mesh);
  const int nv = mesh.num_vertices();
  // the halfedge a -> b of every feature edge (the first side), in edge order
  std::vector<int> feature_halfedge(conn.num_edges(), -1);
  {
    std::vector<char> is_feature(conn.num_edges(), 0);
    std::vector<std::vector<std::pair<int, int>>> out_edges(nv);  // vertex -> (to, halfedge)
    for (int h = 0; h < 3 * mesh.num_faces(); ++h)
      out_edges[mesh.faces[face_of(h)][h % 3]].push_back({mesh.faces[face_of(h)][(h % 3 + 1) % 3], h});
    for (const auto& fe : mesh.feature_edges)
      for (const auto& [to, h] : out_edges[fe[0]])
        if (to == fe[1]) feature_halfedge[conn.edge_of[h]] = h;
  }
  std::vector<int> feature_degree(nv, 0);
  for (const auto& fe : mesh.feature_edges) ++feature_degree[fe[0]], ++feature_degree[fe[1]];
  std::vector<int> candidates;
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int h = feature_halfedge[e];
    if (h < 0 || conn.twin[h] < 0) continue;
    const int a = mesh.faces[face_of(h)][h % 3], b = mesh.faces[face_of(h)][(h % 3 + 1) % 3];
    if (feature_degree[a] != 2 || feature_degree[b] != 2) continue;  // inside a curve only
    if (dot(unit_normal(mesh, face_of(h)), unit_normal(mesh, face_of(conn.twin[h]))) < 0.5)
      candidates.push_back(e);
  }
  SplitMix64 rng(seed);
  for (size_t i = candidates.size(); i > 1; --i)
    std::swap(candidates[i - 1], candidates[rng.below(i)]);
  std::vector<char> used(mesh.num_faces(), 0);
  std::vector<int> chosen;
  for (int e : candidates) {
    if (static_cast<int>(chosen.size()) == count) break;
    const int h = feature_halfedge[e];
    if (used[face_of(h)] || used[face_of(conn.twin[h])]) continue;
    used[face_of(h)] = used[face_of(conn.twin[h])] = 1;
    chosen.push_back(e);
  }
  if (static_cast<int>(chosen.size()) < count)
    throw UsageError("--sliver-caps " + std::to_string(count) + ": only " +
                     std::to_string(chosen.size()) +
                     " sharp feature edges (inside a curve, no two in one face) can take a cap");
  std::sort(chosen.begin(), chosen.end());
  const bool uvs = mesh.has_uvs();
  for (int e : chosen) {
    const int h = feature_halfedge[e];
    const int f = face_of(h), k = h % 3;
    const auto F = mesh.faces[f];
    const int a = F[k], b = F[(k + 1) % 3], c = F[(k + 2) % 3];
    const Vec3 bis = unit_normal(mesh, f) + unit_normal(mesh, face_of(conn.twin[h]));
    const Vec3 pa = mesh.positions[a], pb = mesh.positions[b];
    const int m = mesh.num_vertices();
    mesh.positions.push_back(0.5 * (pa + pb) + (0.01 * norm(pb - pa) / norm(bis)) * bis);
    Vec2 ua{}, ub{}, uc{}, um{};
    if (uvs) {
      ua = mesh.uvs[3 * f + k], ub = mesh.uvs[3 * f + (k + 1) % 3], uc = mesh.uvs[3 * f + (k + 2) % 3];
      um = 0.5 * (ua + ub);
    }
    mesh.faces[f] = {a, m, c};
    mesh.faces.push_back({m, b, c});
    mesh.faces.push_back({a, b, m});
    if (uvs) {
      mesh.uvs[3 * f] = ua, mesh.uvs[3 * f + 1] = um, mesh.uvs[3 * f + 2] = uc;
      for (Vec2 p : {um, ub, uc, ua, ub, um}) mesh.uvs.push_back(p);
    }
    if (!mesh.face_line.empty()) mesh.face_line.push_back(0), mesh.face_line.push_back(0);
    for (size_t i = 0; i < mesh.feature_edges.size(); ++i) {
      auto& fe = mesh.feature_edges[i];
      if (!((fe[0] == a && fe[1] == b) || (fe[0] == b && fe[1] == a))) continue;
      const int from = fe[0], to = fe[1];
      fe = {from, m};
      mesh.feature_edges.push_back({m, to});
      if (!mesh.feature_line.empty()) mesh.feature_line.push_back(mesh.feature_line[i]);
      break;
    }
    out.push_back({a, b, m, mesh.num_faces() - 1});
  }
  return out;
}

}  // namespace tmq
