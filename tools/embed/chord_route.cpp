#include "tools/embed/chord_route.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "tools/embed/node_points.h"
#include "tools/embed/node_turns.h"
#include "tools/embed/strip_points.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError("the chord route: " + m); }

// A grid point: node n as (-1 - n, 0), the point k units along arc a (from its `from`) as (a, k).
using Key = GridKey;

// A grid point seen from a patch: where it is on the input and the chart of that face -> the patch's.
struct View {
  Key key;
  FacePoint at;
  Transition face_to_patch;
};

class Planner {
 public:
  Planner(const TMesh& t, const QuantizedLayout& l, const SeamlessMesh& M)
      : t_(t), fr_(l.frames), M_(M), step_(M.report.grid / 2), feature_node_(t.nodes.size(), 0) {
    if (!(step_ > 0)) fail("the mesh has no sanitization grid");
    for (const TArc& a : t.arcs)
      if (t.traces[a.trace].kind == TraceKind::feature) feature_node_[a.from] = feature_node_[a.to] = 1;
  }

  // The grid point lies on a feature curve: a point inside a feature arc, or a node on one.
  bool on_feature(const Key& k) const {
    if (k.first >= 0) return t_.traces[t_.arcs[k.first].trace].kind == TraceKind::feature;
    return feature_node_[-1 - k.first] != 0;
  }

  // The grid point (I, J) of patch P (on its boundary) seen from P.
  View view(int P, long I, long J) const {
    const long W = fr_.wq[P], H = fr_.hq[P];
    int s;
    long k;
    if (J == 0 && I < W) s = 0, k = I;
    else if (I == W && J < H) s = 1, k = J;
    else if (J == H && I > 0) s = 2, k = W - I;
    else s = 3, k = H - J;
    const auto& side = t_.patches[P].sides[s];
    long qoff = 0;
    for (const HalfArc& ha : side) {
      const TArc& a = t_.arcs[ha.arc];
      if (k > qoff && k < qoff + a.q) {
        const long kk = ha.forward ? k - qoff : qoff + a.q - k;
        // on the sanitization grid in the chart of the arc's start face (there the start's
        // coordinates may have a bit more)
        const int axis = a.dir % 2;
        const double sign = a.dir < 2 ? 1 : -1;
        const double x = a.uv[axis] + sign * a.length * static_cast<double>(kk) / static_cast<double>(a.q);
        const double o = sign * (std::round(x / step_) * step_ - a.uv[axis]);
        if (!(o > 0 && o < a.length))
          fail("arc " + std::to_string(ha.arc) + " (parametric length " + format_double(a.length) + ", q " +
               std::to_string(a.q) + ") has no room for its grid point " + std::to_string(kk) +
               " (a patch of width 0 in the input)");
        return located(P, ha, {ha.arc, kk}, o);
      }
      qoff += a.q;
    }
    // a node: of the run of nodes at this offset, the one of smallest id, seen along a half-arc at it
    int best = -1;
    HalfArc best_ha;
    bool best_at_start = true, best_motorcycle = false;
    qoff = 0;
    auto consider = [&](int node, const HalfArc& ha, bool at_start) {
      const bool moto = t_.traces[t_.arcs[ha.arc].trace].kind == TraceKind::motorcycle;
      if (best < 0 || node < best || (node == best && moto && !best_motorcycle))
        best = node, best_ha = ha, best_at_start = at_start, best_motorcycle = moto;
    };
    for (const HalfArc& ha : side) {
      const long q = t_.arcs[ha.arc].q;
      if (qoff == k) consider(half_arc_from(t_, ha), ha, true);
      if (qoff + q == k) consider(half_arc_to(t_, ha), ha, false);
      qoff += q;
    }
    if (best < 0) fail("patch " + std::to_string(P) + " has no grid point at offset " + std::to_string(k) + " of side " +
                       std::to_string(s) + ": a bug, please report");
    const TArc& a = t_.arcs[best_ha.arc];
    return located(P, best_ha, {-1 - best, 0}, best_at_start == best_ha.forward ? 0.0 : a.length);
  }

