// tmq-gen's whole computation: family -> quad mesh -> strips and widths ->
// charts -> triangle mesh with per-corner UVs, plus the statistics printed
// with --verbose. The result is checked against the family's expected cones
// and Poincare-Hopf before it is returned.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "formats/mesh.h"
#include "tools/gen/families.h"
#include "tools/gen/cone_twist.h"
#include "tools/gen/fold_inject.h"
#include "tools/gen/quad_strips.h"
#include "tools/gen/sliver_caps.h"

namespace tmq {

// The width of a hair strip (--hair-strips): 2^-21, half a float's step at 16, the offset the
// float-rounded UVs of the shared MIQ duck leave between cones on one integer iso-line.
constexpr double kHairWidth = 1.0 / (1 << 21);

struct GenerateOptions {
  Family family = Family::cube;
  FamilyParams params;
  WidthMode widths = WidthMode::unit;
  std::uint64_t seed = 1;
  int zero_strips = 0;  // strips of width 0 (zero-area UV triangles), see zero_some_strips
  // strips of width kHairWidth instead (chosen as the zero strips are; not with zero_strips): cones
  // a hair off each other's iso-lines, as float-rounded UVs of integer-grid maps have them
  int hair_strips = 0;
  std::string quads_file;  // non-empty: this quad mesh (read_quad_obj) instead of `family`
  int fold_cones = 0;      // folds injected next to this many cones (fold_inject.h), after the checks
  int sliver_caps = 0;     // sliver caps on this many sharp feature edges (sliver_caps.h), after the checks
  int twist_cones = 0;     // the surface twisted round this many cones (cone_twist.h), after the checks
};

struct GenerateStats {
  int num_vertices = 0;
  int num_quads = 0;
  int num_triangles = 0;
  int num_edges = 0;            // of the quad mesh
  int num_strips = 0;
  int num_boundary_edges = 0;   // of the quad mesh (= of the triangle mesh)
  int num_boundary_loops = 0;
  int num_feature_edges = 0;
  int euler_characteristic = 0; // of the surface (same for quads and triangles)
  double min_width = 0, max_width = 0;
  int num_zero_strips = 0;      // strips given width 0 (<= the requested number)
  int num_hair_strips = 0;      // strips given width kHairWidth (<= the requested number)
  ValenceHistogram cones;       // valence histograms and index sum (of the exact map)
  std::vector<ConeFold> cone_folds;  // --fold-cones: the cones and the vertices pushed over them
  int num_folded = 0;           // folded UV triangles of the output (0 without --fold-cones)
  std::vector<SliverCap> sliver_caps;  // --sliver-caps: the caps added
  std::vector<ConeTwist> cone_twists;  // --twist-cones: the cones, vertices moved, widest corner after
};

struct GenerateResult {
  TriMesh mesh;        // triangles 2q, 2q+1 from quad q; uvs per corner; features
  GenerateStats stats;
};

// Throws UsageError for bad parameters; AlgorithmError if a self-check fails
// (expected cones, Poincare-Hopf, chart layout): that would be a bug.
GenerateResult generate(const GenerateOptions& options);

// One line naming the parameters: "cube n=6 sub=1 widths=unit seed=1".
std::string describe_options(const GenerateOptions& options);

// Human-readable multi-line summary (counts, cones by valence), no trailing newline.
std::string describe_stats(const GenerateStats& stats);

// "3:8 5:12" (valence:count, ascending) or "none".
std::string format_histogram(const std::map<int, int>& histogram);

}  // namespace tmq
