// Do the input's feature curves lie on the layout? (tmq-metrics layout, check
// `features on layout arcs`.) A feature edge (an `l` line of the input) is on
// the layout when its midpoint lies on one of the layout arcs' polylines
// (within 1e-7 of the bounding-box diagonal): the paper's layouts keep sharp
// features as layout arcs (Section 4.4), so every one of them must be covered.
#pragma once
#include <array>

#include "formats/layout.h"
#include "formats/seamless.h"

namespace tmq {

struct FeatureCoverage {
  long feature_edges = 0;
  long uncovered = 0;
  std::array<int, 2> first_uncovered{-1, -1};  // its mesh vertices
};

FeatureCoverage feature_edges_on_layout(const SeamlessMesh& m, const Layout& layout);

}  // namespace tmq
