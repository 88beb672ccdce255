// Pure quad meshes and polygon meshes for the synthetic-input generator
// (tmq-gen), with the operations the families are built from:
//   build_quad_topology  halfedges, edges, valences, boundary of a quad mesh
//   subdivide_quads      every quad split n x n (edges shared, positions bilinear)
//   catmull_clark_split  any polygon mesh -> quads (centre + edge midpoints)
//   subdivide_triangles  every triangle split into f^2 (geodesic-sphere style)
// A vertex of valence k (k quad corners around it) is, in the integer-grid map
// of the quad mesh, a point of UV angle sum k*pi/2: interior k != 4 is a cone,
// boundary k != 2 a boundary corner.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "formats/geometry.h"

namespace tmq {

// A pure quad mesh. quads[q] lists 4 vertex indices counter-clockwise seen
// from outside; feature_edges are vertex pairs that are edges of the mesh.
struct QuadMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 4>> quads;
  std::vector<std::array<int, 2>> feature_edges;
  int num_vertices() const { return static_cast<int>(positions.size()); }
  int num_quads() const { return static_cast<int>(quads.size()); }
};

// A polygon mesh (faces of 3 or more vertices, counter-clockwise).
struct PolyMesh {
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> faces;
  std::vector<std::array<int, 2>> feature_edges;
};

// Connectivity of a quad mesh. Halfedge h = 4q+k runs from quads[q][k] to
// quads[q][(k+1)%4]; twin[h] is the opposite halfedge or -1 on the boundary.
// Undirected edges are numbered in order of first appearance (h ascending).
struct QuadTopology {
  std::vector<int> twin;           // 4 * #quads
  std::vector<int> edge_of;        // 4 * #quads: undirected edge id
  std::vector<int> edge_halfedge;  // per edge: its first halfedge
  std::vector<int> valence;        // per vertex: number of quad corners at it
  std::vector<char> on_boundary;   // per vertex: incident to a boundary edge
  int num_boundary_edges = 0;
  int num_boundary_loops = 0;
  int num_used_vertices = 0;       // vertices with valence > 0
  int num_edges() const { return static_cast<int>(edge_halfedge.size()); }
  // V - E + F over used vertices.
  int euler_characteristic() const;
};

// Builds the connectivity. Throws AlgorithmError (this is generator-internal
// data, so a defect is a bug) for a degenerate quad (repeated vertex), an
// edge used twice in the same direction (inconsistent orientation), an edge
// with more than two quads, or a vertex whose quads form more than one fan.
QuadTopology build_quad_topology(const QuadMesh& mesh);

// Cone / corner histograms of a quad mesh: valence -> number of vertices,
// interior (valence != 4) and boundary (valence != 2) separately.
struct ValenceHistogram {
  std::map<int, int> interior_cones;     // valence -> count, valence != 4
  std::map<int, int> boundary_corners;   // valence -> count, valence != 2
  // Sum over interior vertices of (4 - valence) plus over boundary vertices of
  // (2 - valence): equals 4 * Euler characteristic (Poincare-Hopf / Gauss-Bonnet
  // of the integer-grid map, in quarter turns).
  int index_sum = 0;
};
ValenceHistogram valence_histogram(const QuadTopology& topo);

// Splits every quad into n x n quads (n >= 1). Edge vertices are shared between
// neighbouring quads; positions are linear on edges, bilinear inside. Original
// vertices keep their indices; feature edges are split along.
QuadMesh subdivide_quads(const QuadMesh& mesh, int n);

// One Catmull-Clark-style split without smoothing: every k-gon becomes k quads
// (vertex, next edge midpoint, face centre, previous edge midpoint). New
// vertices: original ones first (same indices), then one per edge (midpoint, in
// order of first appearance), then one per face (centroid). Valences: original
// vertices keep theirs, edge midpoints get 4 (2 on the boundary), a k-gon's
// centre gets k. Feature edges are split at their midpoints.
QuadMesh catmull_clark_split(const PolyMesh& mesh);

// Splits every triangle of a triangle mesh into f x f triangles (f >= 1),
// sharing edge vertices; positions linear. Throws AlgorithmError for a face
// that is not a triangle.
PolyMesh subdivide_triangles(const PolyMesh& mesh, int f);

// Moves every vertex radially onto the sphere of radius `radius` about 0.
void project_to_sphere(std::vector<Vec3>& positions, double radius = 1.0);

}  // namespace tmq
