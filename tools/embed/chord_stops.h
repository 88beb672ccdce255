// The chord route's fourth step (chord_route.h): which of a separatrix's grid
// points, once its layout nodes have their points, are waypoints of its route.
// A grid point on the straight line between its neighbours (the start, the end
// of an interior separatrix) is on the route without being a waypoint: runs
// along an arc become one piece, so that a separatrix leaves and reaches its
// cones along the whole of its first and last straight runs (where the corner
// split finds mesh edges to move its ends onto). Then a first (last) grid
// point more than 15 degrees off the separatrix's direction at its cone (a cone
// merged by arcs of q = 0 with the corner of the patch it leaves into) is
// skipped: the piece goes on to the next one, and the corner at the cone stays
// near its chart angle.
//
// Guarantees: the kept points are in their order along the separatrix; none is
// between its neighbours on one straight line (orient2d, exact); the first
// kept point is steep from the start only when it is the last one, and the
// last one steep to the end only when it is the only one.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "formats/geometry.h"

namespace tmq::embed {

// dev: the separatrix's grid points in its development, in order (consecutive ones distinct);
// start, end: its ends there (no end: it ends on the boundary, past its last grid point, which
// is then always kept unless it is between two others); start_dir, end_dir: its directions at its
// ends, along it (is_steep, node_points.h). Returns the indices into dev of the waypoints.
std::vector<size_t> chord_waypoints(Vec2 start, const std::optional<Vec2>& end, const std::vector<Vec2>& dev,
                                    Vec2 start_dir, Vec2 end_dir);

}  // namespace tmq::embed
