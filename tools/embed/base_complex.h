// The base complex of the coarse quad mesh: the conforming quad layout,
// combinatorially. Separatrices are walked along grid lines from every
// irregular vertex (cones, boundary corners) until they reach another one or
// the boundary; boundary loops are separatrices too. Layout nodes are the
// irregular vertices, the crossings of separatrices and the points where a
// separatrix meets the boundary; arcs are the pieces of separatrices between
// consecutive nodes; patches are the connected groups of cells between them,
// each checked to be a W x H rectangle (a disk with four corners).
#pragma once
#include <vector>

#include "formats/layout.h"
#include "tools/embed/coarse_quad_mesh.h"

namespace tmq::embed {

struct BaseSeparatrix {
  SeparatrixKind kind = SeparatrixKind::interior;
  std::vector<int> halfedges;   // coarse halfedges in order (cells on their left)
  int from = -1, to = -1;       // coarse vertices (equal for a closed boundary loop)
  bool closed = false;
};

struct BaseComplex {
  std::vector<BaseSeparatrix> separatrices;
  std::vector<int> halfedge_separatrix;   // per coarse halfedge (both of an edge): separatrix or -1
  std::vector<int> halfedge_position;     // index in its separatrix's list (for the twin: same index)
  std::vector<int> vertex_node;           // coarse vertex -> layout node or -1
  std::vector<int> node_vertex;           // layout node -> coarse vertex
  std::vector<LayoutNodeKind> node_kind;
  std::vector<int> node_valence;
  struct Arc {
    int from = -1, to = -1;    // layout nodes
    int separatrix = -1;
    int first = 0, count = 0;  // halfedges [first, first+count) of the separatrix
  };
  std::vector<Arc> arcs;
  std::vector<std::vector<int>> separatrix_arcs;  // per separatrix: its arcs in order
  std::vector<int> halfedge_arc;        // per coarse halfedge on a separatrix: layout arc, else -1
  std::vector<char> halfedge_arc_forward;
  std::vector<LayoutPatch> patches;     // W x H, corners, sides (half-arcs)
  std::vector<int> cell_patch;          // per cell
  std::vector<std::vector<int>> patch_boundary;  // per patch: its boundary halfedges ccw from corner 0
};

// Throws AlgorithmError naming the element when a patch is not a W x H
// rectangle (a disk with four corners) or a boundary loop has no node.
BaseComplex build_base_complex(const CoarseQuadMesh& m);

}  // namespace tmq::embed
