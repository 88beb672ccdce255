// Step 2 of the re-parametrization route (pipeline.md, "Embedding", route 2):
// every T-mesh patch, a disk of the mesh split along the traced arcs
// (tmesh_integration.h, mesh_split.h), mapped onto a rectangle of new side
// lengths: every arc gets the length q_a + eps * l_a (q_a quantized, l_a its
// parametric length in the input), so that an arc of q = 0 becomes eps-thin
// and every patch keeps a positive area. The map is the mean-value map of
// parametrize_patch (patch_param.h) with the boundary on the convex rectangle
// and each arc's vertices placed along its side by their parametric arc
// length: bijective by construction (Floater), and seamless across arcs, since
// both patches of an arc place its vertices at the same offsets along it.
// Opposite sides of a patch have equal new lengths when the quantization is
// consistent (sums of q equal) and the input's patches are rectangles (sums
// of l equal).
#pragma once
#include <vector>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/patch_param.h"
#include "tools/embed/tmesh_integration.h"

namespace tmq::embed {

struct FaceMaps {
  TMeshOnSurface on_surface;       // the T-mesh as a layout on the input
  SplitMesh split;                 // the input split along the T-mesh's arcs
  SplitCharts charts;              // the split mesh in the input's charts
  double eps = 0;                  // the weight of the input lengths
  std::vector<double> arc_length;  // per T-mesh arc: q + eps * length
  std::vector<PatchParam> faces;   // per T-mesh patch: its map onto [0, W'] x [0, H']
};

// The default eps: the largest power of two at most 1e-3 / max(1, the largest
// perimeter of a patch in the input), so that eps times any input length along
// a patch side stays below a thousandth of the smallest nonzero q (1).
double default_eps(const TMesh& t);

// eps <= 0: default_eps(t). Throws AlgorithmError naming the element when the
// T-mesh is not quantized, the integration or split fails, a face map has a
// triangle of area <= 0 (not expected: the map is bijective in exact
// arithmetic; it would be rounding in a sliver), or the maps are not seamless:
// a patch of width 0 (no faces) between two coinciding traces whose arcs are
// quantized differently along it (a node of one at another offset than on the
// other) would need that strip to shear, and it has no area to do so.
// Measured: tmq-gen cones at alpha 45 (the cube, icosa and box at 15 and 45 are
// seamless).
FaceMaps map_tmesh_faces(const TMesh& t, const SeamlessMesh& mesh, double eps = 0);

}  // namespace tmq::embed
