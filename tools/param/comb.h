// Combing the cross field (step 5 of the seamless-param recipe): per face one
// of the four directions is chosen so that the field is continuous (period
// jump 0) across every edge that is not cut. Each cut edge then carries the
// quarter-turn rotation between the parametric charts of its two faces.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/cut_graph.h"
#include "tools/param/frames.h"

namespace tmq {

struct CombedField {
  std::vector<double> angle;  // per face: the chosen direction X_f (angle in the face
                              // frame); Y_f is X_f turned by +pi/2
  // Per halfedge h (interior): r such that the chart of face(twin h) is the chart
  // of face(h) turned by r quarter turns ccw (plus a translation):
  // uv_g = rotate(uv_f, r) + t. 0 across uncut edges and on the boundary.
  std::vector<int> rotation;
};

// Input: one connected mesh, the cut graph (its breadth-first tree), the field
// angles. Throws AlgorithmError if an uncut edge keeps a non-zero jump or a
// chain's rotation is not constant (internal errors).
CombedField comb_field(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                       const std::vector<double>& field_angle, const CutGraph& cut);

}  // namespace tmq
