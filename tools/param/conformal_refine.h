// Conformal refinement of a seamless solution (after step 8 of the
// seamless-param recipe): local-global iterations towards the most nearly
// conformal map with the same exact constraints (Liu et al. 2008, "A
// local/global approach to mesh parameterization", its as-similar-as-possible
// variant).
//
// The Poisson fit asks grad u, grad v to follow the cross field at one scale;
// where the constraints force the map away from the field (cone alignments,
// cone_align.h; a field that no scale makes integrable) the least-squares
// compromise shears the map: its u and v iso-lines no longer meet at right
// angles, and a layout whose arcs are straight in it inherits the shear (issue
// 14: the elk's aligned maps, orthogonality 0.91-0.93). Each iteration takes,
// per face, the similarity nearest to the map's Jacobian (its scale h_f and
// rotation theta_f: the conformal part) as the new target and solves again with
// the same matrix, so the map moves towards a conformal one while every
// constraint row (seams, iso-lines, alignments) still holds exactly.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/cut_graph.h"
#include "tools/param/flips.h"
#include "tools/param/frames.h"
#include "tools/param/seamless_solve.h"

namespace tmq {

// What each local step takes as the face's new target:
//  * similarity: the similarity nearest to the Jacobian (scale and rotation: the
//    conformal part), so the map moves towards a conformal one;
//  * orthogonal: the nearest Jacobian with orthogonal rows, grad u = a (cos t, sin t) and
//    grad v = b (-sin t, cos t) with a, b > 0 (the iso-lines at right angles, the two
//    spacings free within a ratio of kMaxOrthogonalStretch): the map moves towards one whose
//    u- and v-lines meet at right angles, and absorbs what the constraints force in
//    stretch along the lines rather than in shear (a quad's scaled Jacobian is the sine
//    of its corner's angle, its aspect ratio does not count).
enum class RefineTarget { similarity, orthogonal };
constexpr double kMaxOrthogonalStretch = 2;
constexpr int kRefineBlends = 4;

// Refines `best` (a solution of `solver`, as solve_with_stiffening returns it)
// in place by up to `iterations` local-global steps. A step is kept when it
// folds no more triangles than `best` (each step has its own stiffening loop,
// `options`); else the first of 1/2, 1/4, ..., 2^-kRefineBlends of the way from
// `best` towards it that folds no more is kept (the weights stay best's), and
// when none does the loop ends. The total of A_f h_f^2 stays that of `face_h` (no drift of the scale).
void refine_conformal(SeamlessSolver& solver, const TriMesh& mesh, const Connectivity& conn,
                      const FaceFrames& frames, const Wedges& wedges,
                      const std::vector<double>& face_h, int iterations,
                      const StiffeningOptions& options, StiffeningResult& best,
                      RefineTarget target = RefineTarget::similarity);

}  // namespace tmq
