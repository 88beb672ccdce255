// Mends inverted quads of a sampled quad mesh by moving their corners on the
// surface (a local untangling in the patch maps). Where the input surface
// creases or folds sharply under a quad (a crease that no layout arc follows
// cuts a corner off the quad: folded by 145 degrees that corner's scaled
// Jacobian is negative at any resolution), moving the corner onto the crease,
// or off it, makes the quad valid; refining the grid does not.
//
// A sample inside a patch moves in the patch's rectangle and is placed on the
// surface by the patch's map (patch_param.h), so it stays on the surface and in
// its patch; a sample inside an arc slides along the arc's polyline (by its
// parametric arc length fraction, strictly between its neighbours on the arc),
// shared by both patches of the arc; nodes never move. The connectivity, the
// patch grids (W k x H k per patch) and so the layout and the quad mesh's base
// complex are unchanged. A move is taken only when it raises the minimum scaled
// Jacobian over the vertex's quads (the check of quad_sampling.h, unchanged) and
// every one of them stays a strictly convex quad in its patch's rectangle (so
// the grid in every rectangle stays a valid, non-overlapping quad grid).
//
// Candidates per vertex: points on circles of radius 0.08 .. 0.45 grid steps in
// 16 directions, and the points of the patch map's vertices and edges (the
// creases of the input are among them) within half a grid step; along an arc,
// fractions of the gaps to its neighbours and the arc's own vertices.
#pragma once
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/patch_param.h"
#include "tools/embed/quad_sampling.h"

namespace tmq::embed {

// The most sweeps over the inverted quads (each tries every corner of each).
constexpr int kMaxMendPasses = 12;

struct MendStats {
  int inverted_before = 0;  // quads with minimum scaled Jacobian <= 0 as sampled (not the cells of fold
                            // blocks, q.fold_cell, which it leaves: fold_block.h replaces them)
  int moved_vertices = 0;   // moves taken (a vertex may move more than once)
  int passes = 0;
};

// Updates q.positions, q.min_scaled_jacobian, q.worst_corner and q.bend of the
// quads it changes. Deterministic (quads and candidates in a fixed order).
MendStats mend_quads(QuadMesh& q, const SeamlessMesh& mesh, const Layout& layout, const SplitMesh& split,
                     const SplitCharts& charts, const std::vector<PatchParam>& params);

}  // namespace tmq::embed
