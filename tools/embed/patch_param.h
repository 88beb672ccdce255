// Maps every layout patch (its triangles in the split mesh) onto its W x H
// rectangle with the input's seamless parametrization as the geometry:
//  * every triangle of the split mesh lies in one input face, so it has exact
//    positions in that face's chart (split_charts); angles and lengths there do
//    not depend on the chart (the transitions are rigid);
//  * the boundary is fixed on the rectangle, each arc onto its integer segment
//    of the side by its parametric (UV) arc length (shared by both patches of
//    the arc and by the quad sampling, so the samples on an arc match the map);
//  * the interior solves the mean-value (Floater) system with the weights
//    computed in the charts: positive, so the map is injective for the convex
//    boundary (Floater 2003), and since every interior vertex of a patch is a
//    regular (flat) vertex of the parametrization the weights reproduce affine
//    maps: a patch that is a parallelogram in the chart maps affinely.
// Interior edges joining two boundary vertices are split first (else their
// triangles would be flat on a straight side). A patch that touches itself (two
// of its corners one node, or an arc with the patch on both sides, next to cones
// of valence 1 and 2) is cut along its arcs first: a vertex gets one local copy
// per sheet of the patch there.
#pragma once
#include <array>
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "tools/embed/mesh_split.h"

namespace tmq::embed {

// The split mesh in the charts of the input parametrization.
struct SplitCharts {
  // per split face, per corner: position in the chart of its input face
  std::vector<std::array<Vec2, 3>> face_uv;
  // per layout arc, per vertex of split.arc_vertices[a]: parametric arc length
  // from `from` (strictly usable: all 0, 1, 2, ... when the arc has UV length 0)
  std::vector<std::vector<double>> arc_length;
};

// Chart positions of the split vertices come from their barycentric
// coordinates (of the 3D position) in their input face; input vertices keep
// their corner UVs exactly.
SplitCharts split_charts(const SeamlessMesh& mesh, const SplitMesh& split);

struct PatchParam {
  std::vector<Vec3> pos;                 // local vertices: 3D
  std::vector<Vec2> uv;                  // local vertices: position in [0,W] x [0,H]
  std::vector<int> global;               // local vertex -> split-mesh vertex (-1: added by an edge split);
                                         // a vertex where the patch touches itself has one local vertex per sheet
  std::array<int, 4> corner_local{-1, -1, -1, -1};  // local vertex of each patch corner
  std::vector<std::array<int, 3>> tris;  // local triangles, ccw
  std::vector<int> tri_origin;           // per triangle: input face
  std::vector<std::array<Vec2, 3>> tri_chart;  // per triangle: corners in the chart of its input face
  int flipped = 0;                       // triangles with uv area <= 0 (should be 0)
  // per local vertex on the boundary: the arc it lies on (-1 inside), its index in
  // split.arc_vertices of that arc, and its place on the rectangle as a function of the
  // arc's parameter r in [0, 1] (its fraction of charts.arc_length): uv = side_base + r side_dir
  std::vector<int> side_arc, side_index;
  std::vector<Vec2> side_base, side_dir;
};

// Throws AlgorithmError naming the patch when its boundary cannot be laid on
// the rectangle (it is not one loop through its four sides) or the solve fails.
// solve_inside false: the boundary only, every vertex inside at (0, 0) (the
// local structure for quad_layout_param, which places the inside itself).
PatchParam parametrize_patch(const SplitMesh& split, const SplitCharts& charts, const Layout& layout, int patch,
                             bool solve_inside = true);

// The patch's angle at each of its corners (degrees), summed over its
// triangles at the corner's vertex: on the surface (3D) and in the charts. A
// corner above 180 degrees on the surface cannot be the corner of a convex quad.
struct CornerAngle {
  double surface = 0, chart = 0;
};
std::array<CornerAngle, 4> patch_corner_angles(const PatchParam& param, const SplitMesh& split, const LayoutPatch& patch);

}  // namespace tmq::embed
