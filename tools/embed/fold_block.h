// The quads at an interior node of valence 1 (a cone whose one separatrix
// leaves it and comes back to it, `tmq-gen fold`). The patch corner there has
// its two sides on one arc, glued: the grid's corner cell has its two edges at
// the cone on one quad edge, a quad folded onto itself (scaled Jacobian 0 at the
// cone in every embedding, at every resolution). No quad mesh has a vertex of
// valence 1 without such a quad, but one conforming to the layout exists: the
// fold block.
//
// In the corner's own frame (a along the side leaving the corner, b along the
// side arriving at it reversed, both in grid steps; counter-clockwise as the
// patch's rectangle), the corner's 2 x 2 cells have the boundary
// A = (2,0) = (0,2), B = (2,1), C = (2,2), D = (1,2) (the separatrix c-A-...
// on the glued sides) and the inner vertices c = (0,0) (the node),
// p = (1,0) = (0,1) and q = (1,1). The block replaces those 4 cells by 3 quads
// round one new vertex w at the image of (4/3, 4/3) under the patch's map:
//   (c, A, B, w)   in place of cell (1, 0),
//   (D, A, c, w)   in place of cell (0, 1),
//   (B, C, D, w)   in place of cell (1, 1),
// and drops cell (0, 0), p and q. Then c has 2 quads (two corners of about 45
// degrees on the surface), w has 3; the block's boundary is unchanged (no
// T-junction) and the separatrix from c stays a path of quad edges (c-A, one
// edge across 2 grid steps). Every quad of the block is checked in 3D as the
// others are (quad_sampling.h). It needs 2 grid steps along both sides of the
// corner (fold_min_resolution).
#pragma once
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "tools/embed/patch_param.h"
#include "tools/embed/quad_sampling.h"

namespace tmq::embed {

struct FoldCorner {
  int patch = -1, corner = -1;  // the patch and its corner (0..3) at the node
  int node = -1;                // the layout node: a cone of valence 1
};

// Every patch corner at a cone of valence 1 whose two sides there are one arc
// (its last half-arc arriving and first leaving, in opposite directions), by
// patch then corner.
std::vector<FoldCorner> find_fold_corners(const Layout& layout);

// The least resolution (grid steps per unit) at which every fold block fits in
// its patch, apart from the other's in the same patch: 2, or more for a patch with
// two fold corners less than 4 steps apart; 1 when there is no fold corner.
int fold_min_resolution(const Layout& layout, const std::vector<FoldCorner>& folds);

// The grid cells (i, j) of a fold corner's block, as its own frame numbers them:
// cell (a, b) of the corner's frame, a, b in {0, 1}.
std::array<long, 2> fold_cell(const LayoutPatch& patch, int corner, int k, int a, int b);

// Marks q.fold_cell for the 4 cells of every fold block (mend_quads leaves them).
void mark_fold_cells(QuadMesh& q, const Layout& layout, const std::vector<FoldCorner>& folds);

// Writes the fold blocks into a quad mesh sampled by sample_quads (and mended):
// the quads and vertices as above, the quality figures of the 3 new quads
// (their quad_cell: the cell each replaces), p and q removed and the vertices
// renumbered. Clears q's grid numbering (arc_first, patch_first_vertex,
// patch_first_quad, fold_cell): it no longer describes the mesh. Throws
// AlgorithmError (internal) when a block's corner is not glued as found.
// Returns the number of blocks written.
int write_fold_blocks(QuadMesh& q, const SeamlessMesh& mesh, const Layout& layout, const std::vector<PatchParam>& params,
                      const std::vector<FoldCorner>& folds);

}  // namespace tmq::embed