  // Grid point kk (0 .. q) of arc a, with the chart of its face -> the chart of the patch on the
  // arc's left (from_left) or right.
  View arc_point(int a, long kk, bool from_left) const {
    const TArc& arc = t_.arcs[a];
    const HalfArc ha{a, from_left};
    if (kk <= 0) return located(-1, ha, {-1 - arc.from, 0}, 0.0);
    if (kk >= arc.q) return located(-1, ha, {-1 - arc.to, 0}, arc.length);
    const int axis = arc.dir % 2;
    const double sign = arc.dir < 2 ? 1 : -1;
    const double x = arc.uv[axis] + sign * arc.length * static_cast<double>(kk) / static_cast<double>(arc.q);
    const double o = sign * (std::round(x / step_) * step_ - arc.uv[axis]);
    if (!(o > 0 && o < arc.length))
      fail("arc " + std::to_string(a) + " (parametric length " + format_double(arc.length) + ", q " +
           std::to_string(arc.q) + ") has no room for its grid point " + std::to_string(kk));
    return located(-1, ha, {a, kk}, o);
  }

 private:
  // The point at distance o along the arc of half-arc ha (a side of P), from the arc's `from`.
  View located(int P, const HalfArc& ha, Key key, double o) const {
    const TArc& a = t_.arcs[ha.arc];
    if (t_.traces[a.trace].kind != TraceKind::motorcycle) return located_on_edges(ha, key, o);
    int f = a.face;
    Vec2 p = a.uv + o * direction_vector(a.dir);
    Transition start_to_face;
    auto inside = [&](int g, Vec2 x) {
      const Vec2 u0 = M_.uv(3 * g), u1 = M_.uv(3 * g + 1), u2 = M_.uv(3 * g + 2);
      return orient2d(u0, u1, u2) > 0 && orient2d(u0, u1, x) >= 0 && orient2d(u1, u2, x) >= 0 && orient2d(u2, u0, x) >= 0;
    };
    for (size_t i = 0;; ++i) {
      if (f >= 0 && f < M_.num_faces() && inside(f, p)) break;
      if (i >= a.path.size() || a.path[i] / 3 != f || M_.conn.twin[a.path[i]] < 0)
        fail("the point " + format_double(o) + " along arc " + std::to_string(ha.arc) +
             " lies in no face of positive area along the arc");
      const int h = a.path[i];
      p = M_.transition[h].apply(p);
      start_to_face = start_to_face.then(M_.transition[h]);
      f = M_.conn.twin[h] / 3;
    }
    View v;
    v.key = key;
    v.at = {f, p};
    v.face_to_patch = start_to_face.inverse().then(ha.forward ? fr_.face_to_left[ha.arc] : fr_.face_to_right[ha.arc]);
    (void)P;
    return v;
  }

