#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/embed/corner_split.h"
#include "tools/embed/embed_stages.h"
#include "tools/embed/strip_corners.h"
#include "tools/embed/strip_separation.h"
#include "tools/embed/vertex_wedges.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

// A cone's separatrix ends are moved to split its surface angle when a patch corner there spans
// this many degrees or more on the surface (corner_split.h).
constexpr double kSplitCornersFrom = 170;

}  // namespace

Vec2 Embedding::end_direction(int s, bool at_start) const {
  auto corner_uv = [&](int f, int k) { return M.uv(3 * f + k); };
  const TracedLine& Lt = lines[s];
  const CurveSegment& g = at_start ? Lt.segments.front() : Lt.segments.back();
  if (at_start)
    return g.along_edge ? corner_uv(g.face, g.to_corner) - corner_uv(g.face, g.from_corner) : g.p1 - g.p0;
  return g.along_edge ? corner_uv(g.face, g.from_corner) - corner_uv(g.face, g.to_corner) : g.p0 - g.p1;
}

void Embedding::restore_route(int u) {
  lines[u] = unsplit[u].line;
  routes[u].way = unsplit[u].way;
  iso_turn[u] = unsplit[u].turn;
  split_ends -= split_moves[u];
  split_moves[u] = 0;
  strip_moved[u] = 0;
}

// The ends at cone v on a strip of width 0 (straight routes, moved nowhere yet), each as a line
// from the cone: a separatrix that ends there traced back from it; moved ends get the lines
// retraced along other edges of their runs (strip_corners.h).
void Embedding::split_strip_cone(int v, const std::vector<int>& candidates) {
  std::vector<StripConeEnd> ends;
  std::vector<std::pair<int, bool>> which;  // (separatrix, at its start)
  for (int s : candidates) {
    const SeparatrixKind kind = bc.separatrices[s].kind;
    const TracedLine& Lt = lines[s];
    if (kind == SeparatrixKind::boundary || Lt.segments.empty() || !routes[s].way.empty() || split_moves[s] > 0) continue;
    const SeparatrixRoute& R = routes[s];
    const bool at_start = Lt.points.front().vertex == v;
    const bool at_end = kind == SeparatrixKind::interior && Lt.points.back().vertex == v;
    if (at_start == at_end) continue;  // not at v, or a loop at v
    StripConeEnd e;
    if (at_start) {
      e.start.vertex = R.start_vertex;
      e.start.halfedge = 3 * R.start_face + cluster_corner(M, R.start_face, R.start_vertex);
      e.start.direction = rotate(R.pb - R.pa, R.r);
      const double ang = R.start_angle + signed_angle(direction_vector(R.start_dir), e.start.direction);
      e.start.rotate = ang < 0 ? -1 : 1;
      e.start.target = R.target;
      e.line = Lt;
    } else if (!strip_end_back(M, v, Lt, R.start_vertex, &e)) {
      continue;
    }
    ends.push_back(std::move(e));
    which.push_back({s, at_start});
  }
  const std::vector<StripEndMove> moves =
      split_strip_cone_corners(M, v, ends, kSplitCornersFrom, "a separatrix at cone vertex " + std::to_string(v));
  if (moves.empty()) return;
  // kept only when no moved line runs along a mesh edge that another line runs along
  std::vector<std::pair<int, TracedLine>> before;
  for (const StripEndMove& m : moves) {
    const auto [s, at_start] = which[m.end];
    before.push_back({s, lines[s]});
    lines[s] = at_start ? m.line : reversed(M, m.line);
  }
  bool shared = false;
  for (const auto& [s, unused] : before) shared = shared || shares_an_edge(M, lines, s);
  if (shared) {
    for (auto& [s, line] : before) lines[s] = std::move(line);
    return;
  }
  for (auto& [s, line] : before) {
    if (split_moves[s] == 0) unsplit[s] = {std::move(line), routes[s].way, iso_turn[s]};
    strip_moved[s] = 1;
    ++split_moves[s];
    ++split_ends;
  }
}

