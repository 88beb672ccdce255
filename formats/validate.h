// Independent verification of the SeamlessMesh contract (formats/seamless.h):
// used by the unit tests, by `tmq-metrics input`, and available to any stage
// that wants to assert its input.
#pragma once
#include <string>

#include "formats/seamless.h"

namespace tmq {

// Checks, with exact comparisons: every UV coordinate a multiple of grid/2 and
// |coordinate| <= 2^31 * grid; transition[h] maps both edge ends of face(h)'s
// corners onto face(twin h)'s, transition[twin h] == transition[h].inverse(),
// identity on boundary halfedges; the holonomy of every interior vertex fan
// is the identity when its rotation is 0, and fixes the vertex's UV otherwise
// (cones at exact fixed points); every boundary and feature edge is an
// iso-line in the charts of its face(s) (edges in report.unaligned_edges
// excepted). Returns "" when all hold, else a description of the first
// violation (naming the element).
std::string check_seamless_contract(const SeamlessMesh& mesh);

}  // namespace tmq