  // The same for a boundary or feature arc: it runs along its path's mesh edges (each halfedge
  // along the arc, its face on the arc's left; an iso-line in that face's chart), so the point is
  // on one of them (or at a vertex), exact in that face's chart. The chart of the arc's start face
  // -> that face's is the one rigid map of the arc onto itself: rotation from the two directions,
  // translation from one point.
  View located_on_edges(const HalfArc& ha, Key key, double o) const {
    const TArc& a = t_.arcs[ha.arc];
    const std::string name = std::string(t_.traces[a.trace].kind == TraceKind::boundary ? "boundary" : "feature") +
                             " arc " + std::to_string(ha.arc);
    if (a.path.empty()) fail(name + " runs along no mesh edge");
    const auto& F = M_.mesh.faces;
    auto origin = [&](int h) { return F[h / 3][h % 3]; };
    auto target = [&](int h) { return F[h / 3][(h % 3 + 1) % 3]; };
    for (size_t i = 0; i + 1 < a.path.size(); ++i)
      if (target(a.path[i]) != origin(a.path[i + 1]))
        fail(name + ": its halfedges " + std::to_string(a.path[i]) + " and " + std::to_string(a.path[i + 1]) +
             " do not chain: a bug, please report");
    // off: the distance of the arc's `from` past the origin of its first halfedge
    const int h0 = a.path.front();
    const Vec2 A0 = M_.uv(h0), B0 = M_.uv(3 * (h0 / 3) + (h0 % 3 + 1) % 3);
    auto along = [](Vec2 x, Vec2 y) { return std::fabs(y.u - x.u) + std::fabs(y.v - x.v); };
    int from_vertex = -1;
    if (a.face >= 0 && a.face < M_.num_faces())
      for (int k = 0; k < 3; ++k)
        if (M_.uv(3 * a.face + k) == a.uv) from_vertex = F[a.face][k];
    double off;
    if (from_vertex == origin(h0)) off = 0;
    else if (from_vertex == target(h0)) off = along(A0, B0);
    else if (a.face == h0 / 3) off = along(A0, a.uv);
    else if (M_.conn.twin[h0] >= 0 && a.face == M_.conn.twin[h0] / 3)
      off = along(A0, M_.transition[M_.conn.twin[h0]].apply(a.uv));
    else fail(name + " does not start on its first mesh edge: a bug, please report");
    const Vec2 dv = direction_vector(a.dir);
    double t = off + o, before = -off;  // before: the distance from `from` to the current halfedge's origin
    for (size_t i = 0; i < a.path.size(); ++i) {
      const int h = a.path[i];
      const Vec2 A = M_.uv(h), B = M_.uv(3 * (h / 3) + (h % 3 + 1) % 3);
      const double len = along(A, B);
      if (t > len && i + 1 < a.path.size()) {
        t -= len;
        before += len;
        continue;
      }
      if (!(len > 0) || (B.u != A.u && B.v != A.v))
        fail(name + ": its mesh edge at halfedge " + std::to_string(h) + " is no iso-line of positive length in its chart");
      const Vec2 e{B.u > A.u ? 1.0 : B.u < A.u ? -1.0 : 0.0, B.v > A.v ? 1.0 : B.v < A.v ? -1.0 : 0.0};
      int r = -1;
      for (int q = 0; q < 4; ++q)
        if (rotate(dv, q) == e) r = q;
      if (r < 0 || t < 0 || t > len)
        fail("the point " + format_double(o) + " along " + name + " is on none of its mesh edges: a bug, please report");
      Transition start_to_face;
      start_to_face.r = r;
      start_to_face.t = A - rotate(a.uv + before * dv, r);
      View v;
      v.key = key;
      v.at = {h / 3, A + t * e};
      if (t == len) v.at.uv = B;
      v.face_to_patch = start_to_face.inverse().then(ha.forward ? fr_.face_to_left[ha.arc] : fr_.face_to_right[ha.arc]);
      return v;
    }
    fail(name + " has no mesh edge: a bug, please report");
  }

  const TMesh& t_;
  const PatchFrames& fr_;
  const SeamlessMesh& M_;
  double step_;
  std::vector<char> feature_node_;  // per T-mesh node: an end of a feature arc
};


// tan of the largest angle between a separatrix's direction at a cone and its first (last) piece
constexpr double kSteep = 0.2679491924311227;  // tan 15 degrees
// the largest turn at a passage the third choice (ChordChoice::turns) keeps to where it can
constexpr double kSharpTurn = 45;

// Per coarse halfedge on a unit of a T-mesh feature arc: the arc, the unit (0 .. q-1 from its
// `from`) and whether the halfedge runs along the arc; arc -1 elsewhere.
struct FeatureUnits {
  std::vector<int> arc;
  std::vector<long> unit;
  std::vector<char> along;
};

FeatureUnits feature_units(const TMesh& t, const CoarseQuadMesh& cq) {
  FeatureUnits u;
  const size_t H = 4 * static_cast<size_t>(cq.num_cells());
  u.arc.assign(H, -1), u.unit.assign(H, 0), u.along.assign(H, 0);
  for (size_t a = 0; a < t.arcs.size(); ++a) {
    if (t.traces[t.arcs[a].trace].kind != TraceKind::feature) continue;
    for (size_t k = 0; k < cq.unit_halfedge[a].size(); ++k) {
      const int h = cq.unit_halfedge[a][k];
      if (h < 0) continue;
      for (int g : {h, cq.twin[h]}) {
        if (g < 0) continue;
        u.arc[g] = static_cast<int>(a), u.unit[g] = static_cast<long>(k);
        u.along[g] = (g == h) == (cq.unit_forward[a][k] != 0);
      }
    }
  }
  return u;
}

