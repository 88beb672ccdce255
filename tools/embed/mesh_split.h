// Splits the triangle mesh along the layout arcs: every arc becomes a chain of
// mesh edges, every layout patch a set of triangles (labelled by flood fill
// between the arcs and checked to be exactly one region per patch).
// Inside each face the arcs are straight chords in the face's chart, so the
// pieces are convex polygons; each is cut into triangles around its centroid
// (no degenerate triangle from collinear points on a side).
#pragma once
#include <vector>

#include "formats/layout.h"
#include "formats/mesh.h"
#include "formats/seamless.h"
#include "tools/embed/embed.h"

namespace tmq::embed {

struct SplitMesh {
  TriMesh mesh;                        // positions (input vertices first, same ids) and faces, ccw
  std::vector<int> face_origin;        // per face: the input face it lies in
  std::vector<int> face_patch;         // per face: the layout patch
  std::vector<std::vector<int>> patch_faces;   // per layout patch: its faces, ascending
  std::vector<std::vector<int>> arc_vertices;  // per layout arc: its vertices from `from` to `to`
  std::vector<int> node_vertex;        // per layout node: its vertex
};

// Throws AlgorithmError naming the element when the arcs do not cut the
// surface into exactly the layout's patches.
SplitMesh split_mesh(const SeamlessMesh& mesh, const Layout& layout, const std::vector<ArcCurve>& curves);

}  // namespace tmq::embed
