// From the embedded layout to the layout-aligned quad mesh: split the mesh
// along the arcs (mesh_split), map every patch onto its W x H rectangle
// (patch_param), sample k x k quads per unit (quad_sampling), and check that no
// quad is inverted (scaled Jacobian > 0 at every corner, in 3D).
#pragma once
#include "tools/embed/embed.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/quad_sampling.h"

namespace tmq::embed {

struct QuadOptions {
  long target_quads = 0;     // > 0: choose k for about this many quads
  double edge_length = 0;    // > 0: choose k for about this 3D edge length
  // neither: about half as many quads as the input has triangles
};

struct QuadStats {
  int k = 0;
  long quads = 0, vertices = 0, split_faces = 0;
  double msj_avg = 0, msj_min = 0;
  int flipped_triangles = 0;   // triangles of the patch maps with area <= 0 (expected 0)
  double split_ms = 0, param_ms = 0, sample_ms = 0;
};

struct QuadOutputs {
  SplitMesh split;
  QuadMesh quads;
};

// Throws AlgorithmError naming the quad and patch when a quad is inverted.
QuadOutputs make_quad_mesh(const SeamlessMesh& mesh, const EmbedResult& embedded, const QuadOptions& options,
                           QuadStats* stats = nullptr);

}  // namespace tmq::embed
