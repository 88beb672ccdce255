// Maps every layout patch (its triangles in the split mesh) onto its W x H
// rectangle: the boundary is fixed on the rectangle (each arc by 3D arc length
// onto its integer segment of the side), the interior solves the mean-value
// (Floater) Laplace system, which is injective for a convex boundary. Interior
// edges joining two boundary vertices are split first (else their triangles
// would be flat on a straight side).
#pragma once
#include <array>
#include <vector>

#include "formats/layout.h"
#include "tools/embed/mesh_split.h"

namespace tmq::embed {

struct PatchParam {
  std::vector<Vec3> pos;                 // local vertices: 3D
  std::vector<Vec2> uv;                  // local vertices: position in [0,W] x [0,H]
  std::vector<int> global;               // local vertex -> split-mesh vertex (-1: added by an edge split)
  std::vector<std::array<int, 3>> tris;  // local triangles, ccw
  std::vector<int> tri_origin;           // per triangle: input face
  int flipped = 0;                       // triangles with uv area <= 0 (should be 0)
};

// Throws AlgorithmError naming the patch when its boundary cannot be laid on
// the rectangle (it is not one loop through its four sides) or the solve fails.
PatchParam parametrize_patch(const SplitMesh& split, const Layout& layout, int patch);

}  // namespace tmq::embed
