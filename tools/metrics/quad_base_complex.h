// The base complex of a pure quad mesh, from the quads alone: an independent
// count of a layout's patches. tmq-embed's quad mesh samples every layout patch
// as a regular grid, so its base complex (the patches between the separatrices
// traced along edge lines from every irregular vertex, and the boundary) must
// have exactly the layout's #P; this count uses nothing but the OBJ's faces.
//
// Irregular vertex: interior with a number of quads other than 4, boundary
// with a number other than 2. From each of them every edge line is walked
// straight on (at a regular interior vertex: the edge opposite the one it came
// by) until it reaches an irregular or boundary vertex; boundary edges are
// separatrix edges too. Patches are the groups of quads joined across edges
// that are not separatrix edges.
#pragma once
#include <string>
#include <vector>

#include "tools/metrics/quad_quality.h"

namespace tmq {

struct QuadBaseComplex {
  bool manifold = true;          // every edge in at most two quads, consistently oriented
  std::string problem;           // why not, naming the face (when !manifold)
  long quads = 0;
  long irregular_vertices = 0;   // interior valence != 4 plus boundary valence != 2 (in quads)
  long separatrix_edges = 0;
  long patches = 0;              // the base complex's patch count
  std::vector<int> face_patch;   // per face: its patch (faces other than quads: -1)
};

// Faces that are not quads are ignored (counted as not part of any patch).
// Vertices are taken by index, as the OBJ gives them.
QuadBaseComplex quad_base_complex(const PolygonMesh& mesh);

}  // namespace tmq