// The route of separatrix s through `way` with a bent-route waypoint (bent_route.h) next to every
// cone that a piece of it passes on the other side than the layout has it: moving an end at a cone
// onto a mesh edge there turns the whole piece to it, which can sweep over cones the straight
// segment passed a hair away. The same way when there is none, or some cone has no waypoint.
std::vector<Waypoint> Embedding::with_wrong_cones_bent(int s, const std::vector<Waypoint>& way) const {
  const SeparatrixRoute& R = routes[s];
  std::vector<Waypoint> out;
  Vec2 at = R.pa;
  for (size_t i = 0; i <= way.size(); ++i) {
    const Vec2 to = i < way.size() ? way[i].dev : R.pb;
    const std::vector<WrongCone> wrong = wrong_cones_of(s, at, to, nullptr);
    std::vector<Waypoint> extra;
    if (!wrong.empty() && !bent_route_waypoints(t, frames, M, at, to, wrong, extra)) return way;
    out.insert(out.end(), extra.begin(), extra.end());
    if (i < way.size()) out.push_back(way[i]);
    at = to;
  }
  return out;
}

// The surface angle split at the cones: where a patch corner at a cone is too wide on the surface,
// separatrix ends moved onto other mesh edges there (corner_split.h; d is unchanged).
void Embedding::split_corners_at_cones() {
  auto is_cone = [&](int v) { return M.vertex_kind[v] == VertexKind::cone && !M.conn.vertex_on_boundary[v]; };
  std::map<int, char> cones;
  for (int s = 0; s < S; ++s) {
    const SeparatrixKind kind = bc.separatrices[s].kind;
    if (kind == SeparatrixKind::boundary || lines[s].segments.empty()) continue;
    if (is_cone(lines[s].points.front().vertex)) cones[lines[s].points.front().vertex] = 1;
    if (kind == SeparatrixKind::interior && is_cone(lines[s].points.back().vertex)) cones[lines[s].points.back().vertex] = 1;
  }
  // the mesh vertices two or more lines pass through (not at their ends), where they cross: no
  // moved end's waypoint (a line through one other's vertex may cross it there, as the layout has it)
  std::map<int, int> passing;  // vertex -> the first line through it, or -1 once a second one is
  for (int s = 0; s < S; ++s)
    for (size_t j = 1; j + 1 < lines[s].points.size(); ++j)
      if (lines[s].points[j].kind == CurvePoint::Kind::vertex) {
        const auto [it, first] = passing.emplace(lines[s].points[j].vertex, s);
        if (!first && it->second != s) it->second = -1;
      }
  std::map<int, char> passed;
  for (const auto& [v, s] : passing)
    if (s < 0) passed[v] = 1;
  // the separatrices by end vertex (separatrices_by_end), so that each cone looks at its own, not
  // at every separatrix (3872 cones on tmq-gen cones --n 44); kept true over the sweep: a
  // separatrix redrawn at a cone whose ends are no longer those indexed is indexed again
  std::map<int, std::vector<int>> at_end = separatrices_by_end();
  auto ends_of = [&](int s) {
    const SeparatrixKind kind = bc.separatrices[s].kind;
    if (kind == SeparatrixKind::boundary || lines[s].segments.empty()) return std::pair<int, int>{-1, -1};
    const int a = lines[s].points.front().vertex, b = lines[s].points.back().vertex;
    return std::pair<int, int>{a, kind == SeparatrixKind::interior && b != a ? b : -1};
  };
  std::vector<std::pair<int, int>> indexed(S);
  for (int s = 0; s < S; ++s) indexed[s] = ends_of(s);
  auto reindex = [&](int s) {
    const std::pair<int, int> now = ends_of(s);
    if (now == indexed[s]) return;
    for (int w : {indexed[s].first, indexed[s].second})
      if (w >= 0) {
        std::vector<int>& at = at_end[w];
        at.erase(std::remove(at.begin(), at.end(), s), at.end());
      }
    for (int w : {now.first, now.second})
      if (w >= 0) {
        std::vector<int>& at = at_end[w];
        at.insert(std::lower_bound(at.begin(), at.end(), s), s);
      }
    indexed[s] = now;
  };
  // the ends at cone v split where a corner there is wide (candidates: the separatrices at v)
  auto split_at = [&](int v, const std::vector<int>& candidates) {
    // a cone on a strip of width 0 shares its iso-directions with the vertices at its UV point,
    // whose separatrices leave it along UV edges of length 0: no waypoints, but the ends may take
    // other edges along their directions there (strip_corners.h)
    if (has_zero_uv_edge(M, v)) {
      split_strip_cone(v, candidates);
      return;
    }
    std::vector<SeparatrixEnd> ends;
    for (int s : candidates) {
      const SeparatrixKind kind = bc.separatrices[s].kind;
      if (kind == SeparatrixKind::boundary || lines[s].segments.empty()) continue;
      const SeparatrixRoute& R = routes[s];
      if (lines[s].points.front().vertex == v) {
        const Vec2 next = R.way.empty() ? R.pb : R.way.front().dev;
        ends.push_back({s, true, lines[s].segments.front().face, end_direction(s, true), next - R.pa, R.pa, next,
                        kind == SeparatrixKind::interior});
      }
      if (kind == SeparatrixKind::interior && lines[s].points.back().vertex == v) {
        const Vec2 next = R.way.empty() ? R.pa : R.way.back().dev;
        ends.push_back({s, false, lines[s].segments.back().face, end_direction(s, false), next - R.pb, R.pb, next, true});
      }
    }
    const std::vector<EndMove> moves = split_cone_corners(M, v, ends, kSplitCornersFrom, nullptr, nullptr,
                                                          [&](int w) { return passed.count(w) > 0; });
    if (moves.empty()) return;
    // every moved separatrix traced again; when one fails, none of this cone's moves is kept
    std::map<int, std::vector<Waypoint>> way;
    for (const EndMove& m : moves) {
      const SeparatrixEnd& E = ends[m.end];
      auto it = way.find(E.separatrix);
      if (it == way.end()) it = way.emplace(E.separatrix, routes[E.separatrix].way).first;
      if (E.at_start) it->second.insert(it->second.begin(), m.waypoint);
      else it->second.push_back(m.waypoint);
    }
    std::map<int, TracedLine> traced;
    const auto turns = iso_turn;
    try {
      for (auto& [s, w] : way) {
        const std::string name = sep_name(s) + " (its ends split the corners at a cone)";
        try {
          traced[s] = trace_separatrix(s, w, name);
        } catch (const AlgorithmError&) {
          std::vector<Waypoint> bent_way = with_wrong_cones_bent(s, w);
          if (bent_way.size() == w.size()) throw;
          traced[s] = trace_separatrix(s, bent_way, name);
          w = std::move(bent_way);
        }
      }
    } catch (const AlgorithmError&) {
      iso_turn = turns;
      return;
    }
    for (auto& [s, line] : traced) {
      if (split_moves[s] == 0) unsplit[s] = {lines[s], routes[s].way, turns[s]};
      lines[s] = std::move(line);
      routes[s].way = way[s];
    }
    for (const EndMove& m : moves) ++split_moves[ends[m.end].separatrix];
    split_ends += static_cast<int>(moves.size());
  };
  for (const auto& [v, unused] : cones) {
    const auto found = at_end.find(v);
    const std::vector<int> candidates = found == at_end.end() ? std::vector<int>{} : found->second;
    split_at(v, candidates);
    for (int s : candidates) reindex(s);  // only the separatrices at v were redrawn
  }
  const std::map<int, std::vector<int>> by_end = separatrices_by_end();
  for (const auto& [v, unused] : cones) {
    const auto it = by_end.find(v);
    if (it != by_end.end()) bend_cone(v, &it->second);
  }
}

