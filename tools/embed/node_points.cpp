#include "tools/embed/node_points.h"

namespace tmq::embed {

long chosen_candidate(const NodePassage& p, const std::map<int, GridKey>& choice) {
  if (p.node < 0) return 0;
  const auto it = choice.find(p.node);
  if (it == choice.end()) return -1;
  for (size_t i = 0; i < p.keys.size(); ++i)
    if (p.keys[i] == it->second) return static_cast<long>(i);
  return -1;
}

long shorten_node_points(const std::vector<NodePath>& paths, std::map<int, GridKey>& choice) {
  constexpr double kGain = 1e-9;  // a move shortens by more than this
  constexpr int kSweeps = 100;
  // per layout node with more than one candidate: its passages (path, passage)
  std::map<int, std::vector<std::pair<int, int>>> at;
  for (int s = 0; s < static_cast<int>(paths.size()); ++s)
    for (int i = 0; i < static_cast<int>(paths[s].passages.size()); ++i) {
      const NodePassage& p = paths[s].passages[i];
      if (p.node >= 0 && p.keys.size() > 1) at[p.node].push_back({s, i});
    }
  // where passage i of path s is now (i = -1: the start, i = size: the end); false when unknown
  auto where = [&](int s, int i, std::optional<Vec2>* out) {
    const NodePath& P = paths[s];
    if (i < 0) return *out = P.start, true;
    if (i >= static_cast<int>(P.passages.size())) return *out = P.end, true;
    const long k = chosen_candidate(P.passages[i], choice);
    if (k < 0) return false;
    *out = P.passages[i].dev[k];
    return true;
  };
  long moves = 0;
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    bool moved = false;
    for (const auto& [node, occ] : at) {
      const std::vector<GridKey>& keys = paths[occ[0].first].passages[occ[0].second].keys;
      // the length of the pieces at the node's passages, per candidate (-1: not every passage has it)
      std::vector<double> cost(keys.size(), -1);
      long current = -1;
      for (size_t c = 0; c < keys.size(); ++c) {
        if (keys[c] == choice.at(node)) current = static_cast<long>(c);
        double total = 0;
        bool ok = true;
        for (const auto& [s, i] : occ) {
          const NodePassage& p = paths[s].passages[i];
          long j = -1;
          for (size_t e = 0; e < p.keys.size(); ++e)
            if (p.keys[e] == keys[c]) j = static_cast<long>(e);
          std::optional<Vec2> a, b;
          if (j < 0 || !where(s, i - 1, &a) || !where(s, i + 1, &b) || !a) {
            ok = false;
            break;
          }
          total += norm(p.dev[j] - *a);
          if (b) total += norm(*b - p.dev[j]);
        }
        if (ok) cost[c] = total;
      }
      if (current < 0 || cost[current] < 0) continue;
      long best = current;
      for (size_t c = 0; c < keys.size(); ++c)
        if (cost[c] >= 0 && cost[c] < cost[best] - (best == current ? kGain : 0)) best = static_cast<long>(c);
      if (best != current) {
        choice[node] = keys[best];
        moved = true;
        ++moves;
      }
    }
    if (!moved) break;
  }
  return moves;
}

}  // namespace tmq::embed
