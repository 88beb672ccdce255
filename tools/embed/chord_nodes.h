// The chord route's second step (chord_route.h): the grid points a coarse
// vertex of a separatrix may take. At a layout node one point serves every
// separatrix through it (so that they meet there); the node may merge several
// grid points (T-mesh nodes joined by arcs of q = 0, the two sides of a strip
// of quantized width 0, a feature curve past such a strip): all of them are
// its candidates, each seen in the chart of one patch, with a default pick.
// The choice among them is node_points.h's (and node_turns.h's); this step
// only gathers them.
//
// Guarantees: every candidate is a grid point of a patch at the vertex (on
// that patch's boundary, chord_grid.h) or of a feature arc along a coarse edge
// there, given once, in the chart of the patch of the starting cell; on a
// feature curve only points on a feature curve (at a feature node, that node,
// where it is among them); the default is an interior point of an arc, else
// the node seen from the most cells round the vertex, then the one of
// smallest id. Throws AlgorithmError ("the chord route: ...") for a coarse
// vertex on no patch boundary.
#pragma once
#include <optional>
#include <vector>

#include "formats/tmesh.h"
#include "tools/embed/chord_grid.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/quantized_layout.h"

namespace tmq::embed {

// Per coarse halfedge on a unit of a T-mesh feature arc: the arc, the unit (0 .. q-1 from its
// `from`) and whether the halfedge runs along the arc; arc -1 elsewhere.
struct FeatureUnits {
  std::vector<int> arc;
  std::vector<long> unit;
  std::vector<char> along;
};
FeatureUnits feature_units(const TMesh& t, const CoarseQuadMesh& cq);

// The point of a feature curve at coarse vertex from(e) (at_from) or to(e), where e lies on a unit
// of a feature arc: that arc's grid point, with the chart of its face -> the chart of the patch of
// cell(e). The curve may lie past strips of quantized width 0 from that patch (motorcycles
// parallel to it, their patches collapsed): the chart is carried across the arcs that e's
// transition crosses up to the curve's. None where e is on no feature arc.
std::optional<GridView> feature_view(const CoarseQuadMesh& cq, const PatchFrames& fr, const ChordGrid& grid,
                                     const FeatureUnits& fu, int e, bool at_from);

// The grid points of coarse vertex from(h) as one point for all patches at it: the views of it
// from the cells round it whose patch has it on its boundary, and the points of the feature arcs
// along their edges there (feature_view), each with face_to_patch into the chart of the patch of
// cell(h); on a feature curve only those on one; *pick: the default one (above). Empty when
// from(h) is inside the patches of cell(h) and of cell(hp) (the halfedge before, arriving at it)
// and on no feature arc.
std::vector<GridView> vertex_views(const QuantizedLayout& l, const ChordGrid& grid, const FeatureUnits& fu, int h,
                                   int hp, size_t* pick);

}  // namespace tmq::embed
