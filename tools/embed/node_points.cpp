#include "tools/embed/node_points.h"

#include <array>
#include <cmath>
#include <initializer_list>
#include <set>

namespace tmq::embed {

std::vector<char> beyond_free_side(double W, double H, const std::vector<Vec2>& x) {
  const double e = 1e-9 * (1 + W + H);  // the roundings of the transitions into the chart
  std::array<bool, 4> held{};            // per side (0: v = 0, 1: u = W, 2: v = H, 3: u = 0)
  std::vector<std::array<bool, 4>> beyond;
  for (const Vec2& p : x) {
    beyond.push_back({p.v < -e, p.u > W + e, p.v > H + e, p.u < -e});
    const auto& b = beyond.back();
    if (b[0] || b[1] || b[2] || b[3]) continue;
    const std::array<bool, 4> on{std::fabs(p.v) <= e, std::fabs(p.u - W) <= e, std::fabs(p.v - H) <= e, std::fabs(p.u) <= e};
    for (int k = 0; k < 4; ++k) held[k] = held[k] || on[k];
  }
  std::vector<char> out(x.size(), 0);
  for (size_t c = 0; c < x.size(); ++c)
    for (int k = 0; k < 4; ++k)
      if (beyond[c][k] && !held[k]) out[c] = 1;
  return out;
}

bool is_steep(Vec2 dir, Vec2 d) {
  constexpr double kSteep = 0.2679491924311227;  // tan 15 degrees
  if (dir.u == 0 && dir.v == 0) return false;
  return !(dot(dir, d) > 0 && std::abs(cross(dir, d)) <= kSteep * dot(dir, d));
}

long chosen_candidate(const NodePassage& p, const std::map<int, GridKey>& choice) {
  if (p.node < 0) return 0;
  const auto it = choice.find(p.node);
  if (it == choice.end()) return -1;
  for (size_t i = 0; i < p.keys.size(); ++i)
    if (p.keys[i] == it->second) return static_cast<long>(i);
  return -1;
}

NodeRank& NodeRank::operator+=(const NodeRank& o) {
  ok = ok && o.ok;
  degenerate += o.degenerate, off += o.off, steep += o.steep, excess += o.excess, length += o.length;
  return *this;
}

NodeRank& NodeRank::operator-=(const NodeRank& o) {
  ok = ok && o.ok;
  degenerate -= o.degenerate, off -= o.off, steep -= o.steep, excess -= o.excess, length -= o.length;
  return *this;
}

bool NodeRank::less(const NodeRank& o, double gain) const {
  if (degenerate != o.degenerate) return degenerate < o.degenerate;
  if (off != o.off) return off < o.off;
  if (steep != o.steep) return steep < o.steep;
  if (gain > 0 ? std::abs(excess - o.excess) > gain : excess != o.excess) return excess < o.excess;
  return length < o.length - gain;
}

bool NodeRank::better_than(const NodeRank& o, double gain) const {
  if (!ok) return false;
  if (!o.ok) return true;
  return less(o, gain);
}

long shorten_node_points(const std::vector<NodePath>& paths, std::map<int, GridKey>& choice, bool pairs) {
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
  // Candidates are ranked: first none of the node's pieces of length 0 (a move never makes one
  // elsewhere: both ends of a piece are checked, so their count only falls), then the fewest
  // pieces that leave their patch (NodePassage::off; it depends on the node's own point only), then
  // the shortest; a move by length alone must gain more than kGain. Each move improves the
  // node's rank and leaves the other nodes' counts as they were, so this ends.
  // the rank of the current points of the given nodes (for the pair moves): every piece at one
  // of their passages counted once
  auto rank_of = [&](std::initializer_list<int> nodes) {
    NodeRank r;
    std::set<std::pair<int, int>> pieces;  // (path, index of the passage the piece starts at; -1: the start)
    for (int node : nodes)
      for (const auto& [s, i] : at.at(node)) {
        const NodePath& P = paths[s];
        const NodePassage& p = P.passages[i];
        const long j = chosen_candidate(p, choice);
        std::optional<Vec2> a, b;
        if (j < 0 || !where(s, i - 1, &a) || !where(s, i + 1, &b) || !a) {
          r.ok = false;
          return r;
        }
        if (!p.off.empty()) r.off += p.off[j];
        if (i == 0 && is_steep(P.start_dir, p.dev[j] - P.start)) ++r.steep;
        if (b && i + 1 == static_cast<int>(P.passages.size()) && is_steep(P.end_dir, *b - p.dev[j])) ++r.steep;
        if (pieces.insert({s, i - 1}).second) {
          r.degenerate += p.dev[j] == *a;
          r.length += norm(p.dev[j] - *a);
        }
        if (b && pieces.insert({s, i}).second) {
          r.degenerate += *b == p.dev[j];
          r.length += norm(*b - p.dev[j]);
        }
      }
    return r;
  };
  long moves = 0;
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    bool moved = false;
    for (const auto& [node, occ] : at) {
      const std::vector<GridKey>& keys = paths[occ[0].first].passages[occ[0].second].keys;
      // per candidate: the length of the pieces at the node's passages (-1: not every passage
      // has it) and whether one of them has length 0
      std::vector<double> cost(keys.size(), -1);
      std::vector<char> degenerate(keys.size(), 0);
      std::vector<long> off(keys.size(), 0), steep(keys.size(), 0);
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
          if (p.dev[j] == *a || (b && *b == p.dev[j])) degenerate[c] = 1;
          if (!p.off.empty()) off[c] += p.off[j];
          const NodePath& P = paths[s];
          if (i == 0 && is_steep(P.start_dir, p.dev[j] - P.start)) ++steep[c];
          if (b && i + 1 == static_cast<int>(P.passages.size()) && is_steep(P.end_dir, *b - p.dev[j])) ++steep[c];
          total += norm(p.dev[j] - *a);
          if (b) total += norm(*b - p.dev[j]);
        }
        if (ok) cost[c] = total;
      }
      if (current < 0 || cost[current] < 0) continue;
      auto better = [&](size_t c, long than) {
        if (cost[c] < 0 || degenerate[c]) return false;
        if (degenerate[than]) return true;
        if (off[c] != off[than]) return off[c] < off[than];
        if (steep[c] != steep[than]) return steep[c] < steep[than];
        return cost[c] < cost[than] - (than == current ? kGain : 0);
      };
      long best = current;
      for (size_t c = 0; c < keys.size(); ++c)
        if (better(c, best)) best = static_cast<long>(c);
      if (best != current) {
        choice[node] = keys[best];
        moved = true;
        ++moves;
      }
    }
    // pairs of consecutive nodes along a separatrix moved together (two nodes on one side of a
    // strip of q = 0 between nodes on its other side: each alone is as long on either side)
    for (int s = 0; pairs && s < static_cast<int>(paths.size()); ++s) {
      const auto& ps = paths[s].passages;
      for (size_t i = 0; i + 1 < ps.size(); ++i) {
        const int n1 = ps[i].node, n2 = ps[i + 1].node;
        if (n1 < 0 || n2 < 0 || n1 == n2 || !at.count(n1) || !at.count(n2)) continue;
        const GridKey k1 = choice.at(n1), k2 = choice.at(n2);
        const NodeRank now = rank_of({n1, n2});
        if (!now.ok) continue;
        NodeRank best = now;
        GridKey b1 = k1, b2 = k2;
        for (const GridKey& c1 : ps[i].keys)
          for (const GridKey& c2 : ps[i + 1].keys) {
            if (c1 == k1 && c2 == k2) continue;
            choice[n1] = c1, choice[n2] = c2;
            const NodeRank r = rank_of({n1, n2});
            if (r.better_than(best, best.length == now.length ? kGain : 0)) best = r, b1 = c1, b2 = c2;
          }
        choice[n1] = b1, choice[n2] = b2;
        if (!(b1 == k1 && b2 == k2)) {
          moved = true;
          ++moves;
        }
      }
    }
    if (!moved) break;
  }
  return moves;
}

}  // namespace tmq::embed
