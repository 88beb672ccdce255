// Principal curvature directions per face, as the 4th power used by the
// power field: q_f = |k1 - k2| * exp(4 i phi_f), phi_f the angle (in the face
// frame) of a principal direction. Estimated with the edge-based curvature
// tensor (Cohen-Steiner & Morvan 2003): per vertex the sum over its edges of
// (signed dihedral angle) * (half the edge length) * e e^T, averaged over the
// face's three vertices and projected onto the face plane.
#pragma once
#include <complex>
#include <vector>

#include "formats/mesh.h"
#include "tools/param/frames.h"

namespace tmq {

struct CurvatureOptions {
  // Scale of the estimate: every vertex's tensor (and area) is summed over the
  // vertices within this geodesic distance (along mesh edges) before the
  // face averages; 0 = the vertex's own edges only.
  double radius = 0;
  // |q_f| = |k1 - k2|^exponent (before the normalization): above 1 the
  // alignment concentrates where the curvature is strongly anisotropic.
  double exponent = 1;
};

// Output: per face q_f (see above), scaled so that the area-weighted mean of
// |q_f| is 1 (all zeros for a flat mesh).
std::vector<std::complex<double>> principal_direction_field(const TriMesh& mesh,
                                                            const Connectivity& conn,
                                                            const FaceFrames& frames,
                                                            const CurvatureOptions& options = {});

}  // namespace tmq
