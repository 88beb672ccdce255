#include "tools/embed/chord_route.h"

#include <map>
#include <string>
#include <tuple>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/embed/chord_nodes.h"
#include "tools/embed/chord_stops.h"
#include "tools/embed/node_points.h"
#include "tools/embed/node_turns.h"
#include "tools/embed/strip_points.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError("the chord route: " + m); }

// the largest turn at a passage the third choice (ChordChoice::turns) keeps to where it can
constexpr double kSharpTurn = 45;

// Per candidate (dev, in the separatrix's development) of a layout node: how many of its pieces
// (in the patch of cell g, T: the development -> that patch's chart) leave their patch beyond a
// side that holds none of the node's points (node_points.h).
std::vector<int> pieces_off_their_patch(const TMesh& t, const CoarseQuadMesh& cq, const std::vector<Vec2>& dev,
                                        const std::vector<std::pair<int, Transition>>& pieces) {
  std::vector<int> off(dev.size(), 0);
  for (const auto& [g, T] : pieces) {
    const TPatch& P = t.patches[cq.cells[g / 4].patch];
    std::vector<Vec2> x;
    for (const Vec2& d : dev) x.push_back(T.apply(d));
    const std::vector<char> beyond = beyond_free_side(P.width, P.height, x);
    for (size_t c = 0; c < dev.size(); ++c) off[c] += beyond[c];
  }
  return off;
}

// The grid points of one passage of a separatrix (one view for a fixed one, a layout node's
// candidates), with their charts -> the separatrix's development.
struct Slot {
  std::vector<GridView> views;
  std::vector<Transition> to_dev;
};

}  // namespace

