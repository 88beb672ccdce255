#include "tools/gen/quad_strips.h"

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

}  // namespace tmq
