#include "tools/gen/fold_inject.h"

#include <algorithm>
#include <string>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "tools/gen/splitmix.h"

namespace tmq {

std::vector<ConeFold> inject_cone_folds(TriMesh& m, int count, std::uint64_t seed) {
  std::vector<ConeFold> done;
  if (count <= 0) return done;
  const SeamlessMesh S = make_seamless_mesh(m);
  std::vector<std::vector<int>> vf(m.num_vertices());
  for (int f = 0; f < m.num_faces(); ++f)
    for (int v : m.faces[f]) vf[v].push_back(f);
  std::vector<char> on_feature(m.num_vertices(), 0);
  for (const auto& e : m.feature_edges) on_feature[e[0]] = on_feature[e[1]] = 1;
  std::vector<int> cones;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (S.vertex_kind[v] == VertexKind::cone) cones.push_back(v);
  SplitMix64 rng(seed);
  rng.shuffle(cones);
  std::vector<char> taken(m.num_vertices(), 0);
  auto ring = [&](int v) {
    std::vector<int> r;
    for (int f : vf[v])
      for (int w : m.faces[f]) r.push_back(w);
    return r;
  };
  for (int c : cones) {
    if (static_cast<int>(done.size()) == count) break;
    std::vector<int> nbrs;
    for (int w : ring(c))
      if (w != c) nbrs.push_back(w);
    std::sort(nbrs.begin(), nbrs.end());
    nbrs.erase(std::unique(nbrs.begin(), nbrs.end()), nbrs.end());
    bool ring_free = true;
    for (int w : ring(c)) ring_free = ring_free && !taken[w];
    if (!ring_free) continue;
    ConeFold fold{c, {}};
    for (int v : nbrs) {
      if (S.vertex_kind[v] != VertexKind::regular || S.conn.vertex_on_boundary[v] || on_feature[v]) continue;
      bool one_uv = true;
      const Vec2 uv = m.uvs[3 * vf[v][0] + corner_of(m, vf[v][0], v)];
      for (int f : vf[v]) one_uv = one_uv && m.uvs[3 * f + corner_of(m, f, v)] == uv;
      if (!one_uv) continue;
      int f_shared = -1;
      for (int f : vf[v])
        if (std::count(m.faces[f].begin(), m.faces[f].end(), c)) f_shared = f;
      const Vec2 uc = m.uvs[3 * f_shared + corner_of(m, f_shared, c)];
      const Vec2 pushed = uc + Vec2{0.6 * (uc.u - uv.u), 0.6 * (uc.v - uv.v)};
      for (int f : vf[v]) m.uvs[3 * f + corner_of(m, f, v)] = pushed;
      fold.vertices.push_back(v);
    }
    if (fold.vertices.empty()) continue;
    for (int w : ring(c))
      for (int x : ring(w)) taken[x] = 1;
    done.push_back(std::move(fold));
  }
  if (static_cast<int>(done.size()) < count)
    throw UsageError("--fold-cones " + std::to_string(count) + ": only " + std::to_string(done.size()) +
                     " cones (two rings apart) have a regular neighbour off the seams to fold over them");
  return done;
}

}  // namespace tmq
