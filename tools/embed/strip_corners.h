// Convex patch corners at a cone on a strip of width 0 (corner_split.h for the
// others). Next to such a strip the cone shares its UV point with the vertices
// across the strip (zero_uv_edges.h), and one direction of the charts is that
// of several mesh edges there: the strip's sides and diagonals, whose faces
// have no area in the charts but do on the surface. Which of them a separatrix
// end takes does not change the separatrix in the parametrization (nor its d),
// but it moves the end round the cone on the surface, where a patch corner
// between two ends can span far more than its angle in the charts (a strip
// face of 60 degrees on the surface has 0 in the charts). Where a corner there
// is too wide, ends are moved onto other edges of their run, retraced from the
// cone; the cyclic order is kept.
#pragma once
#include <string>
#include <vector>

#include "formats/seamless.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/vertex_wedges.h"

namespace tmq::embed {

// A separatrix end at the cone, as a line traced from the cone: how it was
// started (start.vertex is the cone) and the line.
struct StripConeEnd {
  LineStart start;
  TracedLine line;
};

// A moved end: its line from the cone, retraced along another edge of its run.
struct StripEndMove {
  int end = -1;  // index in the given ends
  TracedLine line;
};

// The end at cone v of a separatrix whose line (from start_vertex) ends at v, as a line from v:
// traced back from the vertex of v's UV point where the line arrives, along its last piece with a
// UV length reversed (start), and the line reversed (line). False when that piece does not end
// at a mesh vertex.
bool strip_end_back(const SeamlessMesh& mesh, int v, const TracedLine& line, int start_vertex, StripConeEnd* end);

// The end of line L at its first point, a cone, as vertex_wedges.h measures it: its first
// segment's face and direction there (along an edge: the face whose first edge at the cone it is;
// an edge of UV length 0 has no direction in the charts: the end is at the start of that face's
// corner; a chord through a face of zero area: its direction on the surface, strip_separation.h).
CurveEnd first_end(const SeamlessMesh& mesh, int id, const TracedLine& L);

// True when lines[s] runs along a mesh edge that another of the lines runs along.
bool shares_an_edge(const SeamlessMesh& mesh, const std::vector<TracedLine>& lines, int s);

// Moves for the ends at cone vertex v (interior) when the widest patch corner
// there spans at least `split_from` degrees on the surface and another choice of
// edges narrows it (corner_split.h's split_corners: the widest corner as small as
// it can be, then the fewest moves); none otherwise. `name` names the lines in
// the tracer's messages (a retrace that fails is not an option).
std::vector<StripEndMove> split_strip_cone_corners(const SeamlessMesh& mesh, int v, const std::vector<StripConeEnd>& ends,
                                                   double split_from, const std::string& name);

}  // namespace tmq::embed
