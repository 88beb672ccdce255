// A finer mesh for the chord route (chord_route.h): the input with given
// surface points made mesh vertices. A point inside a triangle splits it into
// three, a point on an edge splits the edge and both triangles at it. Every
// new triangle lies in its input face's chart (its corners keep that chart's
// coordinates; a point on an edge gets, in the face across, the position the
// edge's transition gives it, exactly), so the parametrization, its
// transitions, cones and every T-mesh chart are unchanged. The result is a
// Subdivision (subdivide.h): the T-mesh carried onto it and layout_to_input
// carry a layout back onto the input.
#pragma once
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/subdivide.h"

namespace tmq::embed {

// A point of the input: face f and its exact position in f's chart (inside f or on its boundary;
// coordinates on the sanitization grid, so that carrying it across an edge is exact).
struct FacePoint {
  int face = -1;
  Vec2 uv;
};

struct PointInsertion {
  Subdivision finer;                       // the finer mesh, the T-mesh on it, the way back
  std::vector<std::vector<int>> children;  // per input face: its finer faces
};

// Inserts the points in order (a point already a vertex, or equal to one inserted before, adds
// nothing; nor does one nearer than kSnap = 1e-5 times the UV extent to a vertex of the finer mesh in its
// face, an input corner or a point inserted before: it is put on that vertex, as the
// sanitization of the finer mesh could not tell the rotation across so short an edge). placed
// (when given): per point, where it is now in its face's chart. Throws AlgorithmError naming the point when it lies in no triangle of its face of
// positive area, or when the finer mesh is not seamless as the input.
PointInsertion insert_points(const SeamlessMesh& mesh, const TMesh& t, const std::vector<FacePoint>& points,
                             std::vector<Vec2>* placed = nullptr);

// The vertex of the finer mesh at input point p, and a finer face at it (its corner there has
// exactly p.uv); false when there is none.
bool inserted_vertex(const PointInsertion& s, FacePoint p, int* vertex, int* face);

}  // namespace tmq::embed
