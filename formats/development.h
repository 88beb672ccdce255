// The parametric displacement of a path on the surface, developed through the
// transitions of a seamless mesh: what a separatrix's deviation d is measured by
// (paper Section 4), for a layout's polylines (tmq-metrics layout) and for
// tmq-embed's own check of a route's homotopy class.
#pragma once
#include <string>
#include <vector>

#include "formats/geometry.h"
#include "formats/layout.h"
#include "formats/seamless.h"

namespace tmq {

// The parametric displacement of a chain of surface points (face +
// barycentric), developed through the mesh's transitions into the chart of the
// first point's face (or of the second point's face when the first point is a
// vertex or edge point of it). Throws ParseError naming `what` when two
// consecutive points are in faces that share no vertex.
Vec2 developed_displacement(const SeamlessMesh& mesh, const std::vector<SurfacePoint>& points, const std::string& what);

// atan(|minor| / |major|) in degrees; 0 for the zero vector.
double deviation_degrees(Vec2 displacement);

}  // namespace tmq
