// `tmq-metrics layout`: the paper's Table 1 for one run, and the guarantees
// checked independently of the tools that produced the files.
//
// Inputs: the layout (formats/layout.h, written by tmq-embed), optionally the
// layout-aligned quad mesh (OBJ), the quantized T-mesh and the seamless input
// mesh the layout names (found as given, or next to the layout file), and the
// --stats logs of the run (run_stats.h) for the times.
//
// Definitions (formats/FORMATS.md, "tmq-metrics layout report"):
//   #P           patches of the layout
//   d            per separatrix, atan(|minor| / |major|) of its parametric
//                displacement, in degrees. Recomputed here from the input
//                parametrization: the separatrix's polylines are developed
//                through the mesh's exact transitions (sum of the UV steps,
//                each carried into the chart where the separatrix starts).
//   d_mean/d_max over the interior separatrices (singularity to singularity;
//                d_max also over the iso-lines to the boundary, whose d is 0)
//   MSJ_avg      mean over quads of the minimum corner scaled Jacobian, in 3D
//                (quad_quality.h)
//   #variables   classes of arcs that consistency forces equal (union-find over
//                patches whose opposite sides are single arcs), from the T-mesh
//   t_MCG, t_ILP from the tools' --stats output
#pragma once
#include "formats/development.h"
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/metrics/layout_density.h"
#include "tools/metrics/quad_quality.h"
#include "tools/metrics/run_stats.h"

namespace tmq {

enum class CheckStatus : char { pass, fail, skipped };
const char* to_string(CheckStatus s);

struct LayoutCheck {
  std::string name;    // e.g. "no T-junctions"
  CheckStatus status = CheckStatus::skipped;
  std::string detail;  // what was checked, or the first offender, or why skipped
};

struct LayoutReportOptions {
  std::string quads;              // quad mesh OBJ, empty = none
  std::string tmesh;              // empty: the layout's `tmesh` line
  std::string input;              // empty: the layout's `input` line
  std::vector<std::string> stats; // --stats logs of the run
  std::string model;              // empty: the input file's base name
  bool weld = true;               // reading the input mesh
  double d_tolerance = 1e-6;      // degrees: recomputed vs stored d
  int long_separatrix_arcs = kDefaultLongSeparatrixArcs;  // layout_density.h
};

struct LayoutReport {
  std::string file, model;
  std::string tmesh_file, input_file, quads_file;  // resolved paths, empty if not used
  // Table 1
  int faces = 0;
  int cones = 0, corners = 0;          // input singularities (from the mesh, else the layout)
  std::map<int, int> cones_by_valence;
  double alpha = 0;                     // the alpha of the run (quantize's, else the layout's)
  std::optional<int> traces, arcs, variables;  // from the T-mesh
  int patches = 0;                      // #P
  double d_mean = 0, d_max = 0;         // recomputed when the input is available, else stored
  bool d_recomputed = false;
  double d_mean_stored = 0, d_max_stored = 0;  // as written in the layout
  std::optional<double> msj_avg, msj_min;
  std::optional<long> quads;
  long inverted_quads = 0;
  std::optional<long> quad_base_complex_patches;  // patches of the quads' own base complex
  std::optional<double> t_mcg_ms, t_ilp_ms;
  // Layout counts
  int layout_nodes = 0, layout_arcs = 0, separatrices = 0, interior_separatrices = 0;
  std::vector<double> d_values;         // per separatrix (recomputed, or stored)
  LayoutDensity density;                // what makes it dense (layout_density.h)
  std::vector<LayoutCheck> checks;
  int exit_code = 0;                    // 0, or 7 when a check fails

  bool all_pass() const;
};

LayoutReport make_layout_report(const std::string& layout_path, const LayoutReportOptions& options);

// developed_displacement, deviation_degrees: formats/development.h

// #variables of the reduced ILP (Section 5.2): arc classes under consistency,
// without the classes of parametric length 0 (tmq-quantize fixes their q to 0).
int count_arc_classes(const TMesh& t);

void write_layout_report_text(std::ostream& out, const LayoutReport& r);
void write_layout_report_json(std::ostream& out, const LayoutReport& r);

}  // namespace tmq
