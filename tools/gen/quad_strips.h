// Quad strips (dual chords) of a quad mesh and their widths.
// A strip is a class of edges under "opposite edges of a quad are in the same
// strip" (union-find over the two pairs of opposite edges of every quad). In a
// seamless map built from the quad mesh every edge of a strip has the same
// parametric length, the strip's width; a quad (a,b,c,d) becomes the
// rectangle width(strip of ab) x width(strip of bc).
#pragma once
#include <cstdint>
#include <vector>

#include "tools/gen/quad_mesh.h"

namespace tmq {

struct QuadStrips {
  std::vector<int> strip_of_edge;  // per undirected edge (QuadTopology numbering)
  int num_strips = 0;              // strips numbered by their smallest edge id
};

QuadStrips find_quad_strips(const QuadMesh& mesh, const QuadTopology& topo);

enum class WidthMode { unit, random };

// Width per strip. unit: 1 (an integer-grid map). random: k/64 with k uniform
// in [32, 128] drawn in strip order from SplitMix64(seed) -- dyadic, so every
// UV coordinate built from them is exact in double.
std::vector<double> strip_widths(int num_strips, WidthMode mode, std::uint64_t seed);

}  // namespace tmq
