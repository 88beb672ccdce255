// Cone-pair cancellation: nearby cones of opposite index (a valence-3 and a
// valence-5 cone a few target edge lengths apart, typical of the smoothest
// field on a noisy or bumpy surface) are removed, and the cross field is
// recomputed with the remaining cones prescribed.
//
// The new field is the one closest to the old in the sense of trivial
// connections (Crane et al. 2010): its rotation against parallel transport
// across interior halfedge h is delta_h + x_h (delta_h as in cones.h), with
// x (one value per edge, antisymmetric) minimizing sum_e w_e x_e^2, w_e the
// power field's edge weight (cross_field.h), subject to
//   * around every vertex v: sum over its fan of x = (valence_old - valence_new) pi/2,
//     so that exactly the prescribed cones remain;
//   * along each of the 2g homology generators (dual loops of a tree-cotree
//     decomposition): sum of x = k_g pi/2, the holonomy of the handle loop
//     changed by whole quarter turns only (a cross field's holonomy is fixed
//     modulo pi/2 by its cones). HandleHolonomy::nearest (the default): k_g is
//     the nearest integer to the sum that x would have with the vertex rows
//     alone (divided by pi/2), so that the new field carries the least
//     rotation round each handle that is not a conformal scale's (the harmonic
//     part of x, which no seamless map can follow without shearing: on the elk
//     at a cancellation radius of 2, k = 0 forced 1.65 rad round one handle
//     loop and the map's iso-lines met at 66 degrees on average, issue 14);
//     HandleHolonomy::keep: k_g = 0, the handle's holonomy as before.
// The field is then integrated along a dual spanning tree. Only for closed
// components without fixed faces (no boundary, no feature edge).
#pragma once
#include <array>
#include <complex>
#include <tuple>
#include <vector>

#include "formats/mesh.h"
#include "tools/param/cones.h"
#include "tools/param/frames.h"

namespace tmq {

// Every (distance, positive cone, negative cone) of opposite index (valence
// 4 - k and 4 + k) within geodesic distance `radius` along mesh edges, sorted
// by increasing distance (ties: smaller ids first).
std::vector<std::tuple<double, int, int>> cone_pair_candidates(const TriMesh& mesh,
                                                               const Connectivity& conn,
                                                               const ConeSet& cones, double radius);

// Pairs of cones (vertex ids, the one of positive index first) of opposite
// index within geodesic distance `radius`: the candidates above matched
// greedily by increasing distance; every cone is in at most one pair.
std::vector<std::array<int, 2>> nearby_cone_pairs(const TriMesh& mesh, const Connectivity& conn,
                                                  const ConeSet& cones, double radius);

struct FieldWithCones {
  std::vector<double> angle;  // per face, as CrossField::angle
  double max_change = 0;      // max |x_e| (radians)
  int handle_turns = 0;       // sum of |k_g| (quarter turns of the handle loops' holonomy)
};

enum class HandleHolonomy { nearest, keep };

// Input: one closed connected mesh (no boundary), the field angles, the
// target valence per vertex (4 = regular; the sum of 4 - valence must be
// 4 chi). Throws AlgorithmError when the mesh has a boundary or is not
// connected, when the targets do not sum to 4 chi, when the solve fails, or
// when the new field's cones are not the targets (its rotation against
// transport leaves (-pi/4, pi/4] across an edge).
FieldWithCones field_with_cones(const TriMesh& mesh, const Connectivity& conn,
                                const FaceFrames& frames, const std::vector<double>& angle,
                                const std::vector<int>& target_valence, double smoothing = 0,
                                HandleHolonomy holonomy = HandleHolonomy::nearest);

// After a cancellation with smoothing 1 the field no longer follows the
// principal directions. This re-aligns it with its cones kept: per face a
// rotation eta_f minimizing
//   sum_e w_e (delta_e + eta_g - eta_f)^2 + c kappa sum_f A_f |q_f| (eta_f - a_f)^2,
// a_f the angle from the field to the nearest principal direction (q as in
// curvature.h, kappa = trace(A) / trace(M) as in cross_field.h): the MIQ
// energy with the period jumps fixed, one sparse solve. Returns the input
// unchanged when the new field's cones differ (a rotation of more than pi/4
// against transport across some edge) or the solve fails.
std::vector<double> align_with_cones(const TriMesh& mesh, const Connectivity& conn,
                                     const FaceFrames& frames, const std::vector<double>& angle,
                                     const std::vector<std::complex<double>>& q, double weight);

}  // namespace tmq
