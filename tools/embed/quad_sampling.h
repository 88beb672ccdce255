// The layout-aligned quad mesh: a regular grid of k x k quads per unit of the
// quantization in every patch (W*k x H*k quads), sampled through the patch's
// map onto its rectangle. Samples on arcs are taken on the arc's polyline by
// 3D arc length, so neighbouring patches share them exactly; nodes are shared.
// Also the quality figures: scaled Jacobian per quad corner in 3D (against the
// surface normal of the triangle the sample lies in).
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
  std::vector<double> min_scaled_jacobian;  // per quad: min over its 4 corners
};

// k: samples per unit of the quantization (>= 1).
int resolution_for_quads(const Layout& layout, long target_quads);
int resolution_for_edge_length(const Layout& layout, double edge_length);

// Throws AlgorithmError naming the patch when a sample falls outside its map.
QuadMesh sample_quads(const SeamlessMesh& mesh, const Layout& layout, const SplitMesh& split,
                      const std::vector<PatchParam>& params, int k);

}  // namespace tmq::embed
