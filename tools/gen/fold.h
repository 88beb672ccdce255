// tmq-gen's `fold` family: a sphere with two valence-1 cones and one
// valence-2 cone, as an exact integer-grid map. It is not a quad mesh (a
// valence-1 vertex lies in a single quad corner, which needs a quad glued to
// itself), so it is built as triangles directly.
//
// Two blocks B1, B2, each the square [0, 2n]^2 of unit cells folded along its
// diagonal at the corner a = (0, 0): the sides (t, 0) and (0, t) are glued
// (transition: a quarter turn about a), so a spans pi/2 (valence 1). The
// 2 x 2 cells at a are one fan of 4 triangles from a (a cell at a would be
// glued to itself). B2 is glued to B1 along their rims, B1's (i, j) on B2's
// (j, i): the rim corner d = (2n, 2n) spans pi/2 in each, a valence-2 cone;
// every other vertex is regular. 16 n^2 - 8 triangles, Euler characteristic 2,
// cones 1:2 2:1 (index sum 3 + 3 + 2 = 8). 3D: the blocks are the two halves
// of a lens (x, y from the polar angle times 4, z = +-(1 - max(i, j) / 2n)).
#pragma once
#include "formats/mesh.h"

namespace tmq {

// n >= 1 (2n cells per block side). Per-corner UVs: each block's own square
// coordinates (B2's rim glued by quarter turns). Throws UsageError for n < 1.
TriMesh build_fold(int n);

}  // namespace tmq
