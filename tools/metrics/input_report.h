// `tmq-metrics input`: what a user needs to know about a seamless mesh before
// running the pipeline (counts, genus, boundary, cones, seam residual before
// and after sanitization, folds, boundary alignment, the map's distortion) and whether the pipeline
// can use it.
#pragma once
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "formats/seamless.h"
#include "tools/metrics/map_distortion.h"

namespace tmq {

struct InputReportOptions {
  bool weld = true;           // weld exactly equal positions when reading
  SeamlessOptions seamless;   // tolerances, allow_folds, allow_unaligned_boundary
};

struct ComponentInfo {
  int faces = 0, vertices = 0, edges = 0, boundary_loops = 0;
  int euler_characteristic = 0;
  int genus = 0;              // (2 - chi - boundary loops) / 2
};

struct InputReport {
  std::string file;
  int vertices = 0;           // after welding
  int welded_vertices = 0;    // merged by welding
  int isolated_vertices = 0;
  int faces = 0, edges = 0, boundary_edges = 0, boundary_loops = 0, feature_edges = 0;
  std::vector<ComponentInfo> components;
  int euler_characteristic = 0;
  std::map<int, int> cones_by_valence;             // interior, valence != 4
  std::map<int, int> boundary_corners_by_valence;  // boundary, valence != 2
  int holonomy_valence_mismatches = 0;
  SanitizeReport sanitize;
  std::vector<int> folded_faces;       // signed UV area < 0 (first ones; all counted in sanitize)
  std::vector<int> degenerate_faces;   // == 0
  MapDistortion distortion;            // of the sanitized map (map_distortion.h)
  std::string contract_violation;      // "" when the sanitized mesh satisfies seamless.h
  std::vector<SeamlessDefect> defects; // why the pipeline cannot use it (empty: usable)
  int exit_code = 0;                   // 0, or the first defect's code
};

// Reads `path` (see read_mesh_file), builds the seamless mesh with keep_going
// (so that every defect is listed) and fills the report. Topology and parse
// errors throw (no report is possible then).
InputReport make_input_report(const std::string& path, const InputReportOptions& options = {});

// Human-readable report, one "key  value" line each, ending with a verdict line.
void write_input_report_text(std::ostream& out, const InputReport& report);
// The same content as one JSON object (stable key order, reals shortest round trip).
void write_input_report_json(std::ostream& out, const InputReport& report);

}  // namespace tmq
