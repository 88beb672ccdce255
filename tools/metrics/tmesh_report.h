// `tmq-metrics tmesh`: statistics and invariant checks of a T-mesh file
// (formats/FORMATS.md, "T-mesh"), and, when it is quantized, the independent
// consistency and validity checks of formats/quantization_check.h.
#pragma once
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "formats/quantization_check.h"
#include "formats/tmesh.h"

namespace tmq {

struct TMeshReport {
  std::string file;
  std::string input;  // the seamless mesh it was traced from
  double alpha = 0;
  int mesh_vertices = 0, mesh_faces = 0;
  std::map<std::string, int> nodes_by_kind;   // cone, corner, crossing, tjunction
  std::map<int, int> cones_by_valence;
  std::map<std::string, int> traces_by_kind;  // motorcycle, boundary, feature
  std::map<std::string, int> stops;           // motorcycles by stop reason
  int nodes = 0, traces = 0, arcs = 0, patches = 0, crossings = 0;
  int zero_length_arcs = 0;
  int degenerate_patches = 0;  // parametric W or H = 0 (zero-width strips)
  double total_trace_length = 0, max_trace_length = 0;
  int euler = 0;               // V - E + F of the T-mesh
  bool quantized = false;
  QuantizationReport quantization;       // valid only if quantized
  std::vector<std::string> defects;      // human-readable, from the checks
  long quantized_patches_nonzero = 0;    // patches with W > 0 and H > 0 after quantization
  int exit_code = 0;                     // 0, or 7 when a quantization check fails
};

// Reads and checks the file (throws the reader's ParseError on a broken invariant).
TMeshReport make_tmesh_report(const std::string& path);
void write_tmesh_report_text(std::ostream& out, const TMeshReport& r);
void write_tmesh_report_json(std::ostream& out, const TMeshReport& r);

}  // namespace tmq
