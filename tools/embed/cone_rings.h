// Room for the corner bends of cones with another singular vertex close by
// (issue 12; corner_bend.h). A corner bend redraws the separatrices round a
// cone through a map of a disk onto itself that turns them as a whole inside
// the cone's first ring and is the identity from radius R on; R stays below
// the nearest other singular, boundary or feature vertex. Where that vertex
// lies in the cone's first or second ring (close pairs of cones: the shared
// horse's two valence-3 cones 1.41 chart units apart, tmq-gen cones' rotated
// edges, cones 1 apart), R is not more than twice the first ring and no bend
// fits, however wide the corner is. The remedy is a finer mesh there: every
// edge at such a cone gets a point at a quarter (or less: a power of two) of
// the distance to the nearest such vertex, so that the first ring shrinks to
// that radius and the disk has room for the turn. The points are made mesh
// vertices (point_insertion.h: the same parametrization, every new triangle
// in its input face's chart, the layout carried back onto the input).
#pragma once
#include <vector>

#include "formats/seamless.h"
#include "tools/embed/point_insertion.h"

namespace tmq::embed {

// The share of the distance to the nearest vertex that is not clean (cone_disk.h) that the ring
// points are at most from their cone.
constexpr double kRingShare = 0.25;

// The points, in cone order, then round each cone: for every interior cone of `mesh` (no UV edge
// of length 0 at it) whose bend disk has no room (0.9 of the distance to the nearest vertex that
// is not clean is at most 2.2 times its longest edge in the chart), one point on each edge at it,
// at 2^-k of the edge (k >= 1, the largest such share at most kRingShare of that distance). Every
// point is exact in its face's chart (a dyadic share of an edge of dyadic UVs). Empty when no cone
// needs room.
std::vector<FacePoint> close_cone_ring_points(const SeamlessMesh& mesh);

}  // namespace tmq::embed
