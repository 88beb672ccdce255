// Disjoint sets over the integers 0..n-1 (path halving). The root of a set is
// always its smallest element: callers rely on it to name a class after its
// smallest member (q_a<smallest arc>, a node group by its smallest node id).
#pragma once
#include <numeric>
#include <vector>

namespace tmq {

template <class Index = int>
struct UnionFind {
  std::vector<Index> parent;
  explicit UnionFind(Index n) : parent(static_cast<size_t>(n)) { std::iota(parent.begin(), parent.end(), Index(0)); }
  // The root (smallest element) of x's set.
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  // Merges the sets of a and b; the smaller root becomes the root.
  void unite(Index a, Index b) {
    a = find(a), b = find(b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
  }
};

}  // namespace tmq
