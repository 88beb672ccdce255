// Sharp features and the alignment constraints they (and the boundary) put on
// the cross field.
//
// A feature edge is an interior edge whose dihedral angle (the angle between
// the normals of its two faces) exceeds a threshold, or an edge named by an
// OBJ `l` line (TriMesh::feature_edges). Boundary edges are not features but
// constrain the field the same way: the faces along them get the direction of
// that edge (its 4th power), and the edge must become an iso-line.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/frames.h"

namespace tmq {

struct FeatureOptions {
  double feature_angle_deg = 0;   // dihedral threshold in degrees; 0 = no detection
  bool use_feature_lines = true;  // take TriMesh::feature_edges (OBJ `l` lines)
};

// Output: per edge (Connectivity edge id) 1 when it is a feature edge (never
// a boundary edge: an `l` line on a boundary edge is accepted and ignored).
// Throws ParseError (with the source line when known) for an `l` pair that is
// not an edge of the mesh.
std::vector<char> detect_feature_edges(const TriMesh& mesh, const Connectivity& conn,
                                       const FaceFrames& frames, const FeatureOptions& options);

// Field constraints: per face, whether its cross field is fixed and to what.
struct FieldConstraints {
  std::vector<char> fixed;      // per face
  std::vector<double> angle;    // per face: the fixed direction (angle in the face
                                // frame; meaningful modulo pi/2), 0 when free
  std::vector<int> primary_halfedge;  // per face: the boundary / feature halfedge it
                                      // follows, -1 when free
  int num_fixed = 0;
};

// Faces with a boundary or feature edge are fixed to that edge's direction;
// a face with several such edges follows the longest (its primary edge).
FieldConstraints alignment_constraints(const TriMesh& mesh, const Connectivity& conn,
                                       const FaceFrames& frames,
                                       const std::vector<char>& edge_is_feature);

}  // namespace tmq
