// The seamless solve of tmq-param (steps 4-8 of the seamless-param recipe) on
// a cross field given from outside, for one connected mesh: cones of the
// field, boundary and feature edges snapped to the field axis they follow
// (iso_lines.h, with its cusp rules), cut graph, comb, the Poisson energy
// with exact seamless and iso-line constraints (seamless_solve.h), flips
// reduced by stiffening (flips.h), the result rounded onto a dyadic grid when
// the constraint matrix allows it (exact seamless and iso-lines in double).
//
// tmq-repair uses it to re-align a parametrization whose boundary is not on
// iso-lines, on the field of the input's own UV map (field_of_uv_map).
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/cones.h"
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
// (formats/seamless.h), so that its sanitization leaves the values unchanged.
double exact_output_grid(double extent);

struct FieldSolveOptions {
  int stiffening_rounds = 10;  // re-solves of the flip-removal loop (flips.h)
  bool exact = true;           // round onto exact_output_grid() when Q is dyadic
};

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

// Input: one connected mesh, its connectivity and frames, the field (angle per
// face; its period jumps define cones and transitions), per edge the feature
// flags (boundary edges are always iso edges), h = UV units per model unit.
// Throws AlgorithmError when an internal invariant fails (comb, cut disk,
// factorization), UsageError when h is not positive.
FieldSolveResult solve_on_field(const TriMesh& mesh, const Connectivity& conn,
                                const FaceFrames& frames, const std::vector<double>& field_angle,
                                const std::vector<char>& edge_is_feature, double h,
                                const FieldSolveOptions& options = {});

}  // namespace tmq
