// Convex patch corners at the cones (pipeline.md, "Embedding": split the
// cone's surface angle, not its chart angle). The separatrices ending at a
// cone divide its surface angle into the corners of the patches there; in a
// chart that is distorted near the cone a corner of 90 degrees in the
// parametrization can span 180 or more on the surface, where no convex quad
// fits. Such a separatrix end is moved onto another mesh edge at the cone: its
// route then starts (or ends) with that edge, through the edge's other vertex
// as a waypoint, and goes on straight as before. The separatrix's deviation d
// is the displacement between its end nodes in its homotopy class, so it does
// not change; the ends keep their cyclic order round the cone.
#pragma once
#include <functional>
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "tools/embed/bent_route.h"

namespace tmq::embed {

// The choice, on angles alone. `ends`: the positions of the separatrix ends
// round a closed fan of total angle `total` (radians, ascending in
// [0, total)); `candidates`: positions of the edges an end may move to.
// Each end keeps its position or moves to a candidate at most `max_move` away
// (either way round), the cyclic order is kept strictly, and:
//  1. the widest wedge is as small as it can be, but need not go below `good`;
//  2. then as few ends as possible move; 3. then by as little in total.
struct CornerSplit {
  std::vector<int> pick;             // per end: -1 kept, else the candidate it moves to
  double widest_before = 0, widest_after = 0;  // radians
};
// `allowed(end, candidate)`, when given, says which moves may be taken at all.
CornerSplit split_corners(const std::vector<double>& ends, double total, const std::vector<double>& candidates,
                          double max_move, double good,
                          const std::function<bool(int, int)>& allowed = nullptr);

// A separatrix end at a cone, as traced: the face it leaves the cone into
// (its first segment's face; for an end: the last segment's), its direction
// there leaving the cone (in that face's chart), the same direction in the
// separatrix's development, the cone's position in the development and the
// next point of its route from the cone (a waypoint or its other end).
// Only movable ends move (a separatrix to the boundary keeps its iso-line).
struct SeparatrixEnd {
  int separatrix = -1;
  bool at_start = true;
  int face = -1;
  Vec2 direction;
  Vec2 dev_direction, dev_cone, dev_next;
  bool movable = true;
};

// A moved end: the waypoint its route goes through next to the cone.
struct EndMove {
  int end = -1;  // index in the given ends
  Waypoint waypoint;
};

// Moves for the ends at cone vertex v (an interior vertex) when the widest
// patch corner there spans at least `split_from` degrees on the surface, to
// mesh edges whose other vertex is regular and interior, none of them an end's
// edge already, and lies between the cone and the route's next point along
// it, in the first half of the way (in the development: the route stays
// monotone, no zigzag, and keeps most of its direction); none
// when no choice narrows the widest corner. `widest_before`
// / `widest_after` (degrees, optional) report the widest corner.
// `passed` (optional): mesh vertices never taken as an edge's other vertex (the caller's: those
// two other separatrices pass through, a chord route's grid point where they cross: the moved end
// would meet both there, three separatrices in one point).
std::vector<EndMove> split_cone_corners(const SeamlessMesh& mesh, int v, const std::vector<SeparatrixEnd>& ends,
                                        double split_from, double* widest_before = nullptr,
                                        double* widest_after = nullptr,
                                        const std::function<bool(int)>& passed = nullptr);

}  // namespace tmq::embed
