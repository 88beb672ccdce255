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
//
// Two rules come before the lengths (tmq-gen cones --n 14 at alpha 45, whose
// coinciding traces give T-mesh nodes on one point of the input in
// different layout nodes, and strips of width 0 in the input whose two
// sides' grid points fall apart along them): a candidate that puts a node
// on the point of the one before or after it along a separatrix (a piece of
// length 0: the cells between them would have no width on the surface) is
// never taken, and one that makes a piece leave its T-mesh patch past a side
// that holds none of the node's points (beyond_free_side) only when every
// candidate does. A chord of a patch's rectangle between two points on its
// boundary stays in it; a piece to a point past another side crosses what
// runs along that side, as the layout does not have it (three separatrices
// in one point). With start_dir / end_dir given (the chord route's second
// choice, ChordChoice::ends_along), the fewest first and last pieces more
// than 15 degrees off the separatrix's direction at its cone come next, so
// that the patch corners at the cones keep near their angles in the chart
// (the nodes in a 2 x 1 strip of q = 0 next to a cone: a separatrix from
// (1, 0) to (3, 4) through (1, 2) and (1, 3) reaches its end 63 degrees off
// its direction there; through (1, 2) and (3, 3), as long, along it).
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
  // per candidate (empty: 0 for all): of the two pieces at the passage (arriving, leaving), how
  // many leave their T-mesh patch past a side that holds none of the node's points
  std::vector<int> off;
};

// A separatrix in its development: its start, its end (none: it ends on the boundary, after its
// last passage) and its passages in order.
struct NodePath {
  Vec2 start;
  std::optional<Vec2> end;
  std::vector<NodePassage> passages;
  // the separatrix's directions at its start and at its end (both pointing along it; zero:
  // none), from which its first and last pieces had better not be steep (more than 15 degrees off)
  Vec2 start_dir, end_dir;
};

// choice: per layout node, its point (in: the default, for every node with a passage; out: the
// chosen one). Returns the number of moves.
// pairs: after each sweep of single moves, pairs of consecutive nodes along a separatrix (both
// with candidates) move together where that ranks them better (the chord route's second choice:
// a separatrix along a strip of q = 0 whose two nodes in a row sit on the far side, each as long
// on either side alone, zig-zags across it; tmq-gen cones --n 18 at alpha 35).
long shorten_node_points(const std::vector<NodePath>& paths, std::map<int, GridKey>& choice, bool pairs = false);

// The candidates x of a layout node in the chart of a T-mesh patch, the rectangle [0, W] x [0, H]
// (the node is on its boundary: some candidate is on a side or a corner): per candidate, 1 when it
// lies beyond a side on which no candidate lies (past a corner: beyond two sides, either one),
// so that a piece of that patch to it leaves the patch there; 0 on the boundary, or beyond a side
// that holds a candidate (across a strip of quantized width 0 along it). 1e-9 of the patch's size
// absorbs the roundings of the transitions.
std::vector<char> beyond_free_side(double W, double H, const std::vector<Vec2>& x);

// A rank of layout nodes' points (lexicographic, the fewer the better): pieces of length 0,
// pieces off their patch (NodePassage::off), steep first and last pieces (is_steep), the degrees
// of turn beyond a sharp limit summed over the passages (node_turns.h; 0 here), length.
struct NodeRank {
  bool ok = true;  // every passage counted has its point
  long degenerate = 0, off = 0, steep = 0;
  double excess = 0;
  double length = 0;
  // each count and sum; ok where both are
  NodeRank& operator+=(const NodeRank& o);
  NodeRank& operator-=(const NodeRank& o);
  // before o by the counts, then by excess, then by length, these two where they differ by more
  // than gain (gain 0: where they differ at all); ok is not looked at
  bool less(const NodeRank& o, double gain) const;
  // an ok rank before one that is not, then less
  bool better_than(const NodeRank& o, double gain) const;
};

// The candidate of a passage the choice takes (0 for a fixed one); -1 when it has none.
long chosen_candidate(const NodePassage& p, const std::map<int, GridKey>& choice);

// d is more than 15 degrees off direction dir (zero: no direction, never): a steep first or last
// piece (NodePath::start_dir / end_dir)
bool is_steep(Vec2 dir, Vec2 d);

}  // namespace tmq::embed
