// Patch corners that split a cone's surface angle (pipeline.md, "Embedding";
// issue 12). Where the chart is distorted near a cone, consecutive
// separatrices 90 degrees apart in the chart can be 180 or more apart on the
// surface, and no convex quad fills that corner. The separatrices near such a
// cone are redrawn through a map of a disk round it onto itself: in polar
// coordinates (r, phi) of the chart round the cone (phi the chart angle round
// it, r the chart distance),
//   H(r, phi) = (r, phi + (1 - s(r)) (psi(phi) - phi)),
// where psi is the piecewise linear map of the circle that takes each end's
// direction to the one whose surface angle splits the cone's surface angle
// in proportion to the chart angles between the ends (where that leaves a
// corner at least bend_from wide: between the ends' iso-lines, when that
// narrows it more; an end whose first piece is far off its iso-line, as a
// chord route's first chord to a grid point can be), and s rises smoothly
// from 0 (inside the first ring: the ends leave straight along their new
// directions) to 1 at radius R (H is the identity from there on). For every r
// the angle map is increasing, so H is a homeomorphism of the disk that fixes
// its boundary: every separatrix through the disk is redrawn by it, and all
// of them keep their crossings, their order along each other and their cyclic
// order at the cone. A separatrix's deviation d is a property of its end
// nodes and does not change. The redrawn curves are sampled and cut into one
// straight chord per face (a mesh vertex on a line that H leaves in place, a
// bent or chord route's waypoint, stays a point of the redrawn line) (exact positions are not claimed: the caller checks
// the crossings again and takes the routes back when they differ).
#pragma once
#include <vector>

#include "formats/seamless.h"
#include "tools/embed/line_tracer.h"

namespace tmq::embed {

// A bend's disk radius R is at most this share of the distance to the nearest vertex that is not
// clean (cone_disk.h: a cone of the mesh as near as 3 rings, as on integer-grid maps with close
// cones); cone_rings.h makes room where that leaves none.
constexpr double kBendCleanMargin = 0.9;

// A separatrix end at the cone: the index of its line and whether the line starts there.
struct ConeEnd {
  int line = -1;
  bool at_start = true;
  double iso_turn = 0;  // from its leaving direction to its iso-line (chart, radians, ccw)
};

struct CornerBend {
  std::vector<TracedLine> lines;  // per given line: its redrawn line; empty when it does not change
                                  // (no line at all when nothing was redrawn, moved == 0)
  std::vector<double> turn;       // per end: how far its leaving direction turned (chart, radians, ccw)
  double widest_before = 0;       // degrees, the widest patch corner on the surface
  double widest_after = 0;        // degrees (= before when nothing was redrawn)
  double radius = 0;              // R, in chart units (0: nothing redrawn)
  int moved = 0;                  // lines redrawn
};

// The bend at interior cone v (no UV edge of length 0 at it) with the given
// ends among `lines` (every separatrix line; empty ones are skipped), when
// its widest patch corner spans at least `bend_from` degrees on the surface
// and the split narrows it. Nothing is redrawn (moved == 0) when the corner
// is narrower, a line has both ends at v, no
// radius R (from 8 mean edge lengths at the cone, or 0.9 of the distance to
// the nearest singular, boundary or feature vertex when that is less, down to
// twice the first ring) gives a disk of regular interior vertices without
// feature edges, or a redrawn chord would run along a mesh edge or through a
// mesh vertex. A line's part outside the disk is kept as it is (also where it
// runs along mesh edges, as on integer-grid maps); a redrawn part may reach the
// line's other node (outside the disk).
CornerBend bend_cone_corners(const SeamlessMesh& mesh, int v, const std::vector<TracedLine>& lines,
                             const std::vector<ConeEnd>& ends, double bend_from);

// Curve point p in the chart of face f (a face it lies on); NaN when it does not.
Vec2 curve_point_uv(const SeamlessMesh& mesh, const CurvePoint& p, int f);

}  // namespace tmq::embed
