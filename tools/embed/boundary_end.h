// Where the separatrices that end on the boundary (to_boundary) reach it, each
// in the development along its homotopy class (the cells of the coarse quad
// mesh it runs along, in the chart of the patch of its first cell, as
// cq.singular_position).
//
// The layout ends such a separatrix on a T-mesh boundary arc: the arc of the
// side of its last cell's patch that holds its end at a quantized offset
// strictly inside it (or at a node of that side). Its iso-line meets the line
// of that side at one point; that point is its end where it lies inside the
// arc and after the ends kept before it along the arc (in quantized order).
// Where it does not (the quantization put the separatrix on the other side of
// a node next to its iso-line than the input has it, e.g. with boundary arcs
// quantized to 0 on a jagged boundary: its iso-line passes a cone or corner the
// layout has on its other side and reaches the boundary elsewhere), no iso-line
// is in its homotopy class, and its end is moved onto the arc, between the
// kept ends next to it (the moved ends of one gap in their quantized order,
// each in its own part of the gap, as near its iso-line as that allows). Its
// deviation is then atan(|across| / along) of the displacement to that end.
#pragma once
#include <vector>

#include "formats/geometry.h"
#include "formats/tmesh.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/patch_frames.h"

namespace tmq::embed {

struct BoundaryEnd {
  Vec2 end;             // the end in the development (start chart)
  bool moved = false;   // off its iso-line (its iso-line misses its place on the arc)
  int arc = -1;         // the T-mesh boundary arc it ends inside, -1: at a node of the side
  // along the patch side (from its corner): the iso-line's end, the place it was given, the arc
  double iso_offset = 0, offset = 0, arc_from = 0, arc_to = 0;
};

// The places of the ends on one arc from `from` to `to` (offsets along its patch side), given
// their iso-lines' ends `iso` in quantized order: kept where inside the arc and after the ends kept
// before; the others (moved) per gap between kept ends in order, the k-th of m in a gap (lo, hi)
// within a quarter part of lo + k (hi - lo) / (m + 1), nearest its iso-line's end.
struct ArcEndPlace {
  double offset = 0;
  bool moved = false;
};
std::vector<ArcEndPlace> place_arc_ends(double from, double to, const std::vector<double>& iso);

// Per separatrix of bc (entries of the other kinds are left default). Throws AlgorithmError when
// a to_boundary separatrix's last cell has no boundary edge at its end.
std::vector<BoundaryEnd> boundary_ends(const TMesh& t, const PatchFrames& f, const CoarseQuadMesh& cq,
                                       const BaseComplex& bc);

}  // namespace tmq::embed
