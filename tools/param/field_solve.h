// The seamless solve of tmq-param (steps 4-8 of the seamless-param recipe) on
// a cross field given from outside, for one connected mesh: cones of the
// field, boundary and feature edges snapped to the field axis they follow
// (iso_lines.h, with its cusp rules), cut graph, comb, the Poisson energy
// with exact seamless and iso-line constraints (seamless_solve.h), flips
// reduced by stiffening (flips.h), the result rounded onto a dyadic grid when
// the constraint matrix allows it (exact seamless and iso-lines in double).
//
// One path for both users: tmq-param solves each component's field with
// solve_field and writes it with output_on_grid (tools/param/param_component.h,
// one grid for the whole output); tmq-repair re-aligns a parametrization whose
// boundary is not on iso-lines with solve_on_field (both steps, the grid of its
// own extent) on the field of the input's own UV map (field_of_uv_map).
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "formats/mesh.h"
#include "tools/param/comb.h"
#include "tools/param/conformal_refine.h"
#include "tools/param/cone_metric.h"
#include "tools/param/cones.h"
#include "tools/param/cut_graph.h"
#include "tools/param/features.h"
#include "tools/param/flips.h"
#include "tools/param/frames.h"
#include "tools/param/iso_lines.h"
#include "tools/param/seamless_solve.h"

namespace tmq {

// Per face: the angle (in the face frame) of grad u of the map given by the
// corner uvs (3 per face), i.e. the direction across the u iso-lines; where
// u is constant on a face (a zero-area UV triangle), grad v turned by -pi/2;
// where both are 0, angle 0.
std::vector<double> field_of_uv_map(const FaceFrames& frames, const std::vector<Vec2>& corner_uv);

// The grid tmq-param writes an exact output on, for UVs up to `extent` in
// absolute value: twice the one make_seamless_mesh() snaps to
// (formats/seamless.h), so that its sanitization leaves the values unchanged
// (0 for extent 0).
double exact_output_grid(double extent);

struct FieldSolveOptions {
  int stiffening_rounds = 10;  // re-solves of the flip-removal loop (flips.h)
  bool exact = true;           // solve_on_field: round onto exact_output_grid() when Q is dyadic
  double cone_metric = 0;      // > 0: the Poisson energy's target scale per face from the
                               // flat metric of the field's cones at this strength (cone_metric.h;
                               // 1 = the linearized cone metric); 0 = one scale h
  int conformal_iterations = 0;  // local-global steps towards a conformal map after the
                               // stiffening (conformal_refine.h); 0 = none
  RefineTarget refine_target = RefineTarget::similarity;  // their local step's target
  double isolated_crease_length = 0;  // > 0: also release the isolated creases shorter than
                               // this (model units; release_isolated_creases, iso_lines.h)
  // Called after each step with its name: "cones", "iso-lines", "cut graph",
  // "comb", "constraints", "poisson" (tmq-param's stage clock); may be empty.
  std::function<void(const char* step)> step_done;
};

// One field's solution, kept whole for a caller that compares, lays out or
// re-solves solutions before writing one. The solver refers to the mesh,
// connectivity and frames given to solve_field (which must outlive it) and to
// this object's own members: it is neither copied nor moved (held by pointer).
struct FieldSolution {
  ConeSet cones;          // of the field (compute_cones)
  IsoRelaxation relaxed;  // the iso edges and their snaps (after cusp turns and releases)
  CutGraph cut;
  Wedges wedges;
  CombedField combed;
  IsoLines iso;
  std::unique_ptr<SeamlessSolver> solver;
  std::vector<double> face_h;  // the target scale per face (h, or the cone metric's)
  StiffeningResult best;  // the stiffening loop's best solve (uv per wedge)

  FieldSolution() = default;
  FieldSolution(const FieldSolution&) = delete;
  FieldSolution& operator=(const FieldSolution&) = delete;
};

// Input: one connected mesh, its connectivity and frames, the field (angle per
// face; its period jumps define cones and transitions), the field's alignment
// constraints (alignment_constraints of edge_is_feature, features.h), per edge
// the feature flags (boundary edges are always iso edges), h = UV units per
// model unit. Throws AlgorithmError when an internal invariant fails (comb,
// cut disk, factorization), UsageError when h is not positive.
std::unique_ptr<FieldSolution> solve_field(const TriMesh& mesh, const Connectivity& conn,
                                           const FaceFrames& frames,
                                           const std::vector<double>& field_angle,
                                           const FieldConstraints& constraints,
                                           const std::vector<char>& edge_is_feature, double h,
                                           const FieldSolveOptions& options = {});

// The largest |uv coordinate| of s's best solve.
double solution_extent(const FieldSolution& s);

// A solution as written: per corner, on the grid or as solved.
struct FieldOutput {
  std::vector<Vec2> corner_uv;  // per corner (3 x #faces)
  std::vector<int> flipped;     // faces with non-positive UV area, ascending
  bool exact = false;           // rounded onto the grid
  double seam_residual = 0;     // max |rotate(e_f, r) - e_g| over interior edges
  double iso_residual = 0;      // max |difference of the iso coordinate| on iso edges
};

// s's best solve rounded onto `grid` when grid > 0, Q is dyadic and the
// rounded solution folds no more (then exact), else as solved; the residuals
// measured on the result. mesh and conn: those given to solve_field.
FieldOutput output_on_grid(const TriMesh& mesh, const Connectivity& conn, const FieldSolution& s,
                           double grid);

struct FieldSolveResult {
  std::vector<Vec2> corner_uv;  // per corner (3 x #faces)
  std::vector<int> flipped;     // faces with non-positive UV area, ascending
  ConeSet cones;                // of the field (compute_cones)
  IsoRelaxation relaxed;        // the iso edges and their snaps (after cusp turns)
  SeamlessStats solver;         // constraint rows, free unknowns, iso edges
  std::vector<int> flips_per_round;
  bool exact = false;           // written on the dyadic grid
  double grid = 0;              // that grid (0 when not exact)
  double seam_residual = 0;     // max |rotate(e_f, r) - e_g| over interior edges
  double iso_residual = 0;      // max |difference of the iso coordinate| on iso edges
};

// solve_field with the constraints of edge_is_feature, then output_on_grid on
// exact_output_grid(solution_extent) (options.exact; else as solved).
FieldSolveResult solve_on_field(const TriMesh& mesh, const Connectivity& conn,
                                const FaceFrames& frames, const std::vector<double>& field_angle,
                                const std::vector<char>& edge_is_feature, double h,
                                const FieldSolveOptions& options = {});

}  // namespace tmq