// The point of a feature curve at coarse vertex from(e) (at_from) or to(e), where e lies on a unit
// of a feature arc: that arc's grid point, with the chart of its face -> the chart of the patch of
// cell(e). The curve may lie past strips of quantized width 0 from that patch (motorcycles
// parallel to it, their patches collapsed): the chart is carried across the arcs that e's
// transition crosses up to the curve's.
std::optional<View> feature_view(const CoarseQuadMesh& cq, const PatchFrames& fr, const Planner& planner,
                                 const FeatureUnits& fu, int e, bool at_from) {
  const int a = fu.arc[e];
  if (a < 0) return std::nullopt;
  const long kk = fu.unit[e] + ((fu.along[e] != 0) == at_from ? 0 : 1);
  Transition T;  // the chart of cell(e)'s patch -> the current one
  for (int i = cq.crossed_start[e]; i < cq.crossed_start[e + 1]; ++i) {
    const int code = cq.crossed[i], arc = code / 2;
    const bool from_left = code % 2 != 0;
    if (arc == a) {
      View v = planner.arc_point(a, kk, from_left);
      v.face_to_patch = v.face_to_patch.then(T.inverse());
      return v;
    }
    T = T.then(fr.across(arc, from_left));
  }
  return std::nullopt;
}

// A coarse edge at from(h) lies on a T-mesh feature arc.
bool feature_vertex(const CoarseQuadMesh& cq, int h) {
  int g = h;
  for (int steps = 0; steps < 64; ++steps) {  // counter-clockwise round from(h), then clockwise
    if (cq.feature_edge[g] || cq.feature_edge[CoarseQuadMesh::prev(g)]) return true;
    const int p = CoarseQuadMesh::prev(g);
    if (cq.twin[p] < 0) break;
    g = cq.twin[p];
    if (g == h) return false;
  }
  for (g = h; cq.twin[g] >= 0;) {
    g = CoarseQuadMesh::next(cq.twin[g]);
    if (cq.feature_edge[g] || cq.feature_edge[CoarseQuadMesh::prev(g)]) return true;
    if (g == h) break;
  }
  return false;
}

