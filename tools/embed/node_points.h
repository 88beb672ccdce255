// The point of a layout node for the chord route (chord_route.h) where the
// node merges several grid points: T-mesh nodes joined by arcs of q = 0, on
// the two sides of a strip of quantized width 0 (the strip has positive
// parametric width). Every separatrix through such a node must take the same
// one of them. A pick by node id alone can put consecutive nodes of a
// separatrix that runs along the strip on alternate sides, so that it
// zig-zags across the strip, and the patches at it get corners near 0 and 180
// degrees (the shared rocker arm at alpha 5: 0.4 and 179.6 degrees in the
// parametrization, an inverted quad). Here each such node in turn (by id)
// moves to the candidate that makes the separatrices through it shortest in
// their developments, until none does; a move is taken only when it shortens
// them by more than 1e-9, so the total falls and this ends, and the result
// depends on nothing but the input (no hash order).
#pragma once
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "formats/geometry.h"

namespace tmq::embed {

// A grid point: node n as (-1 - n, 0), the point k units along arc a (from its `from`) as (a, k).
using GridKey = std::pair<int, long>;

// One passage of a separatrix through a grid point: fixed (node -1: one candidate), or through
// layout node `node` (its candidates, each where it lies in the separatrix's development).
struct NodePassage {
  int node = -1;
  std::vector<GridKey> keys;
  std::vector<Vec2> dev;
};

// A separatrix in its development: its start, its end (none: it ends on the boundary, after its
// last passage) and its passages in order.
struct NodePath {
  Vec2 start;
  std::optional<Vec2> end;
  std::vector<NodePassage> passages;
};

// choice: per layout node, its point (in: the default, for every node with a passage; out: the
// chosen one). Returns the number of moves.
long shorten_node_points(const std::vector<NodePath>& paths, std::map<int, GridKey>& choice);

// The candidate of a passage the choice takes (0 for a fixed one); -1 when it has none.
long chosen_candidate(const NodePassage& p, const std::map<int, GridKey>& choice);

}  // namespace tmq::embed
