#include "formats/quantization_check.h"

#include <algorithm>
#include <deque>
#include <map>

#include "formats/union_find.h"

namespace tmq {

bool CollapsedPair::through_patch() const {
  return std::any_of(path.begin(), path.end(), [](const ZeroLink& l) { return l.arc < 0; });
}

namespace {

bool is_singular(const TNode& n) { return n.kind == NodeKind::cone || n.kind == NodeKind::corner; }

long side_q(const TMesh& t, const std::vector<HalfArc>& side) {
  long s = 0;
  for (const HalfArc& h : side) s += t.arcs[h.arc].q;
  return s;
}

// Nodes along side s of patch p with their quantized offset from the side's start.
std::vector<std::pair<long, int>> side_offsets(const TMesh& t, const TPatch& p, int s) {
  std::vector<std::pair<long, int>> out;
  long at = 0;
  for (const HalfArc& h : p.sides[s]) {
    if (out.empty()) out.push_back({0, half_arc_from(t, h)});
    at += t.arcs[h.arc].q;
    out.push_back({at, half_arc_to(t, h)});
  }
  return out;
}

// BFS over the zero links from a to b (they are known to be connected);
// arcs_only: use q = 0 arcs only (may then find no path).
std::vector<ZeroLink> find_path(const std::vector<std::vector<int>>& adj, const std::vector<ZeroLink>& links,
                                int a, int b, bool arcs_only) {
  std::map<int, int> via;  // node -> link index used to reach it (-1 for a)
  std::deque<int> queue{a};
  via[a] = -1;
  while (!queue.empty()) {
    int n = queue.front();
    queue.pop_front();
    if (n == b) break;
    for (int li : adj[n]) {
      const ZeroLink& l = links[li];
      if (arcs_only && l.arc < 0) continue;
      int m = l.from == n ? l.to : l.from;
      if (via.count(m)) continue;
      via[m] = li;
      queue.push_back(m);
    }
  }
  std::vector<ZeroLink> path;
  if (!via.count(b)) return path;
  for (int n = b; n != a;) {
    ZeroLink l = links[via[n]];
    int prev = l.from == n ? l.to : l.from;
    path.push_back({prev, n, l.arc, l.patch});
    n = prev;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

QuantizationReport check_quantization(const TMesh& t, size_t max_reports) {
  QuantizationReport r;
  const int N = static_cast<int>(t.nodes.size());
  for (size_t a = 0; a < t.arcs.size(); ++a) {
    if (t.arcs[a].q < 0) {
      if (r.unquantized_arcs.size() < max_reports) r.unquantized_arcs.push_back(static_cast<int>(a));
      ++r.n_unquantized;
    } else if (t.arcs[a].q == 0) {
      ++r.n_zero_arcs;
    }
  }
  r.quantized = !t.arcs.empty() && r.n_unquantized == 0;
  for (const TNode& n : t.nodes) r.n_singular += is_singular(n);
  if (!r.quantized) return r;

  // Consistency.
  std::vector<std::array<bool, 2>> pair_ok(t.patches.size());
  for (size_t p = 0; p < t.patches.size(); ++p) {
    const TPatch& P = t.patches[p];
    for (int k = 0; k < 2; ++k) {
      long a = side_q(t, P.sides[k]), b = side_q(t, P.sides[k + 2]);
      pair_ok[p][k] = a == b;
      if (a != b) {
        if (r.inconsistent.size() < max_reports) r.inconsistent.push_back({static_cast<int>(p), k, a, b});
        ++r.n_inconsistent;
      }
    }
  }

  // Validity: identify coinciding nodes.
  std::vector<ZeroLink> links;
  for (size_t a = 0; a < t.arcs.size(); ++a)
    if (t.arcs[a].q == 0) links.push_back({t.arcs[a].from, t.arcs[a].to, static_cast<int>(a), -1});
  for (size_t p = 0; p < t.patches.size(); ++p) {
    const TPatch& P = t.patches[p];
    bool collapsed = false;
    for (int k = 0; k < 2; ++k) {
      // Extent k (0: width, sides 0/2; 1: height, sides 1/3) is zero: the two
      // sides of the other pair (k+1, k+3) fall onto each other.
      if (!pair_ok[p][k] || side_q(t, P.sides[k]) != 0) continue;
      const int s1 = k + 1, s2 = (k + 3) % 4;
      if (!pair_ok[p][1 - k]) continue;
      collapsed = true;
      const long extent = side_q(t, P.sides[s1]);
      std::map<long, int> at_offset;
      for (auto [off, node] : side_offsets(t, P, s1)) at_offset.emplace(off, node);
      for (auto [off, node] : side_offsets(t, P, s2)) {
        auto it = at_offset.find(extent - off);
        if (it != at_offset.end() && it->second != node) links.push_back({it->second, node, -1, static_cast<int>(p)});
      }
    }
    r.n_collapsed_patches += collapsed;
  }
  UnionFind<int> uf(N);
  std::vector<std::vector<int>> adj(N);
  for (size_t i = 0; i < links.size(); ++i) {
    uf.unite(links[i].from, links[i].to);
    adj[links[i].from].push_back(static_cast<int>(i));
    adj[links[i].to].push_back(static_cast<int>(i));
  }
  std::map<int, std::vector<int>> singular_by_root;  // ordered by smallest node id (root)
  for (int n = 0; n < N; ++n)
    if (is_singular(t.nodes[n])) singular_by_root[uf.find(n)].push_back(n);
  std::vector<std::array<int, 3>> pairs;  // node_a, node_b, group size
  for (const auto& [root, nodes] : singular_by_root) {
    if (nodes.size() < 2) continue;
    ++r.n_collapsed_groups;
    r.n_collapsed_nodes += static_cast<long>(nodes.size());
    pairs.push_back({nodes[0], nodes[1], static_cast<int>(nodes.size())});
  }
  std::sort(pairs.begin(), pairs.end());
  for (size_t i = 0; i < pairs.size() && i < max_reports; ++i) {
    CollapsedPair c;
    c.node_a = pairs[i][0];
    c.node_b = pairs[i][1];
    c.group_size = pairs[i][2];
    // Prefer a chain of zero arcs (the paper's zero-length arc path).
    c.path = find_path(adj, links, c.node_a, c.node_b, true);
    if (c.path.empty()) c.path = find_path(adj, links, c.node_a, c.node_b, false);
    r.collapsed.push_back(std::move(c));
  }
  return r;
}

std::vector<std::string> describe_defects(const TMesh& t, const QuantizationReport& r) {
  std::vector<std::string> out;
  auto more = [&](long total, size_t listed, const char* what) {
    if (total > static_cast<long>(listed))
      out.push_back("... and " + std::to_string(total - static_cast<long>(listed)) + " more " + what);
  };
  if (!r.quantized) {
    if (t.arcs.empty()) {
      out.push_back("the T-mesh has no arcs");
    } else {
      std::string s = std::to_string(r.n_unquantized) + " arc(s) without quantization (q = -), e.g. arc";
      for (int a : r.unquantized_arcs) s += " " + std::to_string(a);
      out.push_back(s);
    }
    return out;
  }
  for (const InconsistentSides& c : r.inconsistent)
    out.push_back("patch " + std::to_string(c.patch) + ": opposite sides " + std::to_string(c.pair) + " and " +
                  std::to_string(c.pair + 2) + " have q-sums " + std::to_string(c.q_first) + " and " +
                  std::to_string(c.q_second) + " (inconsistent)");
  more(r.n_inconsistent, r.inconsistent.size(), "inconsistent side pairs");
  for (const CollapsedPair& c : r.collapsed) {
    const TNode& a = t.nodes[c.node_a];
    const TNode& b = t.nodes[c.node_b];
    std::string s = std::string(to_string(a.kind)) + " node " + std::to_string(c.node_a) + " and " +
                    to_string(b.kind) + " node " + std::to_string(c.node_b) + " coincide (invalid" +
                    (c.group_size > 2 ? ", with " + std::to_string(c.group_size - 2) + " more singular node(s)" : "") +
                    "): node " + std::to_string(c.node_a);
    for (const ZeroLink& l : c.path) {
      if (l.arc >= 0)
        s += " -arc " + std::to_string(l.arc) + " (q=0)-> node " + std::to_string(l.to);
      else
        s += " ~patch " + std::to_string(l.patch) + " (collapsed)~ node " + std::to_string(l.to);
    }
    out.push_back(s);
  }
  more(r.n_collapsed_groups, r.collapsed.size(), "groups of coinciding singular nodes");
  return out;
}

}  // namespace tmq
