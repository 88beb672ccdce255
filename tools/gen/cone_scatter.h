// The `cones` family of tmq-gen: a torus quad grid with many cones spread over
// it, for benches at the scale of the paper's largest models (BRAIN: 3.7k
// cones). The grid is n x tube(n) blocks of 7 x 7 quads (tube(n) = max(1, n/2)
// blocks around the tube); in every block one edge between two quads is
// rotated (the hexagon of the two quads is re-split along another diagonal),
// which turns the edge's two end points into valence-3 cones and two corners
// of the hexagon into valence-5 cones: 4 cones per block, 2 of each valence.
// The block, the edge (horizontal or vertical, at an interior position that
// keeps every cone at least two edges from the next block's) and the
// direction of the rotation are drawn from SplitMix64 with a fixed seed, so
// the mesh is a function of n alone. Vertices near a rotation are relaxed
// (Laplacian smoothing in the grid's plane, then mapped onto the torus), and
// each new quad starts at the hexagon corner that was straight, so that no
// triangle of the split (a,b,c),(a,c,d) is degenerate in 3D.
#pragma once
#include "tools/gen/quad_mesh.h"

namespace tmq {

// Quads of a block side, and blocks around the tube for n blocks around the ring.
constexpr int kConeScatterBlock = 7;
int cone_scatter_tube(int n);

// n >= 1 blocks around the ring. Cones: 2 n tube(n) of valence 3 and as many
// of valence 5; 49 n tube(n) quads.
QuadMesh cone_scatter_torus(int n);

}  // namespace tmq
