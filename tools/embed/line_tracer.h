// Straight lines in a seamless parametrization, traced exactly through the
// triangles: from a mesh vertex along a direction (an exact dyadic vector in
// the chart of a face at that vertex) to a target mesh vertex at exactly that
// displacement, or until the boundary. Every decision is an exact orientation
// test (formats/predicates.h); lines through mesh vertices and along mesh
// edges (the normal case on integer-grid maps) are handled as such.
#pragma once
#include <string>
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"

namespace tmq::embed {

// A point of a traced line on the mesh.
struct CurvePoint {
  enum class Kind : char { vertex, edge, inside };
  Kind kind = Kind::vertex;
  int vertex = -1;     // kind vertex
  int halfedge = -1;   // kind edge: halfedge 3f+k (in the face being left), point at lambda from its start
  double lambda = 0;
  SurfacePoint at;     // face + barycentric + 3D
};

// The part of a line between two consecutive points: inside one face, or
// along one mesh edge.
struct CurveSegment {
  int face = -1;       // the face it runs through (along an edge: a face of that edge)
  bool along_edge = false;
  int from_corner = -1, to_corner = -1;  // along an edge: corners of `face` it runs between
  Vec2 p0, p1;         // the line through it, in `face`'s chart (exact)
};

struct TracedLine {
  std::vector<CurvePoint> points;     // points.size() == segments.size() + 1
  std::vector<CurveSegment> segments;
  bool hit_boundary = false;          // ended on the boundary (not at the target)
};

struct LineStart {
  int vertex = -1;      // start vertex (-1: the start is an edge point, `edge`)
  int halfedge = -1;    // an outgoing halfedge 3f+c of the vertex: `direction` is in face f's chart
  Vec2 direction;       // exact; for a target: the exact displacement to it
  int rotate = 0;       // +1 / -1: look for the direction counter-clockwise / clockwise from face f
                        // (at a cone the way round matters); 0: either
  int target = -1;      // target vertex at start + direction, or -1: trace until the boundary
  // When the line leaves its start along a mesh edge: along the first edge of this corner of
  // this face, if that is one of the edges along the direction round the start's UV point
  // (zero_uv_edges.h, edges_along); -1: the one with the fewest edges of UV length 0 walked.
  int first_face = -1, first_corner = -1;
  // An edge point as the start (vertex -1): the point `at` (exact, in the chart of face edge / 3)
  // strictly inside the mesh edge of halfedge `edge`; the line leaves it into that face, and
  // `direction` is in that face's chart. The line's first point is that edge point, named by the
  // other halfedge of the edge (the face a curve arriving there leaves) where there is one.
  int edge = -1;
  Vec2 at;
  // An edge point as the end (target -1): the line ends where it reaches the mesh edge of
  // halfedge `target_edge` (either of its two), which must be exactly at start + direction,
  // strictly inside the edge.
  int target_edge = -1;
};

// Throws AlgorithmError (`name` names the curve) when the line runs into a
// cone or corner other than its target, does not end exactly at its target
// (vertex or edge point), leaves through the boundary when it has a target, or
// does not end; and when an edge-point start is not inside its edge or its
// direction does not enter the face.
TracedLine trace_line(const SeamlessMesh& mesh, const LineStart& start, const std::string& name);

// The same curve the other way round (points and segments reversed, each edge point
// named by the halfedge of the face it now leaves).
TracedLine reversed(const SeamlessMesh& mesh, const TracedLine& line);

// Surface point of corner k of face f / of a chart point inside face f.
SurfacePoint corner_point(const SeamlessMesh& mesh, int face, int k);
// The curve point on halfedge h (3f+k) at lambda from its start (kind edge, in face f).
CurvePoint edge_point(const SeamlessMesh& mesh, int h, double lambda);
// Where the chart point p (of face h / 3) lies along halfedge h: 0 at its start, 1 at its end.
double lambda_on(const SeamlessMesh& mesh, int h, Vec2 p);
SurfacePoint face_point(const SeamlessMesh& mesh, int face, Vec2 uv);

}  // namespace tmq::embed