// The grid points of coarse vertex from(h) as one point for all patches at it (so that the
// separatrices through it meet there): the views of it from the cells round it whose patch has it
// on its boundary, and the points of the feature arcs along their edges there (feature_view),
// each with face_to_patch into the chart of the patch of cell(h); on a feature curve only those
// on one (below); *pick: the default one (an interior point of an arc, else the node seen from
// the most cells round it, then the one of smallest id). Empty when from(h) is inside the patches
// of cell(h) and of cell(hp) (the halfedge before, arriving at it) and on no feature arc.
std::vector<View> vertex_views(const QuantizedLayout& l, const Planner& planner, const FeatureUnits& fu, int h, int hp,
                               size_t* pick) {
  const CoarseQuadMesh& cq = l.cq;
  const PatchFrames& fr = l.frames;
  const long ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
  auto on_boundary = [&](int c, int k) {
    const auto& cell = cq.cells[c];
    const long I = cell.i + ci[k], J = cell.j + cj[k];
    return I == 0 || J == 0 || I == fr.wq[cell.patch] || J == fr.hq[cell.patch];
  };
  if (!on_boundary(h / 4, h % 4) && !on_boundary(hp / 4, (hp % 4 + 1) % 4) && !feature_vertex(cq, h)) return {};
  std::vector<std::pair<View, Transition>> seen;  // the views, with the chart of cell(h)'s patch -> theirs
  auto consider = [&](int g, const Transition& to_g) {
    const int c = g / 4, k = g % 4;
    // the points of feature curves along the cell's two edges at the vertex
    for (const auto& fv : {feature_view(cq, fr, planner, fu, g, true),
                           feature_view(cq, fr, planner, fu, CoarseQuadMesh::prev(g), false)})
      if (fv) seen.push_back({*fv, to_g});
    if (!on_boundary(c, k)) return;
    const auto& cell = cq.cells[c];
    seen.push_back({planner.view(cell.patch, cell.i + ci[k], cell.j + cj[k]), to_g});
  };
  // counter-clockwise round from(h), then (at the boundary) clockwise
  Transition acc;
  int g = h;
  bool closed = false;
  for (int steps = 0; steps < 64; ++steps) {
    consider(g, acc);
    const int p = CoarseQuadMesh::prev(g);
    if (cq.twin[p] < 0) break;
    acc = acc.then(cq.transition[p]);
    g = cq.twin[p];
    if (g == h) {
      closed = true;
      break;
    }
  }
  if (!closed) {
    acc = Transition{};
    g = h;
    for (int steps = 0; steps < 64 && cq.twin[g] >= 0; ++steps) {
      acc = acc.then(cq.transition[g]);
      g = CoarseQuadMesh::next(cq.twin[g]);
      consider(g, acc);
    }
  }
  if (seen.empty()) fail("coarse vertex " + std::to_string(cq.from(h)) + " is on no patch boundary: a bug, please report");
  // On a feature curve of the layout (a coarse edge at the vertex lies on a feature arc) the
  // point is one on a feature curve (at a feature node, where a curve ends, turns or branches at
  // a mesh vertex, that node): a strip of quantized width 0 beside the curve merges the points
  // across it (a motorcycle parallel to it), and every separatrix through the node, the curve's
  // own among them, must go through the crease, not beside it.
  const int v = cq.from(h);
  if (cq.vertex_feature_node[v] || feature_vertex(cq, h)) {
    const Key node{-1 - cq.vertex_singular[v], 0};
    std::vector<std::pair<View, Transition>> on;
    for (const auto& x : seen)
      if (cq.vertex_feature_node[v] ? x.first.key == node : planner.on_feature(x.first.key)) on.push_back(x);
    if (on.empty() && cq.vertex_feature_node[v])
      for (const auto& x : seen)
        if (planner.on_feature(x.first.key)) on.push_back(x);
    if (!on.empty()) seen = std::move(on);
  }
  // the point most cells round it see (their patches meet there without a strip of q = 0 in
  // between): an interior point of an arc first, then the most cells, then the smallest node id
  size_t best = 0;
  long best_count = 0;
  for (size_t i = 0; i < seen.size(); ++i) {
    const Key& k = seen[i].first.key;
    const long count = std::count_if(seen.begin(), seen.end(), [&](const auto& x) { return x.first.key == k; });
    const Key& b = seen[best].first.key;
    const bool better = i == 0 || (k.first >= 0 && b.first < 0) ||
                        ((k.first >= 0) == (b.first >= 0) && (count > best_count || (count == best_count && k.first > b.first)));
    if (better) best = i, best_count = count;
  }
  // one view per point (the first round from(h))
  std::vector<View> out;
  for (size_t i = 0; i < seen.size(); ++i) {
    if (std::any_of(out.begin(), out.end(), [&](const View& x) { return x.key == seen[i].first.key; })) continue;
    if (seen[i].first.key == seen[best].first.key) *pick = out.size();
    View v = seen[i].first;
    v.face_to_patch = v.face_to_patch.then(seen[i].second.inverse());
    out.push_back(v);
  }
  return out;
}

// The point x of a patch's chart lies on the boundary of its rectangle [0, W] x [0, H] (the grid
// points are exact on their sides; 1e-9 of the patch's size for the roundings of the transitions).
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
  std::vector<View> views;
  std::vector<Transition> to_dev;
};

}  // namespace

GridPoint chord_grid_point(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& M, int P, long I, long J) {
  const View v = Planner(t, layout, M).view(P, I, J);
  return {v.at, v.face_to_patch};
}

