// The cut graph that opens a mesh into a disk (step 4 of the seamless-param
// recipe), its chains, and the cut mesh's vertices ("wedges").
//
// Dual spanning tree: breadth-first over faces from face 0, neighbours in
// halfedge order (deterministic). Cut = interior edges the tree does not
// cross; then every cut edge dangling at a vertex that is neither a cone nor
// on the boundary is removed, repeatedly. Cutting along the rest leaves a disk.
#pragma once
#include <vector>

#include "formats/mesh.h"

namespace tmq {

struct CutChain {
  // Halfedges along the chain in order; each runs in the chain's direction and
  // lies in the chain's left face ("left side" is face(halfedge)).
  std::vector<int> halfedges;
};

struct CutGraph {
  std::vector<int> face_order;      // faces in breadth-first order (root first)
  std::vector<int> parent_halfedge; // per face: its halfedge across which the tree
                                    // reaches it from its parent (-1 at the root)
  std::vector<char> edge_is_cut;    // per edge
  std::vector<int> cut_degree;      // per vertex: number of cut edges at it
  int num_cut_edges = 0;
  // Chains: maximal paths of cut edges whose inner vertices are interior,
  // regular (not cones) and of cut degree 2.
  std::vector<CutChain> chains;
  std::vector<int> edge_chain;      // per edge: its chain, -1 if not cut
  std::vector<int> edge_chain_halfedge;  // per edge: its halfedge oriented along its chain
};

// Input: one connected mesh, its connectivity, per vertex whether it is a cone.
CutGraph compute_cut_graph(const TriMesh& mesh, const Connectivity& conn,
                           const std::vector<char>& is_cone);

// The vertices of the cut mesh: around each vertex the corners between two
// consecutive cut (or boundary) edges form one wedge.
struct Wedges {
  std::vector<int> corner_wedge;  // per corner (= per halfedge 3f+k)
  std::vector<int> wedge_vertex;  // per wedge: its mesh vertex
  std::vector<int> wedge_corner;  // per wedge: its first corner in fan order
  int count() const { return static_cast<int>(wedge_vertex.size()); }
};

// Wedges are numbered by vertex, then counter-clockwise around the vertex,
// starting after a cut edge (interior vertex) or at the boundary.
Wedges compute_wedges(const TriMesh& mesh, const Connectivity& conn, const CutGraph& cut);

// Euler characteristic of the cut mesh (1 for a disk): wedges - edges + faces,
// a cut edge counting twice. Throws AlgorithmError when it is not 1.
void check_cut_mesh_is_disk(const TriMesh& mesh, const Connectivity& conn, const CutGraph& cut,
                            const Wedges& wedges);

// The outgoing halfedges of vertex v in counter-clockwise order, starting at
// conn.vertex_halfedge[v] (for a boundary vertex its outgoing boundary halfedge).
std::vector<int> vertex_fan(const Connectivity& conn, int v);

}  // namespace tmq
