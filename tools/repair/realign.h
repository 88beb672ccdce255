// Re-aligning a seamless parametrization whose boundary (or feature) edges are
// not on iso-lines (tmq-repair; formats/FORMATS.md, "tmq-repair"). The paper
// needs the boundary on iso-lines (Section 4.4) so that it is traced as arcs.
//
// The parametrization is solved again on the input's own cross field, so that
// its singularity structure does not change:
//   1. field: per face the direction of grad u of the input's UV map
//      (field_of_uv_map); a folded or zero-area UV triangle takes its
//      neighbour's, carried through the transition; its period jumps must be the input's transitions
//      (every interior edge: jump == -rotation mod 4), so the field is combed
//      by them and has the input's cones with the input's valences (both are
//      checked; a mismatch is refused, naming the edge or vertex);
//   2. every boundary and feature edge is snapped to the field axis it follows
//      (iso_lines.h, with its cusp rules); boundary corners are where the
//      snapped direction turns;
//   3. tmq-param's exact seamless solve on that field (field_solve.h: MIQ
//      Poisson energy, exact seamless and iso-line constraints, flips reduced
//      by stiffening, dyadic grid) at the input's scale h = sqrt(UV area /
//      3D area).
// Flips left by the solve are for the fold repair (fold_repair.h) after it.
#pragma once
#include <vector>

#include "formats/seamless.h"

namespace tmq::repair {

struct RealignOptions {
  int stiffening_rounds = 10;  // flips.h
};

struct RealignReport {
  int misaligned_before = 0;        // boundary/feature edges off their iso-line in the input
  double misalignment_before = 0;   // the largest |delta of the iso coordinate| there (UV units)
  double misalignment_ratio_before = 0;  // largest min(|du|,|dv|)/|d| (check_seamless.py's measure)
  double uv_extent = 0;             // max |coordinate| of the input UVs
  int iso_edges = 0;                // boundary + feature edges constrained to iso-lines
  int released_features = 0;        // feature edges not kept as iso-lines (iso_lines.h)
  int turned_edges = 0;             // boundary edges turned to the other axis at cusps
  int cusps = 0;                    // boundary sectors of valence <= 0 left
  int corners = 0;                  // boundary vertices whose sector is not 2 quarter turns
  int cones = 0;                    // interior vertices of valence != 4 (the input's, kept)
  double h = 0;                     // UV units per model unit (the input's)
  double iso_residual = 0;          // of the solve (0 when exact)
  bool exact = false;               // written on a dyadic grid (formats/seamless.h)
  int flips = 0;                    // folded triangles the solve left (for the fold repair)
  std::vector<int> flips_per_round; // flips.h, first solve first
  double ms = 0;
};

// The re-aligned corner uvs (3 per face, same corner order as M.mesh).
// M: built with allow_unaligned_boundary (and allow_folds). Throws
// ParametrizationError (exit 6) when the mesh has several components, when the
// input's map turns by 45 degrees or more against its transition across an
// edge (its field would not have the input's cones), or when the field's
// cones differ from the input's (named).
std::vector<Vec2> realign_boundary(const SeamlessMesh& M, RealignReport& report,
                                   const RealignOptions& options = {});

}  // namespace tmq::repair
