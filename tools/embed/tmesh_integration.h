// Step 1 of the re-parametrization route (pipeline.md, "Embedding", route 2):
// the T-mesh itself, unquantized, seen as a layout on the input mesh, so that
// split_mesh (mesh_split.h) cuts the triangle mesh exactly along the traced
// arcs and every T-mesh patch becomes a disk of the refined mesh.
//
// A motorcycle arc is an iso-line of the input parametrization: its curve is
// rebuilt from its start frame (face, exact uv, direction) by carrying the
// point through the transitions of the halfedges it crosses (TArc::path) and
// intersecting each crossed edge; where it passes a mesh vertex (the crossings
// of a vertex's fan at its end) the curve goes through the vertex, and between
// two vertices of one edge it runs along that edge. Boundary and feature arcs
// run along their mesh edges. Every decision is an exact comparison of the
// (sanitized, dyadic) chart coordinates.
//
// Not handled (refused with AlgorithmError naming the arc, for the caller to
// fall back or report): arcs of parametric length 0 (two nodes at one point of
// the surface) and two traces on one iso-line through the same face (a patch of
// width 0 between them): both need a strip of zero-area triangles that the
// split does not make.
#pragma once
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/embed.h"

namespace tmq::embed {

struct TMeshOnSurface {
  // nodes = the T-mesh's nodes (same ids: cones and corners with their vertex),
  // arcs = its arcs (same ids, separatrix = the arc's trace, length = q, 0 when
  // not quantized), patches = its patches (sides as given, corners their first
  // nodes, W x H the quantized sizes); no separatrices.
  Layout layout;
  std::vector<ArcCurve> curves;  // per arc, from its `from` node to its `to` node
};

// Throws ParseError when the T-mesh was not traced from this mesh, AlgorithmError
// naming the arc for the cases above.
TMeshOnSurface tmesh_on_surface(const TMesh& t, const SeamlessMesh& mesh);

}  // namespace tmq::embed
