// Embedding::separate_strip_ends (embed_stages.h): ends at cones on strips of width 0 that share
// the cone's edge of UV length 0, moved apart (strip_separation.h).
#include <map>
#include <string>
#include <vector>

#include "tools/embed/embed_stages.h"
#include "tools/embed/strip_separation.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {

bool Embedding::separate_strip_ends() {
  std::vector<char> movable(S, 0);
  std::map<int, char> cones;  // interior cones on strips of width 0 at the ends of the lines
  for (int s = 0; s < S; ++s) {
    const TracedLine& Lt = lines[s];
    if (bc.separatrices[s].kind == SeparatrixKind::boundary || Lt.segments.empty()) continue;
    movable[s] = 1;
    for (const CurvePoint* p : {&Lt.points.front(), &Lt.points.back()})
      if (p->kind == CurvePoint::Kind::vertex && M.vertex_kind[p->vertex] == VertexKind::cone &&
          !M.conn.vertex_on_boundary[p->vertex] && has_zero_uv_edge(M, p->vertex))
        cones[p->vertex] = 1;
  }
  bool any = false;
  for (const auto& [v, unused] : cones)
    for (SharedEdgeMove& m : separate_shared_zero_edges(M, v, lines, movable, "a separatrix at cone vertex " + std::to_string(v))) {
      if (split_moves[m.line] == 0) unsplit[m.line] = {lines[m.line], routes[m.line].way, iso_turn[m.line]};
      lines[m.line] = std::move(m.moved);
      strip_moved[m.line] = 1;
      ++split_moves[m.line];
      ++split_ends;
      any = true;
    }
  return any;
}

}  // namespace tmq::embed
