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
// Degenerate T-meshes (the normal case where cones share iso-lines): nodes
// joined by arcs of parametric length 0 are one point (one vertex of the split),
// two traces on one iso-line (a patch of width 0 between them) one curve, and a
// patch of width or height 0 has no faces (point_ids and degenerate below, for
// SplitOptions).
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
  // for split_mesh (SplitOptions): per arc, per curve point, its id (-1 at a mesh vertex), and
  // per patch whether it has no area on the surface (exact width or height 0)
  std::vector<std::vector<int>> point_ids;
  std::vector<char> degenerate;
};

// Throws ParseError when the T-mesh was not traced from this mesh, AlgorithmError
// naming the arc for the cases above.
TMeshOnSurface tmesh_on_surface(const TMesh& t, const SeamlessMesh& mesh);

}  // namespace tmq::embed