ChordRoutes chord_routes(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& M, const ChordChoice& how) {
  const CoarseQuadMesh& cq = layout.cq;
  const BaseComplex& bc = layout.bc;
  const PatchFrames& fr = layout.frames;
  const ChordGrid grid(t, layout, M);
  const FeatureUnits fu = feature_units(t, cq);
  const int S = static_cast<int>(bc.separatrices.size());
  struct Stop {
    FacePoint at;
    Vec2 dev;
    Transition face_to_dev;
  };
  std::vector<std::vector<Stop>> stops(S);
  ChordRoutes out;
  out.end_direction.assign(S, Vec2{});
  std::vector<FacePoint> points;
  std::map<std::tuple<int, double, double>, char> seen;
  const long ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
  // the grid points of every separatrix, a layout node's with all its candidates
  std::vector<std::vector<Slot>> slots(S);
  std::vector<std::vector<int>> slot_vertex(S), slot_arriving(S);  // per slot: its coarse vertex, the halfedge there
  std::vector<NodePath> paths(S);
  std::map<int, GridKey> choice;  // per layout node on a separatrix: its point
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    // views of coarse vertex from(h), in the chart of a cell's patch the development maps to by T
    int at_vertex = -1, arriving = -1;  // the coarse vertex of the slots being added, the halfedge to it
    // (for a layout node's candidates: whether each is on the boundary of the patches of the
    // cells arriving, hp by Tp, and leaving, h by T, whose pieces must stay in them)
    auto slot = [&](int vertex, std::vector<GridView> views, const Transition& T, int h = -1, int hp = -1,
                    const Transition& Tp = Transition{}) {
      slot_vertex[s].push_back(at_vertex);
      slot_arriving[s].push_back(arriving);
      Slot x;
      NodePassage p;
      p.node = vertex;
      for (const GridView& v : views) {
        x.to_dev.push_back(v.face_to_patch.then(T.inverse()));
        p.dev.push_back(x.to_dev.back().apply(v.at.uv));
        p.keys.push_back(v.key);
      }
      if (h >= 0) p.off = pieces_off_their_patch(t, cq, p.dev, {{hp, Tp}, {h, T}});
      x.views = std::move(views);
      slots[s].push_back(std::move(x));
      paths[s].passages.push_back(std::move(p));
    };
    // the grid point of coarse vertex from(h) (hp: the halfedge arriving there, T and Tp: the
    // development -> the charts of their cells' patches): at a layout node one point for every
    // separatrix through it, else as the patches of the two cells have it on their boundaries
    auto add = [&](int h, int hp, const Transition& T, const Transition& Tp) {
      at_vertex = cq.from(h), arriving = hp;
      if (bc.vertex_node[cq.from(h)] >= 0) {
        size_t pick = 0;
        std::vector<GridView> views = vertex_views(layout, grid, fu, h, hp, &pick);
        if (views.empty()) return;
        if (how.turns && views.size() == 2)  // the points between two across a strip (strip_points.h)
          for (const GridView& c : points_between(M, views[0], views[1], cq.from(h), M.report.grid / 2))
            views.push_back(c);
        choice.emplace(cq.from(h), views[pick].key);
        slot(cq.from(h), std::move(views), T, h, hp, Tp);
        return;
      }
      // Along a feature curve, its own grid point: a strip of quantized width 0 may lie between
      // the curve and the cells on either side (a motorcycle parallel to it, 4e-4 to 5e-3 away
      // on the shared block through tmq-param --feature-angle 40), whose patch sides hold
      // points beside the crease, not on it.
      if (cq.feature_edge[h]) {
        if (auto fv = feature_view(cq, fr, grid, fu, h, true)) {
          slot(-1, {std::move(*fv)}, T);
          return;
        }
      }
      auto own = [&](int c, int k, const Transition& Tc) {
        const auto& cell = cq.cells[c];
        const long I = cell.i + ci[k], J = cell.j + cj[k];
        if (I == 0 || J == 0 || I == fr.wq[cell.patch] || J == fr.hq[cell.patch]) slot(-1, {grid.view(cell.patch, I, J)}, Tc);
      };
      own(hp / 4, (hp % 4 + 1) % 4, Tp);
      own(h / 4, h % 4, T);
    };
    Transition T, prev;
    for (size_t i = 0; i < sp.halfedges.size(); ++i) {
      const int h = sp.halfedges[i];
      if (i > 0) add(h, sp.halfedges[i - 1], T, prev);
      prev = T;
      T = T.then(cq.transition[CoarseQuadMesh::next(h)]);
    }
    const int hl = sp.halfedges.back();
    paths[s].start = cq.singular_position[sp.halfedges.front()];
    if (how.ends_along) paths[s].start_dir = direction_vector(sp.halfedges.front() % 4);
    if (sp.kind == SeparatrixKind::interior) paths[s].end = prev.inverse().apply(cq.singular_position[CoarseQuadMesh::next(hl)]);
    out.end_direction[s] = prev.inverse().apply_vector(direction_vector(hl % 4));
    if (how.ends_along && sp.kind == SeparatrixKind::interior) paths[s].end_dir = out.end_direction[s];
  }
  shorten_node_points(paths, choice, how.ends_along);
  if (how.turns) straighten_node_points(paths, choice, kSharpTurn);
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    std::vector<Stop>& st = stops[s];
    int st_vertex = -1;  // the coarse vertex of st.back()
    for (size_t i = 0; i < slots[s].size(); ++i) {
      const Slot& x = slots[s][i];
      const NodePassage& p = paths[s].passages[i];
      const long k = chosen_candidate(p, choice);
      if (k < 0) fail("layout node at coarse vertex " + std::to_string(p.node) + " has no point: a bug, please report");
      if (!st.empty() && st.back().dev == p.dev[k]) {
        // two coarse vertices one point: the cells between them have no width on the surface
        if (slot_vertex[s][i] != st_vertex) {
          auto named = [&](int v) {
            const int n = bc.vertex_node[v];
            return n >= 0 ? "layout node " + std::to_string(n) : "coarse vertex " + std::to_string(v);
          };
          // the T-mesh patches of the cells on both sides of the coarse halfedge arriving there
          const int hp = slot_arriving[s][i];
          std::string patches;
          for (int g : {hp, cq.twin[hp]}) {
            if (g < 0) continue;
            const int P = cq.cells[g / 4].patch;
            patches += (patches.empty() ? "" : " and ") + std::to_string(P) + " (" + format_double(t.patches[P].width) +
                       " x " + format_double(t.patches[P].height) + " in the input, quantized " +
                       std::to_string(fr.wq[P]) + " x " + std::to_string(fr.hq[P]) + ")";
          }
          fail("separatrix " + std::to_string(s) + ": its " + named(st_vertex) + " and " + named(slot_vertex[s][i]) +
               " are one point of the input (face " + std::to_string(x.views[k].at.face) +
               "), so the cells between them have no width on the surface; T-mesh patches " + patches +
               " are on either side of it there");
        }
        continue;
      }
      st.push_back({x.views[k].at, p.dev[k], x.to_dev[k]});
      st_vertex = slot_vertex[s][i];
    }
    // the waypoints among them (chord_stops.h)
    std::vector<Vec2> dev;
    for (const Stop& x : st) dev.push_back(x.dev);
    std::vector<Stop> kept;
    for (size_t i : chord_waypoints(paths[s].start, paths[s].end, dev, direction_vector(sp.halfedges.front() % 4),
                                    out.end_direction[s]))
      kept.push_back(st[i]);
    st = std::move(kept);
    for (const Stop& x : st)
      if (seen.emplace(std::make_tuple(x.at.face, x.at.uv.u, x.at.uv.v), 1).second) points.push_back(x.at);
  }
  const size_t grid_points = points.size();
  if (how.extra_points) points.insert(points.end(), how.extra_points->begin(), how.extra_points->end());
  std::vector<Vec2> placed;
  out.finer = insert_points(M, t, points, &placed);
  points.resize(grid_points), placed.resize(grid_points);
  std::map<std::tuple<int, double, double>, Vec2> moved;  // the points put on a vertex near them
  for (size_t i = 0; i < points.size(); ++i)
    if (!(placed[i] == points[i].uv)) moved[std::make_tuple(points[i].face, points[i].uv.u, points[i].uv.v)] = placed[i];
  out.points = static_cast<long>(points.size() - moved.size());
  out.ways.assign(S, {});
  for (int s = 0; s < S; ++s)
    for (Stop x : stops[s]) {
      const auto it = moved.find(std::make_tuple(x.at.face, x.at.uv.u, x.at.uv.v));
      if (it != moved.end()) {
        // put on a vertex near it: no waypoint where that is the one before or an end
        x.at.uv = it->second, x.dev = x.face_to_dev.apply(x.at.uv);
        if (x.dev == (out.ways[s].empty() ? paths[s].start : out.ways[s].back().dev) || x.dev == paths[s].end) continue;
      }
      Waypoint w;
      if (!inserted_vertex(out.finer, x.at, &w.vertex, &w.face))
        fail("the grid point (" + format_double(x.at.uv.u) + ", " + format_double(x.at.uv.v) + ") of face " +
             std::to_string(x.at.face) + " on separatrix " + std::to_string(s) + " is no vertex of the finer mesh: a bug, please report");
      w.dev = x.dev;
      w.face_to_dev = x.face_to_dev;
      out.ways[s].push_back(w);
    }
  return out;
}

}  // namespace tmq::embed
