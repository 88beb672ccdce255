// Cones of a cross field (step 3 of the seamless-param recipe).
//
// Across an interior halfedge h (f = face(h) -> g = face(twin h)) write
//   x_h = angle_g - angle_f - transport_angle(h)   (in quarter turns: x_h / (pi/2))
// the period jump p_h = round(x_h / (pi/2)) (an integer, 0 across uncut edges
// after combing) and delta_h = x_h - p_h pi/2 in (-pi/4, pi/4], the field's
// rotation against parallel transport.
// Interior vertex v with angle defect K_v (2 pi - sum of its corner angles):
//   index_v = (K_v + sum over its fan, counter-clockwise, of delta) / (pi/2),
// an integer (a non-integer would be a sign bug). valence_v = 4 - index_v is
// the number of quarter turns of its parametric angle sum (3 at a cube corner).
// Sectors: between two iso edges (boundary or feature) around a vertex, the
// parametric angle in quarter turns follows from the field when each bounding
// edge is snapped to the nearest field axis (a per-halfedge integer, so both
// end vertices of an edge see the same snap). A boundary vertex's valence is
// its one sector from boundary edge to boundary edge: 2 = straight, 1 = a
// convex corner. Poincare-Hopf:
//   sum_interior (4 - valence) + sum_boundary (2 - valence) = 4 chi.
#pragma once
#include <functional>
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

// delta_h and p_h (see above) of an interior halfedge.
double field_delta(const FaceFrames& frames, const Connectivity& conn,
                   const std::vector<double>& angle, int h);
long period_jump(const FaceFrames& frames, const Connectivity& conn,
                 const std::vector<double>& angle, int h);

// Direction of halfedge h relative to the field of its face, in quarter turns
// rounded to the nearest integer (not reduced mod 4).
long snap_halfedge(const FaceFrames& frames, const std::vector<double>& angle, int h);

// The sector of vertex v that starts at its outgoing halfedge h0 and runs
// counter-clockwise until the edge crossed satisfies stop(edge), or the
// boundary. snap(h) gives the snapped direction of a bounding halfedge (h0,
// and the incoming halfedge that closes the sector) as snap_halfedge would.
// Output: the valence; last = the closing incoming halfedge.
int sector_valence(const Connectivity& conn, const FaceFrames& frames,
                   const std::vector<double>& angle, int h0,
                   const std::function<bool(int edge)>& stop,
                   const std::function<long(int halfedge)>& snap, int* last = nullptr);

// Input: mesh (connected or not), the field angles per face.
// Throws AlgorithmError naming the vertex when an index is not an integer
// (deviation above 1e-6) or when Poincare-Hopf fails.
ConeSet compute_cones(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                      const std::vector<double>& angle);

// The nearest field axis of a direction: the angle (direction - field angle)
// rounded to a multiple of pi/2, as a count of quarter turns in {0,1,2,3}.
int snap_quarter(double relative_angle);

}  // namespace tmq
