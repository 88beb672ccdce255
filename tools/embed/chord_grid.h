// The chord route's first step (chord_route.h): where its grid points are on
// the input. A grid point of a T-mesh patch's side is a node of the T-mesh (of
// a run of nodes joined by arcs of q = 0, the one of smallest id) or the point
// k * l / q along an arc of parametric length l quantized to q (k = 1 ..
// q - 1), moved onto the sanitization grid along the arc (at most a quarter
// grid step), so that every chart carries it exactly. Each is given as a point
// of the input (a face and a position in its chart) with the chart of that face
// -> the chart of the patch it is seen from.
//
// Guarantees: a point inside an arc is found from the arc alone, so the
// patches on both sides of the arc see it in the same face at the same
// position (a node is located along one of the half-arcs at it). A point
// inside a boundary or feature arc lies on one of the arc's mesh edges (an
// iso-line of its face's chart), exact in that face's chart, or at a mesh
// vertex of it; one inside a motorcycle arc lies in a face of positive area
// along the arc's path. Throws AlgorithmError ("the chord route: ...") naming
// the arc where an arc of parametric length 0 with q > 0 has no room for its
// grid points, and where a point lies on no face or mesh edge of its arc.
#pragma once
#include <vector>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/node_points.h"
#include "tools/embed/point_insertion.h"
#include "tools/embed/quantized_layout.h"

namespace tmq::embed {

// A grid point seen from a patch: its key (node n as (-1 - n, 0), the point k units along arc a
// from its `from` as (a, k)), where it is on the input and the chart of that face -> the patch's.
struct GridView {
  GridKey key;
  FacePoint at;
  Transition face_to_patch;
};

class ChordGrid {
 public:
  // Throws AlgorithmError when the mesh has no sanitization grid.
  ChordGrid(const TMesh& t, const QuantizedLayout& l, const SeamlessMesh& M);

  // The grid point lies on a feature curve: a point inside a feature arc, or a node on one.
  bool on_feature(const GridKey& k) const;

  // The grid point (I, J) of patch P (on its boundary, in its quantized grid: 0 <= I <= wq[P],
  // 0 <= J <= hq[P]) seen from P.
  GridView view(int P, long I, long J) const;

  // Grid point kk (0 .. q) of arc a, with the chart of its face -> the chart of the patch on the
  // arc's left (from_left) or right.
  GridView arc_point(int a, long kk, bool from_left) const;

 private:
  // The distance along arc a from its `from` of its grid point kk (0 < kk < q), on the grid;
  // `why` ends the message of the refusal where the arc has no room for it.
  double grid_offset(int a, long kk, const char* why) const;
  // The point at distance o along the arc of half-arc ha (a side of a patch), from the arc's `from`.
  GridView located(const HalfArc& ha, GridKey key, double o) const;
  GridView located_on_edges(const HalfArc& ha, GridKey key, double o) const;

  const TMesh& t_;
  const PatchFrames& fr_;
  const SeamlessMesh& M_;
  double step_;
  std::vector<char> feature_node_;  // per T-mesh node: an end of a feature arc
};

// The grid point (I, J) on the boundary of patch P (in its quantized grid: 0 <= I <= wq[P],
// 0 <= J <= hq[P], on a side) as the chord route places it: a point of the input and the chart
// of its face -> the chart of P. Throws AlgorithmError as chord_routes does.
struct GridPoint {
  FacePoint at;
  Transition face_to_patch;
};
GridPoint chord_grid_point(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& mesh, int P, long I, long J);

}  // namespace tmq::embed
