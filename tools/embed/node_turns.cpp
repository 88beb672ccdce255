#include "tools/embed/node_turns.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>

namespace tmq::embed {
namespace {

constexpr double kGain = 1e-9;  // a rank better by less than this is no better
constexpr int kSweeps = 100;

// The turn at b from a -> b to b -> c beyond `sharp` degrees (0 where a piece has length 0).
double turn_excess(Vec2 a, Vec2 b, Vec2 c, double sharp) {
  const Vec2 x = b - a, y = c - b;
  if ((x.u == 0 && x.v == 0) || (y.u == 0 && y.v == 0)) return 0;
  const double deg = std::atan2(std::abs(cross(x, y)), dot(x, y)) * 180 / M_PI;
  return deg > sharp ? deg - sharp : 0;
}

TurnRank piece(Vec2 a, Vec2 b) {
  TurnRank c;
  c.degenerate = a == b;
  c.length = norm(b - a);
  return c;
}

// Where passage i of path P is under `choice` (i = -1: the start, i = size: the end, none when
// it ends on the boundary); false when its node has no point there.
bool where(const NodePath& P, int i, const std::map<int, GridKey>& choice, std::optional<Vec2>* out) {
  if (i < 0) return *out = P.start, true;
  if (i >= static_cast<int>(P.passages.size())) return *out = P.end, true;
  const long k = chosen_candidate(P.passages[i], choice);
  if (k < 0) return false;
  *out = P.passages[i].dev[k];
  return true;
}

// The terms of path P that involve passage k (its two pieces, its off count, the steep first /
// last piece, the turns at k - 1, k and k + 1) under `choice`; ok false when a point is missing.
TurnRank window(const NodePath& P, int k, const std::map<int, GridKey>& choice, double sharp, bool* ok) {
  TurnRank c;
  const int n = static_cast<int>(P.passages.size());
  std::optional<Vec2> x[5];  // passages k - 2 .. k + 2
  for (int d = -2; d <= 2; ++d) {
    const int i = k + d;
    if (i < -1 || i > n) continue;
    if (!where(P, i, choice, &x[d + 2])) {
      *ok = false;
      return c;
    }
  }
  const long j = chosen_candidate(P.passages[k], choice);
  if (!P.passages[k].off.empty()) c.off += P.passages[k].off[j];
  if (k == 0 && is_steep(P.start_dir, *x[2] - P.start)) ++c.steep;
  if (k + 1 == n && P.end && is_steep(P.end_dir, *P.end - *x[2])) ++c.steep;
  c += piece(*x[1], *x[2]);
  if (x[3]) c += piece(*x[2], *x[3]);
  for (int m = 1; m <= 3; ++m) {  // the turns at passages k - 1, k, k + 1
    const int i = k + m - 2;
    if (i < 0 || i >= n || !x[m - 1] || !x[m] || !x[m + 1]) continue;
    c.excess += turn_excess(*x[m - 1], *x[m], *x[m + 1], sharp);
  }
  return c;
}

}  // namespace

namespace {

// One separatrix's share of turn_rank (the rank is the sum of the shares; ok is all of them).
TurnRank path_rank(const NodePath& P, const std::map<int, GridKey>& choice, double sharp) {
  TurnRank r;
  const int n = static_cast<int>(P.passages.size());
  std::vector<Vec2> x{P.start};
  for (int i = 0; i < n; ++i) {
    const long k = chosen_candidate(P.passages[i], choice);
    if (k < 0) {
      r.ok = false;
      return r;
    }
    x.push_back(P.passages[i].dev[k]);
    if (!P.passages[i].off.empty()) r.off += P.passages[i].off[k];
  }
  if (P.end) x.push_back(*P.end);
  if (n > 0 && is_steep(P.start_dir, x[1] - P.start)) ++r.steep;
  if (n > 0 && P.end && is_steep(P.end_dir, *P.end - x[n])) ++r.steep;
  for (size_t i = 1; i < x.size(); ++i) {
    r.degenerate += x[i] == x[i - 1];
    r.length += norm(x[i] - x[i - 1]);
    // the turn at passage i - 1 (x[i] is its point; the start and the end do not turn)
    if (i >= 1 && i <= static_cast<size_t>(n) && i + 1 < x.size())
      r.excess += turn_excess(x[i - 1], x[i], x[i + 1], sharp);
  }
  return r;
}

}  // namespace

TurnRank turn_rank(const std::vector<NodePath>& paths, const std::map<int, GridKey>& choice, double sharp) {
  TurnRank r;
  for (const NodePath& P : paths) {
    r += path_rank(P, choice, sharp);
    if (!r.ok) return r;
  }
  return r;
}

long straighten_node_points(const std::vector<NodePath>& paths, std::map<int, GridKey>& choice, double sharp) {
  // per layout node with more than one candidate: its passages (path, passage)
  std::map<int, std::vector<std::pair<int, int>>> at;
  for (int s = 0; s < static_cast<int>(paths.size()); ++s)
    for (int i = 0; i < static_cast<int>(paths[s].passages.size()); ++i) {
      const NodePassage& p = paths[s].passages[i];
      if (p.node >= 0 && p.keys.size() > 1 && choice.count(p.node)) at[p.node].push_back({s, i});
    }
  // per layout node: the separatrices passing it (a change of its point changes only their shares
  // of the rank, so a trial is ranked on them alone: linear, not quadratic, in the separatrices)
  std::map<int, std::vector<int>> paths_at;
  for (int s = 0; s < static_cast<int>(paths.size()); ++s)
    for (const NodePassage& p : paths[s].passages)
      if (p.node >= 0) {
        std::vector<int>& v = paths_at[p.node];
        if (v.empty() || v.back() != s) v.push_back(s);
      }
  const TurnRank kNone{true, std::numeric_limits<long>::max() / 4, 0, 0, 0, 0};
  long moved = 0;
  TurnRank now = turn_rank(paths, choice, sharp);
  for (int sweep = 0; sweep < kSweeps && now.ok; ++sweep) {
    bool any = false;
    for (int s = 0; s < static_cast<int>(paths.size()); ++s) {
      const NodePath& P = paths[s];
      const int n = static_cast<int>(P.passages.size());
      // per position (0: the start, 1 .. n: the passages, n + 1: the end when it has one): the
      // candidates (indices into the passage's), the node's own when it is fixed here
      std::map<int, int> times;
      for (const NodePassage& p : P.passages)
        if (p.node >= 0) ++times[p.node];
      const int m = n + 1 + (P.end ? 1 : 0);
      std::vector<std::vector<long>> cand(m);
      std::vector<std::vector<Vec2>> pos(m);
      std::vector<std::vector<TurnRank>> unary(m);
      cand[0] = {0}, pos[0] = {P.start}, unary[0] = {TurnRank{}};
      if (P.end) cand[m - 1] = {0}, pos[m - 1] = {*P.end}, unary[m - 1] = {TurnRank{}};
      bool free_any = false, ok = true;
      for (int i = 0; i < n && ok; ++i) {
        const NodePassage& p = P.passages[i];
        const long cur = chosen_candidate(p, choice);
        if (cur < 0) ok = false;
        const bool free = p.node >= 0 && at.count(p.node) && times[p.node] == 1;
        free_any = free_any || free;
        for (long c = 0; ok && c < static_cast<long>(p.dev.size()); ++c) {
          if (!free && c != cur) continue;
          TurnRank u;
          if (!p.off.empty()) u.off += p.off[c];
          if (i == 0 && is_steep(P.start_dir, p.dev[c] - P.start)) ++u.steep;
          if (i + 1 == n && P.end && is_steep(P.end_dir, *P.end - p.dev[c])) ++u.steep;
          if (free) {  // the other separatrices through the node, with their other points as they are
            const GridKey keep = choice.at(p.node);
            choice[p.node] = p.keys[c];
            bool here = true;
            for (const auto& [t, k] : at.at(p.node)) {
              if (t == s) continue;
              u += window(paths[t], k, choice, sharp, &here);
              if (!here) break;
            }
            choice[p.node] = keep;
            if (!here) continue;
          }
          cand[i + 1].push_back(c), pos[i + 1].push_back(p.dev[c]), unary[i + 1].push_back(u);
        }
        if (cand[i + 1].empty()) ok = false;
      }
      if (!ok || !free_any) continue;
      // dynamic programming over (candidate at j - 1, candidate at j)
      std::vector<std::vector<std::vector<TurnRank>>> best(m);
      std::vector<std::vector<std::vector<int>>> from(m);
      best[1].assign(cand[0].size(), std::vector<TurnRank>(cand[1].size(), kNone));
      from[1].assign(cand[0].size(), std::vector<int>(cand[1].size(), -1));
      for (size_t b = 0; b < cand[1].size(); ++b) {
        TurnRank c = unary[0][0];
        c += unary[1][b];
        c += piece(pos[0][0], pos[1][b]);
        best[1][0][b] = c;
      }
      for (int j = 1; j + 1 < m; ++j) {
        best[j + 1].assign(cand[j].size(), std::vector<TurnRank>(cand[j + 1].size(), kNone));
        from[j + 1].assign(cand[j].size(), std::vector<int>(cand[j + 1].size(), -1));
        for (size_t a = 0; a < cand[j - 1].size(); ++a)
          for (size_t b = 0; b < cand[j].size(); ++b) {
            if (best[j][a][b].degenerate >= kNone.degenerate) continue;
            for (size_t c = 0; c < cand[j + 1].size(); ++c) {
              TurnRank x = best[j][a][b];
              x += unary[j + 1][c];
              x += piece(pos[j][b], pos[j + 1][c]);
              // a turn at a passage (j <= n; the start, j = 0, does not turn)
              x.excess += turn_excess(pos[j - 1][a], pos[j][b], pos[j + 1][c], sharp);
              if (x.less(best[j + 1][b][c], 0)) best[j + 1][b][c] = x, from[j + 1][b][c] = static_cast<int>(a);
            }
          }
      }
      // the best last state, then back
      size_t ba = 0, bb = 0;
      for (size_t a = 0; a < best[m - 1].size(); ++a)
        for (size_t b = 0; b < best[m - 1][a].size(); ++b)
          if (best[m - 1][a][b].less(best[m - 1][ba][bb], 0)) ba = a, bb = b;
      if (best[m - 1][ba][bb].degenerate >= kNone.degenerate) continue;
      std::vector<size_t> pick(m, 0);
      pick[m - 1] = bb;
      if (m >= 2) pick[m - 2] = ba;
      for (int j = m - 1; j >= 2; --j) pick[j - 2] = static_cast<size_t>(from[j][pick[j - 1]][pick[j]]);
      // kept when the rank of all paths is better: the new points, and the separatrices they touch
      std::map<int, GridKey> change;
      for (int i = 0; i < n; ++i) {
        const NodePassage& p = P.passages[i];
        if (p.node >= 0 && choice.count(p.node)) change[p.node] = p.keys[cand[i + 1][pick[i + 1]]];
      }
      for (auto it = change.begin(); it != change.end();)
        it = it->second == choice.at(it->first) ? change.erase(it) : std::next(it);
      if (change.empty()) continue;
      std::vector<int> touched;
      for (const auto& [node, key] : change) {
        const std::vector<int>& v = paths_at.at(node);
        touched.insert(touched.end(), v.begin(), v.end());
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      TurnRank r = now;
      for (int t : touched) r -= path_rank(paths[t], choice, sharp);
      std::map<int, GridKey> undo;
      for (const auto& [node, key] : change) undo[node] = choice.at(node), choice[node] = key;
      for (int t : touched) r += path_rank(paths[t], choice, sharp);
      if (!r.better_than(now, kGain)) {
        for (const auto& [node, key] : undo) choice[node] = key;
        continue;
      }
      now = r;
      any = true;
      ++moved;
    }
    if (!any) break;
  }
  return moved;
}

}  // namespace tmq::embed