ChordRoutes chord_routes(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& M, const ChordChoice& how) {
  const CoarseQuadMesh& cq = layout.cq;
  const BaseComplex& bc = layout.bc;
  const PatchFrames& fr = layout.frames;
  Planner planner(t, layout, M);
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
  std::map<int, Key> choice;  // per layout node on a separatrix: its point
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    // views of coarse vertex from(h), in the chart of a cell's patch the development maps to by T
    int at_vertex = -1, arriving = -1;  // the coarse vertex of the slots being added, the halfedge to it
    // (for a layout node's candidates: whether each is on the boundary of the patches of the
    // cells arriving, hp by Tp, and leaving, h by T, whose pieces must stay in them)
    auto slot = [&](int vertex, std::vector<View> views, const Transition& T, int h = -1, int hp = -1,
                    const Transition& Tp = Transition{}) {
      slot_vertex[s].push_back(at_vertex);
      slot_arriving[s].push_back(arriving);
      Slot x;
      NodePassage p;
      p.node = vertex;
      for (const View& v : views) {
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
        std::vector<View> views = vertex_views(layout, planner, fu, h, hp, &pick);
        if (views.empty()) return;
        if (how.turns && views.size() == 2)  // the points between two across a strip (strip_points.h)
          for (const NodeCandidate& c : points_between(M, {views[0].key, views[0].at, views[0].face_to_patch},
                                                       {views[1].key, views[1].at, views[1].face_to_patch},
                                                       cq.from(h), M.report.grid / 2))
            views.push_back({c.key, c.at, c.face_to_chart});
        choice.emplace(cq.from(h), views[pick].key);
        slot(cq.from(h), std::move(views), T, h, hp, Tp);
        return;
      }
      // Along a feature curve, its own grid point: a strip of quantized width 0 may lie between
      // the curve and the cells on either side (a motorcycle parallel to it, 4e-4 to 5e-3 away
      // on the shared block through tmq-param --feature-angle 40), whose patch sides hold
      // points beside the crease, not on it.
      if (cq.feature_edge[h]) {
        if (auto fv = feature_view(cq, fr, planner, fu, h, true)) {
          slot(-1, {std::move(*fv)}, T);
          return;
        }
      }
      auto own = [&](int c, int k, const Transition& Tc) {
        const auto& cell = cq.cells[c];
        const long I = cell.i + ci[k], J = cell.j + cj[k];
        if (I == 0 || J == 0 || I == fr.wq[cell.patch] || J == fr.hq[cell.patch]) slot(-1, {planner.view(cell.patch, I, J)}, Tc);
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
    // A grid point on the straight line between its neighbours (the start, the end of an
    // interior separatrix) is on the route without being a waypoint: runs along an arc become
    // one piece, so that a separatrix leaves and reaches its cones along the whole of its first
    // and last straight runs (where the corner split finds mesh edges to move its ends onto).
    const Vec2 pa = paths[s].start;
    std::vector<Stop> kept;
    auto between = [](Vec2 a, Vec2 b, Vec2 c) { return orient2d(a, b, c) == 0 && dot(b - a, c - b) > 0; };
    for (size_t i = 0; i <= st.size(); ++i) {
      Vec2 next;
      if (i < st.size()) next = st[i].dev;
      else if (paths[s].end) next = *paths[s].end;
      else break;  // to the boundary: its last piece starts at its last grid point
      while (!kept.empty() && between(kept.size() > 1 ? kept[kept.size() - 2].dev : pa, kept.back().dev, next)) kept.pop_back();
      if (i < st.size()) kept.push_back(st[i]);
    }
    // A first (last) grid point more than 15 degrees off the separatrix's direction at its cone
    // (a cone merged by arcs of q = 0 with the corner of the patch it leaves into) is skipped:
    // the piece goes on to the next one, and the corner at the cone stays near its chart angle.
    auto steep = [](Vec2 dir, Vec2 d) { return !(dot(dir, d) > 0 && std::abs(cross(dir, d)) <= kSteep * dot(dir, d)); };
    const Vec2 e = direction_vector(sp.halfedges.front() % 4);
    size_t first = 0;
    while (first + 1 < kept.size() && steep(e, kept[first].dev - pa)) ++first;
    kept.erase(kept.begin(), kept.begin() + static_cast<long>(first));
    if (sp.kind == SeparatrixKind::interior) {
      const Vec2 pb = *paths[s].end;
      while (kept.size() > 1 && steep(out.end_direction[s], pb - kept.back().dev)) kept.pop_back();
    }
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
