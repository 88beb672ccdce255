#include "tools/gen/quad_strips.h"

#include <algorithm>
#include <numeric>

#include "tools/gen/splitmix.h"

namespace tmq {

namespace {
int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}  // namespace

QuadStrips find_quad_strips(const QuadMesh& mesh, const QuadTopology& topo) {
  const int ne = topo.num_edges();
  std::vector<int> parent(ne);
  std::iota(parent.begin(), parent.end(), 0);
  auto unite = [&](int a, int b) {
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a == b) return;
    if (a < b) parent[b] = a;  // the root is the smallest edge id
    else parent[a] = b;
  };
  for (int q = 0; q < mesh.num_quads(); ++q) {
    unite(topo.edge_of[4 * q + 0], topo.edge_of[4 * q + 2]);
    unite(topo.edge_of[4 * q + 1], topo.edge_of[4 * q + 3]);
  }
  QuadStrips s;
  s.strip_of_edge.assign(ne, -1);
  std::vector<int> id_of_root(ne, -1);
  for (int e = 0; e < ne; ++e) {  // roots are smallest ids: ascending e numbers strips
    const int r = find_root(parent, e);
    if (id_of_root[r] < 0) id_of_root[r] = s.num_strips++;
    s.strip_of_edge[e] = id_of_root[r];
  }
  return s;
}

std::vector<double> strip_widths(int num_strips, WidthMode mode, std::uint64_t seed) {
  std::vector<double> w(num_strips, 1.0);
  if (mode == WidthMode::random) {
    SplitMix64 rng(seed);
    for (double& x : w) x = static_cast<double>(rng.range(32, 128)) / 64.0;
  }
  return w;
}

std::vector<int> zero_some_strips(const QuadMesh& mesh, const QuadTopology& topo,
                                  const QuadStrips& strips, int count, std::uint64_t seed,
                                  std::vector<double>& widths) {
  const int nq = mesh.num_quads(), ns = strips.num_strips;
  // per strip its quads; a quad whose two edge pairs are one strip is in it twice
  std::vector<std::vector<int>> quads_of(ns);
  std::vector<char> self_crossing(ns, 0);
  for (int q = 0; q < nq; ++q) {
    const int a = strips.strip_of_edge[topo.edge_of[4 * q + 0]];
    const int b = strips.strip_of_edge[topo.edge_of[4 * q + 1]];
    quads_of[a].push_back(q);
    if (b == a) self_crossing[a] = 1;
    else quads_of[b].push_back(q);
  }
  std::vector<int> order(ns);
  std::iota(order.begin(), order.end(), 0);
  SplitMix64 rng(seed ^ 0x5A5A5A5A5A5A5A5Aull);
  rng.shuffle(order);
  std::vector<char> covered(nq, 0);
  int num_covered = 0;
  std::vector<int> taken;
  for (int s : order) {
    if (static_cast<int>(taken.size()) >= count) break;
    if (self_crossing[s]) continue;
    bool ok = 2 * (num_covered + static_cast<int>(quads_of[s].size())) <= nq;
    for (int q : quads_of[s]) {
      if (covered[q]) ok = false;
      for (int k = 0; k < 4; ++k) {
        const int t = topo.twin[4 * q + k];
        if (t < 0 || covered[t / 4]) ok = false;  // boundary, or next to a taken strip
      }
    }
    if (!ok) continue;
    for (int q : quads_of[s]) covered[q] = 1;
    num_covered += static_cast<int>(quads_of[s].size());
    widths[s] = 0;
    taken.push_back(s);
  }
  std::sort(taken.begin(), taken.end());
  return taken;
}

}  // namespace tmq
