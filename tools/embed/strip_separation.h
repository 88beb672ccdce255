// Separatrix ends that would share a cone's edge of UV length 0. Next to a
// strip of width 0 a cone v shares its UV point with the vertices across the
// strip (zero_uv_edges.h); every direction inside the corners of such a vertex
// w reaches v along the one edge (v, w), which has no length in the charts. Two
// separatrices whose directions at the cone both fall inside w's corners run
// along that edge together, and no choice of edges (strip_corners.h) tells
// them apart. Here such ends are moved off it, one on each side: the end
// leaves v through one of the edge's two faces (zero area in the charts, not
// on the surface) as a chord to a point m of that face's other edge at w (a
// side of the strip), exact in the chart at a dyadic fraction of the edge, and
// runs straight from m to its other end (line_tracer.h's edge-point start; an
// edge-point target where that end was moved so too). The separatrix's
// displacement between its nodes, hence its d, is unchanged; its curve bends
// at m. The fraction is the largest of 1/2, 1/4, ... that keeps m nearer to w
// than every other line's point on that face's edges and puts no cone in the
// sliver between the new line and the old one.
#pragma once
#include <string>
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "tools/embed/line_tracer.h"

namespace tmq::embed {

// A separatrix line moved off a shared edge of UV length 0 at one of its ends.
struct SharedEdgeMove {
  int line = -1;        // index in the given lines
  bool at_start = false;  // the end moved: at the line's first point (else its last)
  TracedLine moved;     // the whole line with that end moved
};

// Moves for the ends at cone vertex v (interior) of the given lines (each from its first to its
// last point; lines[i] empty or !movable[i]: left alone, but kept clear of) that share their first
// edge of UV length 0 from v with another such end: of each such group the end first
// counter-clockwise round the vertex across the edge onto the one side, the last onto the other
// (a third may stay on the edge; more: no moves for that group). Ends that cannot be moved so
// are left; `name` names the lines in the tracer's messages.
std::vector<SharedEdgeMove> separate_shared_zero_edges(const SeamlessMesh& mesh, int v, const std::vector<TracedLine>& lines,
                                                       const std::vector<char>& movable, const std::string& name);

// For a line whose end (first point: at_start, else last) leaves a vertex by a chord through a
// face of zero area in the charts (as the moves above make): the chord's direction on the surface
// (3D, from the vertex); zero otherwise. vertex_wedges.h's CurveEnd::surface.
Vec3 zero_area_chord_direction(const SeamlessMesh& mesh, const TracedLine& line, bool at_start);

}  // namespace tmq::embed
