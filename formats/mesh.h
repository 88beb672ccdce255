// The triangle-mesh data model shared by all tools.
//
//  TriMesh        what a file holds: positions, triangles, optional per-corner
//                 UVs, feature edges (OBJ `l` lines), and where each face came from.
//  Connectivity   corner-based halfedges: halfedge h = 3f+k runs from vertex
//                 faces[f][k] to faces[f][(k+1)%3]; it starts at corner h.
//                 twin[h] is the opposite halfedge, -1 on the boundary.
//  SeamlessMesh   a TriMesh with UVs + connectivity + per-halfedge transitions
//                 + vertex classification (cones, boundary corners) + the
//                 sanitization grid. Built by make_seamless_mesh() (seamless.h).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "formats/geometry.h"

namespace tmq {

struct TriMesh {
  std::vector<Vec3> positions;                 // #V
  std::vector<std::array<int, 3>> faces;       // #F, ccw vertex indices
  std::vector<Vec2> uvs;                       // empty, or 3*#F: uvs[3f+k] at corner k of f
  std::vector<std::array<int, 2>> feature_edges;  // vertex pairs (from `l` lines)
  std::string source;                          // file name for messages ("-" = stdin)
  std::vector<long> face_line;                 // source line of each face, or empty
  std::vector<long> feature_line;              // source line of each feature edge, or empty
  int welded_vertices = 0;                     // vertices merged by weld_equal_positions()

  int num_vertices() const { return static_cast<int>(positions.size()); }
  int num_faces() const { return static_cast<int>(faces.size()); }
  bool has_uvs() const { return !uvs.empty(); }
  // "face 12 (line 40)" or "face 12", for messages (which name the file first).
  std::string describe_face(int f) const;
};

// Merges vertices whose positions are exactly equal (== on every coordinate,
// so -0 == 0): the first occurrence is kept, the others are removed, and the
// surviving vertices keep their relative order (a stable, deterministic
// remap). Faces and feature edges are remapped. Adds the number of removed
// vertices to mesh.welded_vertices and returns it. UVs (per corner) are
// untouched, which is what makes cut meshes (positions duplicated along
// seams) become seamless meshes.
int weld_equal_positions(TriMesh& mesh);

// Vertices that no face uses (they are ignored by every stage).
int count_isolated_vertices(const TriMesh& mesh);

inline int face_of(int h) { return h / 3; }
inline int next_halfedge(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
inline int prev_halfedge(int h) { return h - h % 3 + (h % 3 + 2) % 3; }
// The corner (0..2) of face f at vertex v, or -1 when v is not a corner of f.
inline int corner_of(const TriMesh& m, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (m.faces[f][k] == v) return k;
  return -1;
}

struct Connectivity {
  std::vector<int> twin;            // per halfedge (3*#F), -1 = boundary
  std::vector<int> edge_of;         // per halfedge: undirected edge id
  std::vector<int> edge_halfedge;   // per edge: one halfedge (the boundary one, if any)
  // Per vertex: an outgoing halfedge. For a boundary vertex it is the outgoing
  // boundary halfedge (twin -1), so that rotating counter-clockwise with
  // h -> twin[prev_halfedge(h)] visits the whole (open) fan, ending when that
  // twin is -1. For an interior vertex the rotation returns to the start.
  std::vector<int> vertex_halfedge;
  std::vector<char> vertex_on_boundary;
  int num_edges() const { return static_cast<int>(edge_halfedge.size()); }
  bool is_boundary_halfedge(int h) const { return twin[h] < 0; }
};

}  // namespace tmq
