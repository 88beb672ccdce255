// The chord route's third choice of the layout nodes' points (chord_route.h,
// ChordChoice::turns): no sharp turn at a layout node. A separatrix that runs
// along a strip of quantized width 0 (positive parametric width) has two
// candidates at each node on it, one on either side of the strip; it must
// cross the strip somewhere, in the piece between two consecutive nodes on
// opposite sides. Where those two nodes are close along the strip the piece
// turns steeply across it, and at a crossing node there the corner between
// the turned piece and the separatrix crossing it opens to 180 degrees or
// more (the shared block through tmq-param --feature-angle 40 at alpha 35: a
// strip 1.03 wide crossed between nodes 0.26 apart, a turn of 76 degrees in
// the chart, a corner of 180.9, an inverted quad). The single and pair moves
// of shorten_node_points cannot get out of that: moving one node to the other
// side only moves the steep crossing to the next piece, and the gentle
// crossing (nodes 2.8 apart, 20 degrees) lies six nodes on.
//
// Here, separatrix by separatrix, the points of all the nodes along it are
// chosen at once by dynamic programming along its passages (a state per pair
// of consecutive candidates, so that the turn at each passage is known),
// ranking the points (lexicographic, the fewer the better) by: pieces of
// length 0, pieces off their patch (NodePassage::off), steep first and last
// pieces (NodePath::start_dir / end_dir), the sum of the turns' excess over
// `sharp_degrees` at the passages, and length. The other separatrices through
// those nodes count with their neighbouring points as they are. A separatrix's
// new points are kept only when the rank of all separatrices together is
// better (so the sweeps end), and the result depends on nothing but the
// input. A node that a separatrix passes more than once keeps its point there.
#pragma once
#include <map>
#include <vector>

#include "tools/embed/node_points.h"

namespace tmq::embed {

// The rank of the whole choice (all paths), as straighten_node_points compares it: better_than
// with a gain of 1e-9 (its dynamic programming: less with a gain of 0).
using TurnRank = NodeRank;
TurnRank turn_rank(const std::vector<NodePath>& paths, const std::map<int, GridKey>& choice, double sharp_degrees);

// Rechooses the points of the nodes with more than one candidate, as above, starting from
// `choice`; returns the number of separatrices whose nodes moved.
long straighten_node_points(const std::vector<NodePath>& paths, std::map<int, GridKey>& choice,
                            double sharp_degrees = 45);

}  // namespace tmq::embed
