// The smoothest cross field as a power field (Knoppel et al. 2013), step 2 of
// the seamless-param recipe.
//
// Unknown per face u_f = z_f^4 (complex, in the face frame). Energy
//   E(u) = sum over interior edges e = (f, g) of w_e |rho_e u_f - u_g|^2,
//   rho_e = exp(4 i transport_angle), w_e = 3 |e|^2 / (A_f + A_g),
// mass M = diag(A_f). Fixed faces (boundary, features) are eliminated
// (Dirichlet). With no fixed face and no curvature term, u is the eigenvector
// of the smallest eigenvalue of A u = lambda M u, found by inverse power
// iteration from a deterministic start vector with one factorization.
// Optional curvature alignment adds c * kappa * sum_f A_f |u_f - q_f|^2,
// kappa = trace(A) / trace(M), q from principal_direction_field(); u then
// solves (A + c kappa M) u = c kappa M q (plus the fixed faces' terms). With a
// small c this is the smooth field that correlates best with the principal
// directions (Knoppel et al. 2013, Section 6). A mesh without curvature
// (q = 0 everywhere) gets the smoothest field as with c = 0.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/curvature.h"
#include "tools/param/features.h"
#include "tools/param/frames.h"

namespace tmq {

struct CrossFieldOptions {
  double curvature_weight = 0;  // c above; 0 = pure smoothness
  CurvatureOptions curvature;   // how q is estimated (curvature.h)
  int max_iterations = 50;      // inverse power iterations (eigen case); they stop
                                // earlier when the M-norm change is below 1e-6
};

struct CrossField {
  std::vector<double> angle;  // per face: one of the four directions, angle in the
                              // face frame (the others are angle + k pi/2)
  double energy = 0;          // E(u) of the unit field u_f = exp(4 i angle_f)
  int iterations = 0;         // inverse power iterations done (0: linear solve)
  bool eigen = false;         // true: solved as the eigenproblem
};

// Input: one connected mesh, its frames, the constraints. Throws
// AlgorithmError if the factorization fails.
CrossField compute_cross_field(const TriMesh& mesh, const Connectivity& conn,
                               const FaceFrames& frames, const FieldConstraints& constraints,
                               const CrossFieldOptions& options = {});

// w_e above, of the edge of interior halfedge h (t = its twin).
double power_field_edge_weight(const FaceFrames& frames, int h, int t);

// E(u) (see above) of a given field of unit crosses.
double cross_field_energy(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                          const std::vector<double>& angle);

}  // namespace tmq
