// The MIQ Poisson energy with exact seamless constraints (steps 6-7 of the
// seamless-param recipe), translations continuous (seamless, not integer).
//
// Unknowns: (u, v) per wedge (cut-mesh vertex). Energy
//   sum_f A_f w_f (|grad u - h_f X_f|^2 + |grad v - h_f Y_f|^2),
// X_f the combed field, Y_f = X_f turned by +pi/2, h_f = 1 / target edge length
// (one h, or the cone metric's scale per face: cone_metric.h).
// Constraints, all exact linear equalities:
//  * seamless: per cut chain c a translation t_c; for every vertex x on the
//    chain, uv(right wedge of x) = rotate(uv(left wedge of x), r_c) + t_c;
//  * iso-lines: every boundary and feature edge keeps one coordinate constant
//    (the one across the field axis it follows);
//  * one anchor vertex at (0, 0);
//  * optional cone alignments (cone_align.h): one coordinate of a corner b,
//    carried into the chart of a face of corner a along a face path through
//    the exact transitions of the cut edges it crosses, equals a's.
// They are eliminated exactly: each wedge is written as rotate(Y_v, a) plus a
// sum of rotated chain translations (walking its vertex's fan from a reference
// wedge), which leaves as rows the closure of every interior cut vertex, the
// iso-lines and the anchor. These rows (coefficients 0, +-1, +-1/2) are
// reduced by sparse Gauss-Jordan elimination on the scalar unknowns; rows that
// reduce to zero are the dependent ones and are dropped. The result is
// uv = Q y with y free, and the energy is minimized over y with a sparse
// Cholesky factorization (multifrontal.h) whose symbolic analysis is reused.
#pragma once
#include "tools/param/eigen_config.h"  // before Eigen

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <functional>
#include <memory>
#include <vector>

#include "formats/mesh.h"
#include "tools/param/comb.h"
#include "tools/param/cut_graph.h"
#include "tools/param/frames.h"
#include "tools/param/iso_lines.h"
#include "tools/param/multifrontal.h"

namespace tmq {

// One extra row: coordinate `axis` (in the chart of face(corner_a)) of the uv
// at corner_b, carried along the face path from face(corner_b) to
// face(corner_a), equals that of corner_a. crossings: the halfedges crossed,
// in order from face(corner_b), each in the face being left (its twin in the
// next face of the path; empty when both corners are in one face).
struct AlignmentRow {
  int corner_a = -1, corner_b = -1;
  std::vector<int> crossings;
  int axis = 0;
};

// Per-face target gradients, in the face frame (FaceFrames): the energy's term of face f is
// |grad u - grad_u[f]|^2 + |grad v - grad_v[f]|^2 (the combed field's targets are
// grad_u = h_f X_f, grad_v = h_f Y_f; conformal_refine.h builds others).
struct FaceTargets {
  std::vector<Vec2> grad_u, grad_v;
};

struct SeamlessStats {
  int num_wedges = 0;
  int num_chains = 0;
  int num_rows = 0;        // constraint rows built
  int num_dependent = 0;   // rows found dependent and dropped
  int num_free = 0;        // free scalar unknowns after elimination
  int num_iso_edges = 0;   // boundary + feature edges constrained to iso-lines
  int num_alignment_rows = 0;  // AlignmentRow rows given
  int num_alignment_dependent = 0;  // of them: found dependent (already implied) and dropped
};

class SeamlessSolver {
 public:
  // Input: one connected mesh, frames, combed field, cut graph, wedges,
  // per vertex is_cone, the iso-line constraints (boundary and feature edges).
  // The references must outlive the solver.
  SeamlessSolver(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                 const CombedField& field, const CutGraph& cut, const Wedges& wedges,
                 const std::vector<char>& is_cone, const IsoLines& iso,
                 const std::vector<AlignmentRow>& alignments = {});
  ~SeamlessSolver();

  // Minimizes the energy with per-face weights w_f (> 0) and per-face target
  // scales h_f (> 0; the energy's h on face f: grad u ~ h_f X_f, cone_metric.h),
  // or one scale h on every face.
  // Output: per wedge its (u, v). Throws AlgorithmError if the factorization fails.
  std::vector<Vec2> solve(const std::vector<double>& face_weight,
                          const std::vector<double>& face_h);
  std::vector<Vec2> solve(const std::vector<double>& face_weight, double h);
  // The same with the target's direction per face (X_f at angle face_angle[f] in
  // the face frame, in the combed field's chart) instead of the combed field's.
  std::vector<Vec2> solve(const std::vector<double>& face_weight,
                          const std::vector<double>& face_h,
                          const std::vector<double>& face_angle);
  // The same with any target gradients per face (FaceTargets).
  std::vector<Vec2> solve(const std::vector<double>& face_weight, const FaceTargets& targets);

  // The free unknowns y of the last solve, and the wedge uvs Q y of any y.
  const Eigen::VectorXd& last_solution() const { return last_y_; }
  std::vector<Vec2> uv_of(const Eigen::VectorXd& y) const;

  // Exact output: every entry of Q is a multiple of 2^-k for this k (0..20),
  // or -1 when some entry is not such a dyadic number. Then, for y on a grid
  // step * 2^k, every coordinate of Q y is a multiple of step and computed
  // exactly, so the seamless and iso-line constraints hold exactly in double.
  int dyadic_shift() const { return dyadic_shift_; }
  // y rounded to multiples of step * 2^dyadic_shift() (requires dyadic_shift() >= 0).
  Eigen::VectorXd round_to_grid(const Eigen::VectorXd& y, double step) const;

  const SeamlessStats& stats() const { return stats_; }

 private:
  // Assembles and solves the energy; add_rhs(f, grad_i, s, b_u, b_v) adds face f's term of the
  // right-hand side of a wedge whose basis gradient in f is grad_i (s = A_f w_f).
  std::vector<Vec2> solve_with_rhs(const std::vector<double>& face_weight,
                                   const std::function<void(int, Vec2, double, double&, double&)>& add_rhs);
  const TriMesh& mesh_;
  const FaceFrames& frames_;
  const CombedField& field_;
  const Wedges& wedges_;
  SeamlessStats stats_;
  Eigen::SparseMatrix<double> q_;  // (2 #wedges) x #free
  std::unique_ptr<MultifrontalCholesky<double>> ldlt_;
  bool analyzed_ = false;
  Eigen::VectorXd last_y_;
  int dyadic_shift_ = -1;
};

}  // namespace tmq
