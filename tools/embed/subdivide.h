// A finer mesh for the embedding: the input cut 1-to-4 at its edge midpoints
// (in 3D and in every face's chart, exactly: a midpoint of dyadic UVs is
// dyadic), the quantized T-mesh carried onto it, and the layout carried back.
// The parametrization is the same map (every child triangle lies in its
// parent's chart), so the cones, the T-mesh's charts and every separatrix's
// deviation are unchanged; only the vertices near a cone get twice as close,
// which gives the corner split (corner_split.h) room where the input's
// triangles are as large as the layout's patches.
#pragma once
#include <array>
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"

namespace tmq::embed {

struct Subdivision {
  SeamlessMesh mesh;  // the finer mesh: the input's vertices first (same ids), then one per edge
  TMesh tmesh;        // the T-mesh with its face and halfedge references on the finer mesh
  // per finer face: its parent face of the input and, per corner, that corner's
  // barycentric coordinates in the parent
  std::vector<int> parent;
  std::vector<std::array<std::array<double, 3>, 3>> corner_bary;
  int input_vertices = 0, input_faces = 0;
};

// Face 4f + k (k < 3) is the corner of parent face f at its corner k, 4f + 3
// the middle. Throws what make_seamless_mesh throws (not expected: the input
// was a valid seamless mesh).
Subdivision subdivide(const SeamlessMesh& mesh, const TMesh& t);

// A surface point on the finer mesh as one on the input (same 3D point).
SurfacePoint to_input(const Subdivision& s, const SurfacePoint& p);
// Every surface point of the layout back on the input, and its mesh counts.
void layout_to_input(const Subdivision& s, Layout& layout);

}  // namespace tmq::embed
