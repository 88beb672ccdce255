// Cones of a cross field (step 3 of the seamless-param recipe).
//
// Across an interior halfedge h (f = face(h) -> g = face(twin h)) the field
// turns by
//   delta_h = angle_g - (angle_f + transport_angle(h))  reduced to (-pi/4, pi/4]
// (the four directions make it defined modulo pi/2), and the integer
//   jump_h = round((angle_g - angle_f - transport_angle(h)) / (pi/2))  (mod 4)
// is the period jump (0 after combing on non-cut edges).
// Interior vertex v with angle defect K_v (2 pi - sum of its corner angles):
//   index_v = (K_v + sum over its fan, counter-clockwise, of delta) / (pi/2),
// an integer (a non-integer would be a sign bug). valence_v = 4 - index_v is
// the number of quarter turns of its parametric angle sum (3 at a cube corner).
// Boundary vertex: valence = the quarter turns between its two boundary edges
// measured in the field (each boundary edge snapped to the nearest field axis),
// 2 = straight boundary, 1 = a convex corner. Poincare-Hopf:
//   sum_interior (4 - valence) + sum_boundary (2 - valence) = 4 chi.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/frames.h"

namespace tmq {

struct ConeSet {
  std::vector<int> valence;   // per vertex (quarter turns; 4 interior / 2 boundary = regular;
                              // 0 for isolated vertices)
  std::vector<char> is_cone;  // per vertex: interior with valence != 4
  double max_index_deviation = 0;  // largest distance of an index to an integer
  int index_sum = 0;          // sum_interior (4 - v) + sum_boundary (2 - v)
  int euler_characteristic = 0;
  int num_cones = 0;
  int num_boundary_corners = 0;  // boundary vertices with valence != 2
};

// The field rotation delta_h (see above) of an interior halfedge.
double field_delta(const FaceFrames& frames, const Connectivity& conn,
                   const std::vector<double>& angle, int h);

// Input: mesh (connected or not), the field angles per face.
// Throws AlgorithmError naming the vertex when an index is not an integer
// (deviation above 1e-6) or when Poincare-Hopf fails.
ConeSet compute_cones(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                      const std::vector<double>& angle);

// The nearest field axis of a direction: the angle (direction - field angle)
// rounded to a multiple of pi/2, as a count of quarter turns in {0,1,2,3}.
int snap_quarter(double relative_angle);

}  // namespace tmq
