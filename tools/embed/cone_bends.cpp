#include <algorithm>
#include <map>
#include <vector>

#include "tools/embed/corner_bend.h"
#include "tools/embed/embed_stages.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

// The separatrices near a cone are redrawn (corner_bend.h) where a patch corner there still spans
// this many degrees or more on the surface after the ends were moved onto other mesh edges.
constexpr double kBendCornersFrom = 170;

}  // namespace

// Where a patch corner at cone v is too wide on the surface: the separatrices round it redrawn
// through a map of a disk round the cone onto itself (corner_bend.h; d is unchanged). At most once
// per cone (so that taking routes back and bending again ends). True when it redrew lines.
bool Embedding::bend_cone(int v, const std::vector<int>* candidates) {
  if (bent_cones.count(v) || has_zero_uv_edge(M, v)) return false;
  if (M.vertex_kind[v] != VertexKind::cone || M.conn.vertex_on_boundary[v]) return false;
  std::vector<ConeEnd> ends;
  const size_t n = candidates ? candidates->size() : static_cast<size_t>(S);
  for (size_t i = 0; i < n; ++i) {
    const int s = candidates ? (*candidates)[i] : static_cast<int>(i);
    const SeparatrixKind kind = bc.separatrices[s].kind;
    if (kind == SeparatrixKind::boundary || lines[s].segments.empty()) continue;
    if (lines[s].points.front().vertex == v) ends.push_back({s, true, iso_turn[s][0]});
    if (kind == SeparatrixKind::interior && lines[s].points.back().vertex == v) ends.push_back({s, false, iso_turn[s][1]});
  }
  const CornerBend bend = bend_cone_corners(M, v, lines, ends, kBendCornersFrom);
  if (bend.moved == 0) return false;
  bent_cones[v] = 1;
  for (int s = 0; s < S; ++s)
    if (!bend.lines[s].segments.empty() && split_moves[s] == 0) unsplit[s] = {lines[s], routes[s].way, iso_turn[s]};
  for (size_t i = 0; i < ends.size(); ++i) iso_turn[ends[i].line][ends[i].at_start ? 0 : 1] -= bend.turn[i];
  std::vector<int> group;
  for (int s = 0; s < S; ++s) {
    if (bend.lines[s].segments.empty()) continue;
    lines[s] = bend.lines[s];
    ++split_moves[s];
    ++split_ends;
    group.push_back(s);
  }
  for (int s : group) {
    std::vector<int>& g = bend_groups[s];
    g.insert(g.end(), group.begin(), group.end());
  }
  return true;
}

// After the crossings were matched (which can take split routes back, restore ends moved on
// strips of width 0 or move such ends apart, each of which turns separatrix ends at other cones
// too: a corner there can be wide again though it was not when the cones were bent), every cone
// not bent yet is bent where a corner is still wide. True when one was.
bool Embedding::bend_wide_cones() {
  bool any = false;
  for (const auto& [v, at] : separatrices_by_end()) any = bend_cone(v, &at) || any;
  return any;
}

// Per mesh vertex at an end of a separatrix (not a boundary one, traced), those separatrices in
// increasing order, once each. A bend keeps every line's ends, so this stays true over a sweep of
// bend_cone calls; without it each call looked at every separatrix (3872 cones times every
// separatrix on tmq-gen cones --n 44).
std::map<int, std::vector<int>> Embedding::separatrices_by_end() const {
  std::map<int, std::vector<int>> at;
  for (int s = 0; s < S; ++s) {
    const SeparatrixKind kind = bc.separatrices[s].kind;
    if (kind == SeparatrixKind::boundary || lines[s].segments.empty()) continue;
    at[lines[s].points.front().vertex].push_back(s);
    const int w = lines[s].points.back().vertex;
    if (kind == SeparatrixKind::interior && w != lines[s].points.front().vertex) at[w].push_back(s);
  }
  return at;
}

void Embedding::take_back_splits(const std::vector<int>& separatrices) {
  const std::vector<int> undo = with_bend_groups(separatrices);
  for (int u : undo) restore_route(u);
  bend_cones_of(undo);
}

std::vector<int> Embedding::with_bend_groups(const std::vector<int>& separatrices) const {
  std::vector<int> out = separatrices;
  for (size_t i = 0; i < out.size(); ++i) {  // (grows: groups of groups)
    auto it = bend_groups.find(out[i]);
    if (it == bend_groups.end()) continue;
    for (int s : it->second)
      if (std::find(out.begin(), out.end(), s) == out.end() && split_moves[s] > 0) out.push_back(s);
  }
  return out;
}

// The cones at the ends of the given separatrices (whose routes were just taken back), bent where
// they were not yet.
void Embedding::bend_cones_of(const std::vector<int>& separatrices) {
  for (int s : separatrices) {
    if (lines[s].points.empty()) continue;
    bend_cone(lines[s].points.front().vertex);
    if (bc.separatrices[s].kind == SeparatrixKind::interior) bend_cone(lines[s].points.back().vertex);
  }
}

}  // namespace tmq::embed
