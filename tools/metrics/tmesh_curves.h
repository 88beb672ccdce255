// The T-mesh on the surface, for pictures: per arc a 3D polyline rebuilt from
// its embedding in the T-mesh file (start frame: face, exact uv, direction;
// the mesh halfedges it crosses) and the seamless mesh it was traced on.
// A motorcycle arc is an iso-line: in every face it crosses, its fixed
// coordinate is carried through the halfedge transitions and intersected with
// the crossed edge. Boundary and feature arcs run along their halfedges.
#pragma once
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"

namespace tmq {

// 3D position of a point given by face and barycentric coordinates.
Vec3 surface_position(const SeamlessMesh& mesh, int face, const std::array<double, 3>& bary);

// One polyline per arc of `t`, from node `from` to node `to` (both included).
// Throws ParseError when the T-mesh does not belong to the mesh (face or
// halfedge out of range, a halfedge not in the face the arc is in).
std::vector<std::vector<Vec3>> tmesh_arc_polylines(const SeamlessMesh& mesh, const TMesh& t);

}  // namespace tmq
