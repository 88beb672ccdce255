// Independent checks of a quantized T-mesh (paper, Section 4.1), used by
// tmq-quantize after every solve/apply and by tmq-metrics. They look only at
// the T-mesh and its q values, never at the ILP that produced them.
//
// Consistency: for every patch, the q-sums of opposite sides are equal
// (sides 0/2: the patch's quantized width, sides 1/3: its height).
//
// Validity: no two singular nodes (cones, boundary corners) coincide in the
// quantized parametrization. Two nodes are identified when
//   - an arc joining them has q = 0 (the paper's "arc path of quantized
//     length 0" is a chain of such arcs), or
//   - they lie on the two long sides of a patch of quantized width (height) 0
//     at the same quantized offset (the patch collapses to a segment and its
//     two sides fall onto each other).
// The identification is closed transitively (union-find). The second rule
// makes the check stronger than the zero-arc-path wording; Lemma 1's
// guarantee (a non-zero quantized difference between every pair of
// singularities) implies both. Near-linear time, no search over pairs.
#pragma once
#include <string>
#include <vector>

#include "formats/tmesh.h"

namespace tmq {

// A patch whose opposite sides differ: pair 0 = sides 0/2, pair 1 = sides 1/3.
struct InconsistentSides {
  int patch = -1;
  int pair = 0;
  long q_first = 0, q_second = 0;  // q-sum of side `pair` and of side `pair + 2`
};

// One step of a zero-length connection between two nodes.
struct ZeroLink {
  int from = -1, to = -1;  // nodes
  int arc = -1;            // the q = 0 arc, or -1
  int patch = -1;          // the collapsed patch (arc == -1), or -1
};

// Two singular nodes that coincide, with one zero-length connection between them.
struct CollapsedPair {
  int node_a = -1, node_b = -1;  // the two smallest singular nodes of a group, node_a < node_b
  int group_size = 0;            // singular nodes in the group (>= 2)
  std::vector<ZeroLink> path;    // from node_a to node_b
  bool through_patch() const;    // the path crosses a collapsed patch
};

struct QuantizationReport {
  bool quantized = false;               // every arc has q >= 0
  std::vector<int> unquantized_arcs;    // up to max_reports of them
  long n_unquantized = 0;
  std::vector<InconsistentSides> inconsistent;  // up to max_reports
  long n_inconsistent = 0;
  std::vector<CollapsedPair> collapsed;  // up to max_reports
  long n_collapsed_groups = 0;  // groups of >= 2 singular nodes that coincide
  long n_collapsed_nodes = 0;   // singular nodes in those groups
  long n_singular = 0;          // cones + corners
  long n_zero_arcs = 0;         // arcs with q = 0
  long n_collapsed_patches = 0; // patches of quantized width or height 0

  bool consistent() const { return quantized && n_inconsistent == 0; }
  bool valid() const { return quantized && n_collapsed_groups == 0; }
  bool ok() const { return consistent() && valid(); }
};

// Checks consistency and validity of the quantization stored in t.arcs[].q.
// Lists at most `max_reports` items of each kind (the counts are complete).
QuantizationReport check_quantization(const TMesh& t, size_t max_reports = 10);

// Human-readable lines, one per listed defect ("patch 7: sides 0 and 2 have
// q-sums 3 and 2", "cone node 3 and cone node 9 coincide: node 3 -arc 12 (q=0)->
// node 5 ~patch 4 (height 0)~ node 9"), then "... and N more" lines.
std::vector<std::string> describe_defects(const TMesh& t, const QuantizationReport& r);

}  // namespace tmq
