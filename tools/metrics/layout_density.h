// What makes a layout dense (issue 14): separatrices that run far before they
// end at a singularity or the boundary, separatrices that wrap (cross the same
// separatrix more than once: in a disk two straight segments cross at most
// once, so a repeated crossing means the iso-line went round a handle or a
// group of cones), and the layout's strips (dual loops: chains of patches
// through opposite sides), the longest one and those that cross themselves.
// Measured on the layout alone (formats/layout.h); part of `tmq-metrics layout`
// (formats/FORMATS.md, "tmq-metrics layout report"). The patches' unit cells
// are counted too: a layout whose every patch is one cell has every grid line
// of its quantization on a separatrix (they spiral until they meet a cone).
#pragma once
#include <vector>

#include "formats/layout.h"

namespace tmq {

// Separatrices with more than this many arcs (pieces between consecutive
// layout nodes) count as long when no other bound is asked for.
constexpr int kDefaultLongSeparatrixArcs = 10;

struct LayoutDensity {
  int separatrices = 0;            // interior and to_boundary ones (not along the boundary)
  int longest = -1;                // the one with most arcs (first of equals), -1 if none
  int longest_arcs = 0;            // its arcs
  long longest_cells = 0;          // its quantized length (sum of its arcs' lengths)
  long max_cells = 0;              // the largest quantized length of any separatrix
  int long_bound = kDefaultLongSeparatrixArcs;
  int long_separatrices = 0;       // with more than long_bound arcs
  int wrapping_separatrices = 0;   // crossing one separatrix (itself included) more than once
  int max_pair_crossings = 0;      // most crossings between one pair of separatrices
  long cells = 0;                  // sum of W x H over the patches: the quantization's unit cells;
                                   // #P == cells when every grid line is a separatrix (nothing coarse left)
  int strips = 0;                  // dual strips of the patches (closed or boundary to boundary)
  int longest_strip = 0;           // patch crossings of the longest strip
  int closed_strips = 0;           // strips that close (no boundary)
  int self_crossing_strips = 0;    // strips through some patch in both directions
  std::vector<int> arcs_per_separatrix;  // per separatrix of the layout (0 for boundary ones)
};

// long_bound >= 1. Throws AlgorithmError when a patch side's arc has no
// record in the layout (a layout that read_layout/check_layout accepts has).
LayoutDensity measure_layout_density(const Layout& layout, int long_bound = kDefaultLongSeparatrixArcs);

}  // namespace tmq
