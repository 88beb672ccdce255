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
//
// Fold blocks (tmq-embed's quads at an interior layout node of valence 1, which
// no quad vertex can have): an interior vertex c with 2 quads, both of which
// have an interior vertex w with 3 quads, at one of the given positions (the
// layout's interior nodes of valence 1, within 1e-9 of the mesh's size) is
// counted as that node: c and w are not irregular vertices on their own, one
// irregular vertex for the pair, and its separatrices are the edge lines from
// c other than c-w (the one separatrix of the node). Lines arriving at c or w
// stop there.
#pragma once
#include <string>
#include <vector>

#include "tools/metrics/quad_quality.h"

namespace tmq {

struct QuadBaseComplex {
  bool manifold = true;          // every edge in at most two quads, consistently oriented
  std::string problem;           // why not, naming the face (when !manifold)
  long quads = 0;
  long irregular_vertices = 0;   // interior valence != 4 plus boundary valence != 2 (in quads); a fold
                                 // block's pair of vertices counts once
  long fold_blocks = 0;          // valence-2/valence-3 pairs counted as a node of valence 1 (see above)
  long separatrix_edges = 0;
  long patches = 0;              // the base complex's patch count
  std::vector<int> face_patch;   // per face: its patch (faces other than quads: -1)
};

// Faces that are not quads are ignored (counted as not part of any patch).
// Vertices are taken by index, as the OBJ gives them. valence1_nodes: the
// positions of the layout's interior nodes of valence 1 (none: no fold block is
// recognised).
QuadBaseComplex quad_base_complex(const PolygonMesh& mesh, const std::vector<Vec3>& valence1_nodes = {});

}  // namespace tmq
