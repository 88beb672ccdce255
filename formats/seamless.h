// The seamless parametrization model: what tmq-trace and every later stage
// work on. Built from a TriMesh with UVs by make_seamless_mesh(), which
//   1. builds the connectivity (refusing non-manifold / non-orientable input),
//   2. finds per interior halfedge the quarter-turn rotation of its transition,
//   3. sanitizes (see below) so that the map is *exactly* seamless,
//   4. classifies vertices (cones, boundary corners) and feature edges,
//   5. validates (seam residual before sanitization, boundary alignment, folds).
//
// Sanitization (the contract later stages rely on):
//  * every UV coordinate is a multiple of grid/2, |coordinate| <= 2^31 * grid,
//    so sums and differences of up to ~2^20 coordinates are exact in double;
//  * transition[h] maps the chart of face(h) onto that of face(twin[h]) exactly:
//    for both end vertices of the edge, transition[h].apply(uv at the corner in
//    face(h)) == uv at the corner of the same vertex in face(twin[h]);
//    transition[twin[h]] == transition[h].inverse();
//  * every cone sits exactly at the fixed point of its fan's holonomy;
//  * every boundary edge and feature edge is exactly an iso-line (u or v
//    constant) in its face's chart.
#pragma once
#include <string>
#include <vector>

#include "formats/mesh.h"

namespace tmq {

enum class VertexKind : char {
  regular,          // interior, UV angle sum 2*pi
  cone,             // interior, angle sum k*pi/2 with k != 4
  boundary,         // on the boundary, angle sum pi
  boundary_corner,  // on the boundary, angle sum k*pi/2 with k != 2
};

struct SanitizeReport {
  double seam_residual_before = 0;   // max |T(uv_f) - uv_g| over interior edge ends
  double seam_residual_after = 0;    // always 0 after a successful sanitization
  double max_uv_displacement = 0;    // how far any corner UV was moved
  double max_boundary_misalignment = 0;  // max |delta of the iso coordinate| on boundary/feature edges, before
  double grid = 0;                   // the sanitization grid spacing
  double uv_extent = 0;              // max |coordinate| of the input UVs
};

struct SeamlessOptions {
  bool weld = true;                 // (used by the readers) weld equal positions
  double seam_tolerance = 1e-5;     // relative to uv_extent: larger residual is refused
  double boundary_tolerance = 1e-5; // relative to uv_extent: larger misalignment is refused
  bool allow_folds = false;         // true: report folded UV triangles instead of refusing
  bool allow_unaligned_boundary = false;  // true: report instead of refusing
};

struct SeamlessMesh {
  TriMesh mesh;                     // UVs are the sanitized ones
  Connectivity conn;
  std::vector<Transition> transition;   // per halfedge; identity on boundary halfedges
  std::vector<VertexKind> vertex_kind;  // per vertex
  std::vector<int> vertex_valence;      // per vertex: UV angle sum in quarter turns
                                        // (4 regular interior, 2 regular boundary)
  std::vector<char> edge_is_feature;    // per edge (Connectivity::edge_of)
  std::vector<int> folded_faces;        // faces with non-positive signed UV area
                                        // (non-empty only with allow_folds)
  SanitizeReport report;

  int num_faces() const { return mesh.num_faces(); }
  int num_vertices() const { return mesh.num_vertices(); }
  Vec2 uv(int corner) const { return mesh.uvs[corner]; }
};

// Throws TopologyError / ParametrizationError with precise messages
// (which faces, edges, vertices; which file and line).
SeamlessMesh make_seamless_mesh(TriMesh mesh, const SeamlessOptions& options = {});

}  // namespace tmq
