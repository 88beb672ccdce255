// The seamless parametrization model: what tmq-trace and every later stage
// work on. Built from a TriMesh with UVs by make_seamless_mesh(), which (in
// outline; FORMATS.md "Seamless OBJ" numbers the steps 1-7 as the code runs them)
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
//    constant) in its face's chart (except the edges listed in
//    report.unaligned_edges, which are left as they are and exist only with
//    allow_unaligned_boundary or keep_going).
// validate.h: check_seamless_contract() verifies all of this.
// The algorithm, step by step, is documented in formats/FORMATS.md
// ("Seamless OBJ"), its steps in formats/seamless_steps.h (formats/seamless*.cpp).
#pragma once
#include <string>
#include <vector>

#include "formats/errors.h"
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
  // --- added by the implementation (all measured, none assumed)
  int seam_worst_edge = -1;          // edge of seam_residual_before (-1: no interior edge)
  int num_seam_edges_above_tolerance = 0;
  int num_cut_edges = 0;             // interior edges whose two sides' UVs differ
  double max_boundary_misalignment_ratio = 0;  // max min(|du|,|dv|)/|d| (check_seamless.py's measure)
  int boundary_worst_edge = -1;      // edge of max_boundary_misalignment
  std::vector<int> unaligned_edges;  // edges above boundary_tolerance (left unsnapped)
  int num_aligned_edges = 0;         // boundary + feature edges (snapped iso-lines)
  int num_folded_faces = 0;          // signed UV area < 0 (exact, after sanitization)
  int num_degenerate_faces = 0;      // signed UV area == 0 (accepted unless collapsed to a point)
  int holonomy_valence_mismatches = 0;  // interior vertices whose fan rotation != 4 - valence (mod 4)
  int poincare_hopf_sum = 0;         // sum (4 - valence) interior + (2 - valence) boundary
  int poincare_hopf_expected = 0;    // 4 * Euler characteristic
  int sinkless_components = 0;       // closed components without cones (solved from a root)
};

struct SeamlessOptions {
  bool weld = true;                 // (used by the readers) weld equal positions
  double seam_tolerance = 1e-5;     // relative to uv_extent: larger residual is refused
  double boundary_tolerance = 1e-5; // relative to uv_extent: larger misalignment is refused
  bool allow_folds = false;         // true: report folded (negative-area) UV triangles instead of refusing
  bool allow_unaligned_boundary = false;  // true: report instead of refusing
  // true: record every parametrization defect in SeamlessMesh::defects and go
  // on as far as possible (for reports such as `tmq-metrics input`);
  // topology errors still throw.
  bool keep_going = false;
};

// A parametrization defect found by make_seamless_mesh (with keep_going).
struct SeamlessDefect {
  ExitCode code = ExitCode::parametrization;
  std::string message;  // the same text the exception would carry
};

struct SeamlessMesh {
  TriMesh mesh;                     // UVs are the sanitized ones
  Connectivity conn;
  std::vector<Transition> transition;   // per halfedge; identity on boundary halfedges
  std::vector<VertexKind> vertex_kind;  // per vertex
  std::vector<int> vertex_valence;      // per vertex: UV angle sum in quarter turns
                                        // (4 regular interior, 2 regular boundary)
  std::vector<char> edge_is_feature;    // per edge (Connectivity::edge_of)
  std::vector<int> folded_faces;        // faces with negative signed UV area
                                        // (non-empty only with allow_folds / keep_going)
  std::vector<int> degenerate_faces;    // faces with zero signed UV area (accepted when
                                        // they are segments; see formats/uv_corners.h)
  std::vector<int> fan_rotation;        // per vertex: sum of the transitions' quarter
                                        // turns around its fan (interior), mod 4; 0 else
  std::vector<SeamlessDefect> defects;  // only with keep_going
  SanitizeReport report;

  int num_faces() const { return mesh.num_faces(); }
  int num_vertices() const { return mesh.num_vertices(); }
  Vec2 uv(int corner) const { return mesh.uvs[corner]; }
};

// Throws TopologyError / ParametrizationError with precise messages
// (which faces, edges, vertices; which file and line); ParseError for a
// non-finite UV or a feature edge that is not a mesh edge.
SeamlessMesh make_seamless_mesh(TriMesh mesh, const SeamlessOptions& options = {});

}  // namespace tmq
