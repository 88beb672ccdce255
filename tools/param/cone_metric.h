// The scale of the flat cone metric (the seamless-param recipe's step 6 with
// a target scale per face instead of one h).
//
// A seamless map is, away from its cones, a flat metric on the surface: the
// original one scaled by e^(2 phi) (a conformal change), with the cones'
// angles as its only curvature. Fitting grad u, grad v to h X_f, h Y_f with
// one h asks for a flat metric of the original scale everywhere, which a
// curved surface does not have; the least-squares compromise spreads the
// mismatch as shear and stretch far from the cones (the elk's UV iso-lines
// meet at 68 degrees there, issue 14). With the target h e^(phi_f) X_f instead,
// the fit asks for the scale a conformal map with these cones has.
//
// phi per vertex solves the linearized curvature prescription (Ben-Chen,
// Gotsman and Bunin 2008, "Conformal flattening by curvature prescription and
// metric scaling"):
//   L phi = K_target - K,
// L the cotangent Laplacian ((L phi)_i = sum_j w_ij (phi_i - phi_j), w_ij the
// half sum of the cotangents opposite edge ij), K the angle defect (2 pi - the
// angle sum at an interior vertex, pi - the angle sum at a boundary vertex),
// K_target that of the field's valence (2 pi - valence pi/2 and pi - valence
// pi/2: 0 at regular vertices, pi/2 at a valence-3 cone). Both sum to 2 pi chi
// (Gauss-Bonnet, Poincare-Hopf), so the system is consistent; phi is fixed up
// to a constant, which is chosen so that the total UV area stays that of h.
// The field's own rotation against transport determines the same right-hand
// side (cones.h: its sum round a vertex is valence-given), so phi is the
// least-squares scale of that field's curl (its co-exact part); the harmonic
// part round handles has no scale and stays.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/cones.h"
#include "tools/param/frames.h"

namespace tmq {

// Per vertex the log-scale phi above (0 at isolated vertices), mean 0 over the
// vertices. Input: one connected mesh, its frames (corner angles) and the
// field's valences (ConeSet::valence). Throws AlgorithmError when the solve
// fails or its result is not finite.
std::vector<double> cone_metric_log_scale(const TriMesh& mesh, const Connectivity& conn,
                                          const FaceFrames& frames, const ConeSet& cones);

// Per face the target scale h e^(strength (phi_f - c)), phi_f the mean of its
// corners' phi, c such that sum_f A_f (h_f / h)^2 = sum_f A_f (the total UV
// area of the uniform target). strength 0 gives h on every face; 1 the
// linearized cone metric.
std::vector<double> cone_metric_face_scale(const TriMesh& mesh, const FaceFrames& frames,
                                           const std::vector<double>& log_scale, double h,
                                           double strength);

}  // namespace tmq
