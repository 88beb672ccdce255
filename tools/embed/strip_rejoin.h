// The way back onto its old line for a separatrix end moved off a cone's edge
// of UV length 0 (strip_separation.h). The end leaves the cone v across the
// strip of width 0 to a point m on the strip's side at w (the vertex across the
// strip), instead of along the edge (v, w). Run straight from m to its other
// end, the line would arrive there in another direction than before (a point m
// half a strip side from w turned it by about 10 degrees on the icosahedron
// with zero strips), which widens a patch corner at that end after its
// corners were split or checked, and in a chart whose triangles next to the
// strip have no area no disk round that cone can bend it back. Here the line
// goes from m instead straight to the first point the old line reaches after w
// (where it leaves its first face with an area at w: an edge point or a mesh
// vertex), by chords through the faces round w between the strip's side and
// that face, and runs on as the old line: the rest of the line (its other end
// above all) is kept as it was, and the sliver between the new chords and the
// old line lies inside the faces round w (no vertex in it). d is unchanged (the
// same homotopy class). The chords end at the old line's point, whose chart
// position is a rounded edge point: their lines are not exact (as the bends'
// chords, corner_bend.h); the crossings are matched again by the caller.
#pragma once
#include <map>
#include <utility>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "tools/embed/line_tracer.h"

namespace tmq::embed {

// The faces round w with an area and their charts: face -> (index, its chart -> one common chart).
using WFan = std::map<int, std::pair<int, Transition>>;

// The line from m back onto old line `from_v` (from the cone: its segment 0 along the edge of UV
// length 0 to w, its segment 1 the first with a UV length, leaving w). m is exact, strictly inside
// the mesh edge of halfedge h (a side of the strip at w, in face fs = h / 3, fs's chart); the chords
// go round w from fs counter-clockwise (ccw) or clockwise through the faces of `fan`. On success
// *piece is the line from m (its first point the edge point at m, named as trace_line names an
// edge-point start) to the old line's point 2 and on along the old line, and *dir the direction
// leaving m in fs's chart. False (nothing set) when the old line ends at that point, the chords
// would leave the faces round w or pass within kRejoinGap (edge parameter) of a mesh vertex, or
// a face on the way is not in `fan`.
bool rejoin_old_line(const SeamlessMesh& mesh, int w, int h, Vec2 m, bool ccw, const WFan& fan, const TracedLine& from_v,
                     TracedLine* piece, Vec2* dir);

constexpr double kRejoinGap = 1e-9;

}  // namespace tmq::embed
