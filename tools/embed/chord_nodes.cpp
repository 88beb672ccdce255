#include "tools/embed/chord_nodes.h"

#include <algorithm>
#include <string>
#include <utility>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError("the chord route: " + m); }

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

}  // namespace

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

std::optional<GridView> feature_view(const CoarseQuadMesh& cq, const PatchFrames& fr, const ChordGrid& grid,
                                     const FeatureUnits& fu, int e, bool at_from) {
  const int a = fu.arc[e];
  if (a < 0) return std::nullopt;
  const long kk = fu.unit[e] + ((fu.along[e] != 0) == at_from ? 0 : 1);
  Transition T;  // the chart of cell(e)'s patch -> the current one
  for (int i = cq.crossed_start[e]; i < cq.crossed_start[e + 1]; ++i) {
    const int code = cq.crossed[i], arc = code / 2;
    const bool from_left = code % 2 != 0;
    if (arc == a) {
      GridView v = grid.arc_point(a, kk, from_left);
      v.face_to_patch = v.face_to_patch.then(T.inverse());
      return v;
    }
    T = T.then(fr.across(arc, from_left));
  }
  return std::nullopt;
}

// The grid points of coarse vertex from(h) as one point for all patches at it (so that the
// separatrices through it meet there): the views of it from the cells round it whose patch has it
// on its boundary, and the points of the feature arcs along their edges there (feature_view),
// each with face_to_patch into the chart of the patch of cell(h); on a feature curve only those
// on one (below); *pick: the default one (an interior point of an arc, else the node seen from
// the most cells round it, then the one of smallest id). Empty when from(h) is inside the patches
// of cell(h) and of cell(hp) (the halfedge before, arriving at it) and on no feature arc.
std::vector<GridView> vertex_views(const QuantizedLayout& l, const ChordGrid& grid, const FeatureUnits& fu, int h,
                                   int hp, size_t* pick) {
  const CoarseQuadMesh& cq = l.cq;
  const PatchFrames& fr = l.frames;
  const long ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
  auto on_boundary = [&](int c, int k) {
    const auto& cell = cq.cells[c];
    const long I = cell.i + ci[k], J = cell.j + cj[k];
    return I == 0 || J == 0 || I == fr.wq[cell.patch] || J == fr.hq[cell.patch];
  };
  if (!on_boundary(h / 4, h % 4) && !on_boundary(hp / 4, (hp % 4 + 1) % 4) && !feature_vertex(cq, h)) return {};
  std::vector<std::pair<GridView, Transition>> seen;  // the views, with the chart of cell(h)'s patch -> theirs
  auto consider = [&](int g, const Transition& to_g) {
    const int c = g / 4, k = g % 4;
    // the points of feature curves along the cell's two edges at the vertex
    for (const auto& fv : {feature_view(cq, fr, grid, fu, g, true),
                           feature_view(cq, fr, grid, fu, CoarseQuadMesh::prev(g), false)})
      if (fv) seen.push_back({*fv, to_g});
    if (!on_boundary(c, k)) return;
    const auto& cell = cq.cells[c];
    seen.push_back({grid.view(cell.patch, cell.i + ci[k], cell.j + cj[k]), to_g});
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
    const GridKey node{-1 - cq.vertex_singular[v], 0};
    std::vector<std::pair<GridView, Transition>> on;
    for (const auto& x : seen)
      if (cq.vertex_feature_node[v] ? x.first.key == node : grid.on_feature(x.first.key)) on.push_back(x);
    if (on.empty() && cq.vertex_feature_node[v])
      for (const auto& x : seen)
        if (grid.on_feature(x.first.key)) on.push_back(x);
    if (!on.empty()) seen = std::move(on);
  }
  // the point most cells round it see (their patches meet there without a strip of q = 0 in
  // between): an interior point of an arc first, then the most cells, then the smallest node id
  size_t best = 0;
  long best_count = 0;
  for (size_t i = 0; i < seen.size(); ++i) {
    const GridKey& k = seen[i].first.key;
    const long count = std::count_if(seen.begin(), seen.end(), [&](const auto& x) { return x.first.key == k; });
    const GridKey& b = seen[best].first.key;
    const bool better = i == 0 || (k.first >= 0 && b.first < 0) ||
                        ((k.first >= 0) == (b.first >= 0) && (count > best_count || (count == best_count && k.first > b.first)));
    if (better) best = i, best_count = count;
  }
  // one view per point (the first round from(h))
  std::vector<GridView> out;
  for (size_t i = 0; i < seen.size(); ++i) {
    if (std::any_of(out.begin(), out.end(), [&](const GridView& x) { return x.key == seen[i].first.key; })) continue;
    if (seen[i].first.key == seen[best].first.key) *pick = out.size();
    GridView v = seen[i].first;
    v.face_to_patch = v.face_to_patch.then(seen[i].second.inverse());
    out.push_back(v);
  }
  return out;
}

}  // namespace tmq::embed
