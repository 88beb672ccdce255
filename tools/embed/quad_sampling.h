// The layout-aligned quad mesh: a regular grid of k x k quads per unit of the
// quantization in every patch (W*k x H*k quads), sampled through the patch's
// map onto its rectangle. Samples on arcs are taken on the arc's polyline by
// parametric (UV) arc length, the parametrization the patch maps fix the arc
// by (so they are exactly on the maps' boundaries), and neighbouring patches
// share them exactly; nodes are shared.
// Also the quality figures: scaled Jacobian per quad corner in 3D,
// SJ = ((e1 x e2) . n) / (|e1| |e2|), with n the quad's own normal
// unit((q2 - q0) x (q3 - q1)) (as tmq-metrics layout measures MSJ) oriented as
// the surface under the quad (the sum of the normals of the input triangles
// its four corner samples lie in): <= 0 at some corner for a non-convex or
// degenerate quad, at every corner for one turned against the surface. (The
// normal of the triangle a single corner lies in is not the quad's: a flat
// quad next to a sharp crease would count as inverted.)
#pragma once
#include <array>
#include <vector>

#include "formats/layout.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/patch_param.h"

namespace tmq::embed {

struct QuadMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 4>> quads;  // ccw seen from outside
  std::vector<int> quad_patch;
  std::vector<double> min_scaled_jacobian;  // per quad: min over its 4 corners (see above)
  std::vector<std::array<long, 2>> quad_cell;  // per quad: (i, j) in its patch's (W k) x (H k) grid
  std::vector<int> worst_corner;            // per quad: the corner (0..3) of that minimum
  std::vector<double> bend;                 // per inverted quad (else 0): largest angle (degrees) between the normals of the input faces its corners lie in
  // Where the samples lie (for mend_quads, quad_mend.h): nodes are vertices 0 .. #nodes-1, then the
  // samples inside each arc a from arc_first[a] on (j = 1 .. length*k - 1, at the fraction
  // j / (length*k) of its parametric length), then per patch p from patch_first_vertex[p] on its
  // inner grid points (i, j), 0 < i < W k, 0 < j < H k, j fastest; the quads of patch p from
  // patch_first_quad[p] on, cell (i, j) at patch_first_quad[p] + i H k + j.
  // (As sampled; write_fold_blocks, fold_block.h, clears them when it changes the mesh.)
  std::vector<long> arc_first, patch_first_vertex, patch_first_quad;
  // per quad: 1 for the cells a fold block will replace (mark_fold_cells, fold_block.h): mend_quads
  // leaves them (empty: none)
  std::vector<char> fold_cell;
  int k = 0;
};

// The check of one quad (see above): the minimum scaled Jacobian over its
// corners, oriented by the sum of its corners' input-face normals; *worst its
// corner (0..3). 0 for a quad with zero-length diagonals' cross product.
double quad_scaled_jacobian(const std::array<Vec3, 4>& corners, const std::array<Vec3, 4>& normals, int* worst = nullptr);
// The largest angle (degrees) between two of the four normals.
double normals_spread(const std::array<Vec3, 4>& normals);
// The unit normal of input face f (0 for a face of zero area): what the quad
// check orients quads by.
Vec3 face_normal(const SeamlessMesh& M, int f);
// The point at fraction t in [0, 1] of a polyline's length; acc: the
// cumulative length at each point (acc[0] = 0).
Vec3 point_along(const std::vector<Vec3>& pts, const std::vector<double>& acc, double t);

// k: samples per unit of the quantization (>= 1).
int resolution_for_quads(const Layout& layout, long target_quads);
int resolution_for_edge_length(const Layout& layout, double edge_length);

// Throws AlgorithmError naming the patch when a sample falls outside its map.
QuadMesh sample_quads(const SeamlessMesh& mesh, const Layout& layout, const SplitMesh& split, const SplitCharts& charts,
                      const std::vector<PatchParam>& params, int k);

}  // namespace tmq::embed
