// Per-face tangent frames of a triangle mesh and the discrete Levi-Civita
// transport between neighbouring faces (step 1 of the seamless-param recipe,
// /work/shared/design/seamless-param.md).
//
// A tangent vector of face f is written as a complex number / an angle in the
// face's orthonormal frame (e1 along the edge from corner 0 to corner 1,
// e2 = n x e1). Crossing an interior halfedge h from f = face(h) to
// g = face(twin[h]) adds transport_angle(h) to every angle: the shared edge
// has the same direction in both frames after the transport.
#pragma once
#include <array>
#include <vector>

#include "formats/mesh.h"

namespace tmq {

struct FaceFrames {
  std::vector<Vec3> e1, e2, normal;            // per face, orthonormal, e2 = normal x e1
  std::vector<double> area;                    // per face (3D area)
  std::vector<std::array<Vec2, 3>> corner_xy;  // per face: corner positions in the
                                               // face frame, corner 0 at the origin
  std::vector<double> edge_angle;              // per halfedge h: angle of the vector
                                               // from the start to the end of h in the
                                               // frame of face(h)
  std::vector<double> corner_angle;            // per corner (3f+k): interior angle at it
  double bbox_diagonal = 0;                    // of the referenced vertices

  int num_faces() const { return static_cast<int>(area.size()); }
  // Angle added to a tangent direction when it is transported from face(h) to
  // face(twin[h]), in (-pi, pi]. Only for interior halfedges.
  double transport_angle(int h, const std::vector<int>& twin) const;
  // A tangent direction (angle in the frame of face f) as a 3D vector.
  Vec3 direction(int f, double angle) const;
};

// Input: a mesh whose faces are all non-degenerate (see below).
// Output: the frames. Throws TopologyError naming the face when a triangle is
// degenerate: area <= 1e-12 * (bounding-box diagonal)^2, or an angle so
// small that its frame is not defined (zero-length edge).
FaceFrames compute_face_frames(const TriMesh& mesh);

// The gradients of u and v over face f, in its frame, of the map that takes
// its corners to q0, q1, q2. False (and no output) where the frame's corners
// span no area.
bool map_gradients(const FaceFrames& frames, int f, Vec2 q0, Vec2 q1, Vec2 q2, Vec2& grad_u,
                   Vec2& grad_v);

// The angle of a 2D vector in (-pi, pi].
double angle_of(Vec2 v);
// Reduces an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace tmq