// Convex patch corners at the cones and boundary corners: a wedge between two consecutive
// separatrices wider than 180 degrees on the surface fits no convex quad. When it would be narrower
// with the two along their iso-lines, the one whose deviation opens it more is to blame (the
// quantization can separate its ends); a reflex corner between iso-lines is the
// parametrization's own (the quad check reports it; counted in chart_reflex_corners, so that
// tmq-quantize solve --mesh runs tmq-embed's route with its quads on such a layout).
void Embedding::check_corners() {
  std::map<int, std::vector<CurveEnd>> ends;  // by singular mesh vertex
  std::map<int, double> turn_of;               // curve end (2 s: start, 2 s + 1: end of separatrix s) -> turn to its iso-line
  for (int s = 0; s < S; ++s) {
    const TracedLine& Lt = lines[s];
    const SeparatrixKind kind = bc.separatrices[s].kind;
    if (kind == SeparatrixKind::boundary || Lt.segments.empty()) continue;
    const double turn = iso_turn[s][0], turn_end = iso_turn[s][1];
    turn_of[2 * s] = turn;
    ends[Lt.points.front().vertex].push_back(
        {2 * s, Lt.segments.front().face, end_direction(s, true), turn, zero_area_chord_direction(M, Lt, true)});
    if (kind != SeparatrixKind::interior) continue;
    turn_of[2 * s + 1] = turn_end;
    ends[Lt.points.back().vertex].push_back(
        {2 * s + 1, Lt.segments.back().face, end_direction(s, false), turn_end, zero_area_chord_direction(M, Lt, false)});
  }
  std::vector<int> blamed;
  std::string first;
  int reflex = 0;
  for (const auto& [v, e] : ends) {
    for (const VertexWedge& w : vertex_wedges(M, v, e)) {
      if (w.surface < 180) continue;
      if (!(w.turned_surface < 180)) {  // the parametrization's own: the quad check refuses it
        if (chart_reflex_corners++ == 0)
          chart_reflex_corner = "the patch corner at mesh vertex " + std::to_string(v) + " spans " +
                                format_tenths(w.surface) + " degrees on the surface (" + format_tenths(w.chart) +
                                " in the parametrization; " + format_tenths(w.turned_surface) +
                                " with its separatrices along their iso-lines)";
        continue;
      }
      // how much each end's deviation opens the wedge
      const double open_from = w.from >= 0 ? turn_of[w.from] : 0, open_to = w.to >= 0 ? -turn_of[w.to] : 0;
      const int pick_end = open_from >= open_to ? w.from : w.to;
      if (pick_end < 0 || std::max(open_from, open_to) <= 0) continue;
      const int pick = pick_end / 2;
      ++reflex;
      if (std::find(blamed.begin(), blamed.end(), pick) == blamed.end()) blamed.push_back(pick);
      if (first.empty()) {
        auto side = [&](int id) { return id < 0 ? std::string("the boundary") : "separatrix " + std::to_string(id / 2); };
        const int n = pick_end % 2 == 0 ? lseps[pick].from : lseps[pick].to;
        first = "the patch corner at " + node_name(n) + " (mesh vertex " + std::to_string(v) + ") between " +
                side(w.from) + " and " + side(w.to) + " spans " + format_tenths(w.surface) + " degrees on the surface (" +
                format_tenths(w.chart) + " in the parametrization; " + format_tenths(w.turned_surface) +
                " with both along their iso-lines): no convex quad fits there; " + sep_name(pick) + " deviates " +
                format_double(lseps[pick].d) + " degrees";
      }
    }
  }
  if (!blamed.empty())
    throw SeparatrixError(first + (reflex > 1 ? " (and " + std::to_string(reflex - 1) + " more such corners)" : std::string()) +
                              kSeparateHint,
                          blamed, "it makes a patch corner reflex on the mesh");
}

}  // namespace tmq::embed
