// tmq-gen --sliver-caps K: sliver triangles on sharp feature edges, the way
// badly shaped CAD triangulations have them (the shared block model: its
// creases zig-zag through caps whose three edges a dihedral test marks).
//
// K sharp feature edges a-b (the two faces' normals more than 60 degrees
// apart, a and b inside a feature curve: two feature edges each; drawn with SplitMix64 from --seed, Fisher-Yates over the candidates in
// edge order, no two in one face) each get a vertex m at their middle, moved
// off the crease by 1% of |ab| along the bisector of the two normals. The face
// (a, b, c) on one side becomes (a, m, c), (m, b, c) and the cap (a, b, m),
// whose angle at m is about 177.7 degrees; on a 90-degree crease the cap's
// normal is 45 degrees from the first side's and 135 from the other's, so a
// dihedral test at 40 degrees marks all three of its edges. UVs: m at the
// middle of a and b in the first side's chart, the cap in that chart (a
// zero-area UV triangle on the feature's iso-line), so the map stays exactly
// seamless; the feature line a-b becomes a-m, m-b. Meant as a plain mesh for
// tmq-param (--no-feature-lines --feature-angle 40): tmq-trace refuses a
// feature line through the zero-area cap ("the feature edges at vertex ... do
// not all leave it along iso-directions").
#pragma once
#include <cstdint>
#include <vector>

#include "formats/mesh.h"

namespace tmq {

struct SliverCap {
  int a = -1, b = -1, m = -1;  // the crease edge and the vertex added on it
  int cap = -1;                // the cap face (a, b, m)
};

// Throws UsageError when fewer than `count` sharp feature edges can take one.
std::vector<SliverCap> inject_sliver_caps(TriMesh& mesh, int count, std::uint64_t seed);

}  // namespace tmq
