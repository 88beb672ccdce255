// Flipped parametric triangles and the MIQ "local stiffening" loop that
// removes them (step 8 of the seamless-param recipe): the weights w_f of the
// faces with a large distortion (flipped ones most) are raised and the
// Poisson problem is solved again, a few rounds, keeping the best result.
// (Bommes et al. 2009 add strength * distortion; a multiplicative update
// removes the last flips near cones in fewer rounds on the models tried.)
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/cut_graph.h"
#include "tools/param/frames.h"
#include "tools/param/seamless_solve.h"

namespace tmq {

// Twice the signed area of face f in the parametrization (wedge uvs).
double signed_uv_area2(const Wedges& wedges, const std::vector<Vec2>& uv, int f);

// Faces whose signed parametric area is <= 0, in increasing order.
std::vector<int> flipped_faces(const TriMesh& mesh, const Wedges& wedges,
                               const std::vector<Vec2>& uv);

// Distortion of face f: |s1/h - 1| + |s2/h - 1|, s1 >= |s2| the singular values
// of the map's Jacobian, s2 negative on a flipped face.
double face_distortion(const FaceFrames& frames, const Wedges& wedges,
                       const std::vector<Vec2>& uv, int f, double h);

struct StiffeningOptions {
  int max_rounds = 10;    // solves after the first one
  double strength = 10.0;  // w_f *= 1 + strength * min(distortion, 10) each round
  std::vector<double> initial_weight;  // the first solve's w_f (empty: 1 on every face)
};

struct StiffeningResult {
  std::vector<Vec2> uv;              // per wedge: the best solution (fewest flips)
  Eigen::VectorXd y;                 // its free unknowns (SeamlessSolver::uv_of(y) == uv)
  std::vector<int> flipped;          // its flipped faces
  std::vector<double> weight;        // its weights w_f
  std::vector<int> flips_per_round;  // flip count of every solve, first solve first
  int best_round = 0;
};

// Input: a prepared solver of one connected mesh, the target scale per face
// (SeamlessSolver::solve; a face's distortion is measured against its own h_f),
// or one scale h.
StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& conn, const FaceFrames& frames,
                                       const Wedges& wedges, const std::vector<double>& face_h,
                                       const StiffeningOptions& options = {});
StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& conn, const FaceFrames& frames,
                                       const Wedges& wedges, double h,
                                       const StiffeningOptions& options = {});
// The same with the target's direction per face (SeamlessSolver::solve with
// face_angle; empty = the combed field's).
StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& conn, const FaceFrames& frames,
                                       const Wedges& wedges, const std::vector<double>& face_h,
                                       const std::vector<double>& face_angle,
                                       const StiffeningOptions& options);
// The same with any target gradients (SeamlessSolver::solve with FaceTargets); face_h is the
// scale a face's distortion is measured against.
StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& conn, const FaceFrames& frames,
                                       const Wedges& wedges, const FaceTargets& targets,
                                       const std::vector<double>& face_h,
                                       const StiffeningOptions& options);

}  // namespace tmq
