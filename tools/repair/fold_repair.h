// Local repair of folded UV triangles in a seamless parametrization
// (tmq-repair; formats/FORMATS.md, "tmq-repair").
//
// Every group of folded triangles (signed UV area < 0, exact; groups are the
// components of folded faces that share a vertex) is repaired in a region
// around it, grown ring by ring until a fold-free solution exists:
//   1. region: the faces within k vertex rings of the group (k = 1, 2, ...);
//      its free vertices are those whose whole fan lies in it, except cones,
//      boundary vertices and vertices on feature curves (kept where they are);
//      a vertex that only looks like a cone because a fold spoils its angle
//      sum (the transitions around it turn by 0) is free;
//   2. solve: every free vertex becomes the mean-value combination (positive
//      weights of the 3D triangles, Floater) of its neighbours, each neighbour
//      taken in the vertex's own chart through the input's transitions, so
//      cones, transitions and seams are kept exactly;
//   3. where that leaves a triangle folded (mean-value placement is a Tutte
//      map: bijective only for a disk with a convex boundary and no cone
//      inside), the region is untangled from its folded start (untangle.h:
//      lifted content, then a fold-free smoothing), each triangle's corners in
//      one chart through the transitions, so a cone inside is a fixed vertex
//      with holonomy; a free vertex without holonomy must end up spanning 2 pi
//      (not 4 pi: no new cone);
//   4. accept when every triangle of the region has a positive signed area
//      (exact predicate), else grow the region.
// Cones stay where the transitions put them (the fixed point of the rotation
// around them): moving one would change the translations of every seam it
// ends, far outside the region. Their valence may change by a multiple of 4
// (a fold that wrapped a valence-5 cone's fan to pi/2 is unwrapped): the
// report lists the cones of each region with their valence after.
// Outside the regions nothing changes. A group that no region up to max_rings
// / max_region_faces repairs is reported as not repairable locally, with its
// faces and the cones kept fixed in its last region.
#pragma once
#include <string>
#include <vector>

#include "formats/seamless.h"
#include "tools/repair/realign.h"
#include "tools/repair/untangle.h"

namespace tmq::repair {

struct RepairOptions {
  int min_rings = 1;              // smallest k tried
  int max_rings = 24;             // largest k tried
  int max_region_faces = 20000;   // largest region tried (faces)
  UntangleOptions untangle;       // where mean-value placement leaves a fold
  bool align = true;              // re-align a boundary that is not on iso-lines first
                                  // (realign.h; repair_run.h), else refuse it
  RealignOptions realign;
};

// One repaired region.
struct RegionReport {
  std::vector<int> folded_faces;  // the folds it removed (face ids)
  int rings = 0;                  // k of the region that worked
  int faces_changed = 0;          // faces of the region (their corners may move)
  int vertices_moved = 0;         // interior vertices re-placed
  double max_uv_change = 0;       // largest |new - old| over its corners (UV units)
  double angle_distortion_before = 0;  // mean |UV angle - 3D angle| over its corners, degrees
  double angle_distortion_after = 0;
  bool untangled = false;         // placed by the untangler (untangle.h), not by mean-value weights
  int untangle_iterations = 0;    // its L-BFGS iterations: untangling (TLC)
  int smooth_iterations = 0;      // and smoothing
  std::vector<int> cones_inside;  // cones in the region (kept fixed), ascending
  std::vector<int> cone_valence_before;  // their valence (UV angle sum / (pi/2)) in the input
  std::vector<int> cone_valence_after;   // and after the repair
  double ms = 0;                  // time of the attempt that worked
};

// A group that could not be repaired locally.
struct RepairFailure {
  std::vector<int> folded_faces;
  std::string reason;  // what stopped it, with element ids, and what to do
};

struct RepairResult {
  std::vector<Vec2> uvs;  // per corner (3 x #faces): the repaired UVs
  std::vector<RegionReport> regions;
  std::vector<RepairFailure> failures;
  int folded_before = 0;  // faces with signed UV area < 0 in the input
};

// Repairs the folds of M (built with allow_folds). `input_uvs` are the corner
// UVs as read (before sanitization, same corner order as M.mesh): corners that
// no region moves keep them exactly.
RepairResult repair_folds(const SeamlessMesh& M, const std::vector<Vec2>& input_uvs,
                          const RepairOptions& options = {});

}  // namespace tmq::repair
