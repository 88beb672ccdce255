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

// Sets the width of up to `count` strips to 0 (quads of those strips become
// segments in the map: zero-area, not folded, UV triangles, as in real
// integer-grid maps). Candidates are visited in an order drawn from
// SplitMix64(seed); a strip is taken only if no quad lies in it twice (a
// self-crossing strip would collapse that quad to a point), none of its quads
// is in or next to a strip already taken (crossing: a point; side by side:
// three vertices at one UV point), none touches the boundary, and the quads of
// all taken strips stay at most half of all quads. Returns the strips set to
// 0, ascending.
std::vector<int> zero_some_strips(const QuadMesh& mesh, const QuadTopology& topo,
                                  const QuadStrips& strips, int count, std::uint64_t seed,
                                  std::vector<double>& widths);

}  // namespace tmq
