#include "tools/metrics/layout_density.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <utility>

#include "formats/errors.h"

namespace tmq {

namespace {

// The patch sides an arc lies on: (patch, side), one or two of them.
using SideRef = std::pair<int, int>;

std::vector<std::vector<SideRef>> sides_of_arcs(const Layout& L) {
  std::vector<std::vector<SideRef>> out(L.arcs.size());
  for (size_t p = 0; p < L.patches.size(); ++p)
    for (int s = 0; s < 4; ++s)
      for (const LayoutHalfArc& h : L.patches[p].sides[s]) {
        if (h.arc < 0 || h.arc >= static_cast<int>(L.arcs.size()))
          throw AlgorithmError("layout: side " + std::to_string(s) + " of patch " + std::to_string(p) +
                               " names arc " + std::to_string(h.arc) + ", which does not exist");
        out[h.arc].push_back({static_cast<int>(p), s});
      }
  return out;
}

// The patch side across side s of patch p, or (-1, -1) on the boundary.
SideRef across(const Layout& L, const std::vector<std::vector<SideRef>>& owners, int p, int s) {
  const auto& side = L.patches[p].sides[s];
  if (side.empty()) return {-1, -1};
  for (const SideRef& r : owners[side.front().arc])
    if (r != SideRef{p, s}) return r;
  return {-1, -1};
}

}  // namespace

LayoutDensity measure_layout_density(const Layout& L, int long_bound) {
  if (long_bound < 1) throw UsageError("the long-separatrix bound must be at least 1 arc");
  LayoutDensity d;
  d.long_bound = long_bound;
  const int S = static_cast<int>(L.separatrices.size());
  d.arcs_per_separatrix.assign(S, 0);
  for (int s = 0; s < S; ++s) {
    const LayoutSeparatrix& sp = L.separatrices[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    ++d.separatrices;
    const int n = static_cast<int>(sp.arcs.size());
    long cells = 0;
    for (int a : sp.arcs) cells += L.arcs[a].length;
    d.arcs_per_separatrix[s] = n;
    d.max_cells = std::max(d.max_cells, cells);
    if (n > d.longest_arcs) d.longest = s, d.longest_arcs = n, d.longest_cells = cells;
    d.long_separatrices += n > long_bound;
  }

  // Crossings per pair of separatrices (a self-crossing is the pair (s, s)).
  std::vector<std::vector<int>> arcs_at(L.nodes.size());
  for (size_t a = 0; a < L.arcs.size(); ++a) {
    arcs_at[L.arcs[a].from].push_back(static_cast<int>(a));
    arcs_at[L.arcs[a].to].push_back(static_cast<int>(a));
  }
  std::map<std::pair<int, int>, int> pair_count;
  for (size_t n = 0; n < L.nodes.size(); ++n) {
    if (L.nodes[n].kind != LayoutNodeKind::crossing) continue;
    std::vector<int> seps;
    for (int a : arcs_at[n]) seps.push_back(L.arcs[a].separatrix);
    std::sort(seps.begin(), seps.end());
    seps.erase(std::unique(seps.begin(), seps.end()), seps.end());
    if (seps.empty() || seps.size() > 2) continue;  // not a crossing of separatrices
    ++pair_count[{seps.front(), seps.back()}];
  }
  std::vector<char> wraps(S, 0);
  for (const auto& [pr, c] : pair_count) {
    d.max_pair_crossings = std::max(d.max_pair_crossings, c);
    const bool repeated = c > 1 || pr.first == pr.second;
    if (!repeated) continue;
    for (int s : {pr.first, pr.second})
      if (s >= 0 && s < S) wraps[s] = 1;
  }
  d.wrapping_separatrices = static_cast<int>(std::count(wraps.begin(), wraps.end(), 1));

  // Strips: (patch, direction) with direction 0 through sides 0 and 2, 1 through 1 and 3.
  const auto owners = sides_of_arcs(L);
  const int P = static_cast<int>(L.patches.size());
  for (const LayoutPatch& p : L.patches) d.cells += p.width * p.height;
  std::vector<std::array<char, 2>> seen(P, {0, 0});
  for (int p0 = 0; p0 < P; ++p0)
    for (int dir0 = 0; dir0 < 2; ++dir0) {
      if (seen[p0][dir0]) continue;
      ++d.strips;
      std::vector<std::pair<int, int>> members{{p0, dir0}};
      seen[p0][dir0] = 1;
      bool closed = false;
      // Walk out through side dir0 + 2, then (unless it closed) through side dir0.
      for (int way = 0; way < 2 && !closed; ++way) {
        int p = p0, exit = way == 0 ? dir0 + 2 : dir0;
        for (;;) {
          const SideRef next = across(L, owners, p, exit);
          if (next.first < 0) break;
          const int q = next.first, dir = next.second % 2;
          if (q == p0 && dir == dir0) {
            closed = true;
            break;
          }
          if (seen[q][dir]) break;  // cannot happen in a valid layout; stops a bad one
          seen[q][dir] = 1;
          members.push_back({q, dir});
          p = q;
          exit = (next.second + 2) % 4;
        }
      }
      d.closed_strips += closed;
      d.longest_strip = std::max(d.longest_strip, static_cast<int>(members.size()));
      std::sort(members.begin(), members.end());
      bool self = false;
      for (size_t i = 0; i + 1 < members.size(); ++i) self |= members[i].first == members[i + 1].first;
      d.self_crossing_strips += self;
    }
  return d;
}

}  // namespace tmq
