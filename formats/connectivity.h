// Builds the corner-based halfedge connectivity of a triangle mesh
// (see formats/mesh.h for the conventions) and refuses what it cannot
// represent, naming the elements (vertex ids are 0-based, after welding;
// faces are named with their source line when known).
#pragma once
#include "formats/mesh.h"

namespace tmq {

// Input: mesh.faces (ccw), mesh.positions (for the vertex count).
// Output: Connectivity with twin, edge_of, edge_halfedge, vertex_halfedge
// (-1 for isolated vertices, which are otherwise ignored), vertex_on_boundary.
// Edge ids are numbered in order of their smallest halfedge (deterministic).
// Throws TopologyError (file = mesh.source) for:
//  * a face with a repeated vertex ("degenerate face"),
//  * an edge shared by more than 2 faces ("non-manifold edge a-b ..."),
//  * an edge used twice in the same direction ("non-orientable or
//    inconsistently oriented ..."),
//  * a vertex whose faces form more than one fan ("non-manifold vertex ...").
Connectivity build_connectivity(const TriMesh& mesh);

// Number of connected components (through shared edges) of the faces.
// Output face_component: per face its component id, numbered in order of the
// smallest face.
int face_components(const TriMesh& mesh, const Connectivity& conn,
                    std::vector<int>* face_component = nullptr);

// Boundary loops: each a list of boundary halfedges in order (following the
// boundary so that the mesh lies on the left). Loops ordered by smallest halfedge.
std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh, const Connectivity& conn);

}  // namespace tmq
