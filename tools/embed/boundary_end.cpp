#include "tools/embed/boundary_end.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

struct SideEnd {
  long qpos = 0;      // quantized offset of the end along the side
  Vec2 corner, w;     // the side's start corner and unit direction, in the development
};

}  // namespace

std::vector<ArcEndPlace> place_arc_ends(double from, double to, const std::vector<double>& iso) {
  const size_t n = iso.size();
  std::vector<ArcEndPlace> r(n);
  // kept: the iso-line ends inside the arc, increasing along it
  double last = from;
  for (size_t i = 0; i < n; ++i) {
    r[i].offset = iso[i];
    if (iso[i] > last && iso[i] < to) last = iso[i];
    else r[i].moved = true;
  }
  // the others, per gap between kept ends: in order, each within its own part of the gap
  for (size_t i = 0; i < n;) {
    if (!r[i].moved) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < n && r[j].moved) ++j;
    const double lo = i > 0 ? r[i - 1].offset : from, hi = j < n ? r[j].offset : to;
    const double part = (hi - lo) / static_cast<double>(j - i + 1);
    for (size_t x = i; x < j; ++x) {
      const double at = lo + part * static_cast<double>(x - i + 1);
      r[x].offset = std::clamp(iso[x], at - part / 4, at + part / 4);
    }
    i = j;
  }
  return r;
}

std::vector<BoundaryEnd> boundary_ends(const TMesh& t, const PatchFrames& f, const CoarseQuadMesh& cq,
                                       const BaseComplex& bc) {
  const int S = static_cast<int>(bc.separatrices.size());
  std::vector<BoundaryEnd> r(S);
  std::vector<SideEnd> se(S);
  std::map<int, std::vector<std::pair<long, int>>> on_arc;  // arc -> (qpos, separatrix)
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    if (sp.kind != SeparatrixKind::to_boundary) continue;
    const int h1 = sp.halfedges.front(), hb = CoarseQuadMesh::next(sp.halfedges.back());
    if (cq.twin[hb] >= 0)
      throw AlgorithmError("separatrix " + std::to_string(s) +
                           " ends on the boundary but not on a boundary edge of the coarse quad mesh (a bug, please report)");
    Transition T;  // the start's cell chart -> the last cell's chart
    for (size_t i = 0; i + 1 < sp.halfedges.size(); ++i)
      T = T.then(cq.transition[CoarseQuadMesh::next(sp.halfedges[i])]);
    const Transition back = T.inverse();
    const CoarseQuadMesh::Cell& cell = cq.cells[hb / 4];
    const TPatch& P = t.patches[cell.patch];
    const int k = hb % 4;  // hb runs along side k of the patch, from the end
    const long wq = f.wq[cell.patch], hq = f.hq[cell.patch];
    SideEnd& e = se[s];
    e.qpos = k == 0 ? cell.i : k == 1 ? cell.j : k == 2 ? wq - (cell.i + 1) : hq - (cell.j + 1);
    e.corner = back.apply(patch_corner(P, k));
    e.w = back.apply_vector(direction_vector(k));
    const Vec2 start = cq.singular_position[h1], dir = direction_vector(h1 % 4);
    BoundaryEnd& b = r[s];
    // the iso-line through the start meets the side's line at offset p: cross(dir, corner + p w - start) = 0
    b.iso_offset = b.offset = -cross(dir, e.corner - start) / cross(dir, e.w);
    b.end = e.corner + b.offset * e.w;
    long q0 = 0;
    double p0 = 0;
    for (const HalfArc& h : P.sides[k]) {
      const TArc& a = t.arcs[h.arc];
      if (e.qpos > q0 && e.qpos < q0 + a.q) {
        b.arc = h.arc;
        b.arc_from = p0;
        b.arc_to = p0 + a.length;
        on_arc[h.arc].push_back({e.qpos, s});
        break;
      }
      q0 += a.q;
      p0 += a.length;
    }
  }
  for (auto& [arc, ends] : on_arc) {
    std::sort(ends.begin(), ends.end());
    const double from = r[ends.front().second].arc_from, to = r[ends.front().second].arc_to;
    if (!(to > from)) continue;  // an arc of parametric length 0: the iso-lines as they are
    std::vector<double> iso;
    for (const auto& e : ends) iso.push_back(r[e.second].iso_offset);
    const std::vector<ArcEndPlace> place = place_arc_ends(from, to, iso);
    for (size_t x = 0; x < ends.size(); ++x) {
      if (!place[x].moved) continue;
      BoundaryEnd& b = r[ends[x].second];
      b.offset = place[x].offset;
      b.end = se[ends[x].second].corner + b.offset * se[ends[x].second].w;
      b.moved = true;
    }
  }
  return r;
}

}  // namespace tmq::embed
