// Untangling a triangulated region of a parametrization from a folded start
// (tmq-repair, the fallback of fold_repair.h where mean-value placement fails:
// regions with cones inside).
//
// The region is a list of triangles. Each corner is either fixed (its UV is
// given) or free: its UV is rotate(x[var], r) + t, the free vertex's position x
// in its own chart carried into the triangle's chart by the input's transitions
// (r quarter turns). So a cone inside the region is just a fixed vertex whose
// charts do not close up, and a free vertex may be seen by its triangles in
// different charts.
//
// Two stages, both minimised with L-BFGS:
//   1. total lifted content (TLC): the sum over triangles of the area of the
//      triangle whose squared edge lengths are |x_i - x_j|^2 + a * D_ij, D the
//      rest (3D) squared lengths scaled to the region's total signed UV area.
//      That total is fixed by the fixed vertices (moving a free vertex whose
//      charts close up keeps its fan's signed area), and the lifted content is
//      at least the |signed area|, so as a -> 0 the minima have every triangle
//      positive where such a placement exists; a is divided by 10 each time the
//      minimisation stalls with a triangle still not positive (exact orient2d);
//   2. once every triangle is positive: the symmetric Dirichlet energy of the
//      map from the scaled 3D triangles (area * (|J|^2 + |J^-1|^2)), with a
//      line search that only accepts steps keeping every triangle positive, so
//      the result stays fold-free and moves away from degenerate triangles.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "formats/geometry.h"

namespace tmq::repair {

// One corner: var >= 0: UV = rotate(x[var], r) + t; var < 0: UV = t (fixed).
struct UntangleCorner {
  int var = -1;
  int r = 0;
  Vec2 t{};
};

struct UntangleTriangle {
  std::array<UntangleCorner, 3> corner;  // counter-clockwise
  std::array<Vec3, 3> rest;              // the corners' 3D positions
};

// The energy of stage 2.
enum class Smoothing {
  none,                 // stop as soon as every triangle is positive
  symmetric_dirichlet,  // area * (|J|^2 + |J^-1|^2): close to an isometry of the scaled 3D triangles
  conformal,            // area * |J|^2 / det J (MIPS): angles kept, scale free
};

struct UntangleOptions {
  int max_iterations = 20000;      // L-BFGS iterations of stage 1, all a together
  double first_a = 1e-2;           // a of the first TLC minimisation
  double last_a = 1e-12;           // smallest a tried
  Smoothing smoothing = Smoothing::conformal;
  int smooth_iterations = 300;     // L-BFGS iterations of stage 2
};

struct UntangleResult {
  bool ok = false;                 // every triangle has a positive signed UV area (exact)
  std::vector<Vec2> x;             // per free variable (the start where !ok and nothing better)
  int iterations = 0;              // stage 1 iterations used
  int smooth_iterations = 0;       // stage 2 iterations used
  double a = 0;                    // a of the TLC minimisation that untangled it
  int not_positive = 0;            // triangles with signed area <= 0 at the end
  double total_signed_area = 0;    // of the region (fixed by its fixed vertices)
  std::string reason;              // when !ok: why
};

// UV of corner k of triangle t at positions x.
Vec2 untangle_uv(const UntangleTriangle& t, int k, const std::vector<Vec2>& x);

// x.size() is the number of free variables; `start` their positions (e.g. the
// folded input). Deterministic: the same input gives the same bits.
UntangleResult untangle(const std::vector<UntangleTriangle>& triangles, const std::vector<Vec2>& start,
                        const UntangleOptions& options = {});

}  // namespace tmq::repair
