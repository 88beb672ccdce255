// tmq-gen --fold-cones K: folds injected next to cones, a derived input for
// tmq-repair's tests (a fold whose repair region holds a cone, as on real
// inputs such as the shared duck).
//
// K cones are drawn (SplitMix64 from --seed, Fisher-Yates over the cones in
// vertex order), each with its two rings clear of the cones drawn before; every
// regular neighbour v of the cone c that is on no seam (one UV for all its
// corners), no boundary and no feature curve is pushed over the cone:
// uv(v) = uv(c) + 0.6 (uv(c) - uv(v)), in v's chart. The map stays seamless
// (v's corners move together), the cones and transitions stay, and the
// triangles of the cone's fan fold.
#pragma once
#include <cstdint>
#include <vector>

#include "formats/mesh.h"

namespace tmq {

struct ConeFold {
  int cone = -1;              // the cone
  std::vector<int> vertices;  // its neighbours pushed over it, ascending
};

// Throws UsageError when fewer than `count` cones have such a neighbour.
std::vector<ConeFold> inject_cone_folds(TriMesh& mesh, int count, std::uint64_t seed);

}  // namespace tmq
