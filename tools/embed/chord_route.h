// The chord route (pipeline.md, "Embedding"): an embedding of the layout that
// needs no straight segment in a separatrix's homotopy class. Every cell of
// the coarse quad mesh lies in one T-mesh patch, and every T-mesh patch is a
// rectangle of the input chart, so every layout separatrix is a sequence of
// pieces (patch, entry, exit) whose ends are grid points on the patch's sides:
// a node of the T-mesh, or the point at k * l / q along an arc of parametric
// length l quantized to q (k = 1 .. q - 1; monotone along the arc, the same
// point seen from both of its patches; a run of nodes joined by arcs of q = 0
// is one grid point, the node of smallest id of the run on the side; at a
// layout node, one point for all separatrices through it: of the grid points
// merged into it, by default an interior point of an arc, else the node seen
// from the most cells round it, then the one of smallest id; then, node by
// node, the one that makes the separatrices through it shortest in their
// developments (node_points.h), so that a separatrix along a strip of q = 0
// keeps to one side of it instead of zig-zagging across; never one on the
// point of the node before or after it, and one whose pieces leave their
// T-mesh patch past a side that holds none of the node's points only when
// every candidate does). A grid point on the straight line between its neighbours along
// the separatrix is no waypoint (runs along an arc are one piece). Each
// piece is drawn as the straight chord of its patch's rectangle between its
// ends: a rectangle is convex, so the chord exists and stays in its patch, and
// two chords of one patch cross iff their ends interleave on its boundary,
// which is what the layout says. The deviation d is the displacement between
// the separatrix's ends, unchanged.
//
// The grid points are made vertices of a finer mesh (point_insertion.h: the
// same parametrization), so that the chords are traced exactly between mesh
// vertices as the waypoints of a bent route (embed.h, EmbedOptions::chords).
// Grid points are put on the sanitization grid along their arc (a shift of at
// most a quarter grid step), so that every chart carries them exactly.
//
// A boundary or feature arc runs along mesh edges (iso-lines of their faces'
// charts): its grid points are points on those edges, exact in the chart of the
// face on the arc's left, or mesh vertices; that face's chart relates to the
// arc's start chart by the one rigid map of the arc onto itself. A separatrix
// along a feature curve goes through the curve's own grid points, and a layout
// node on one takes a point on a feature curve (at a feature node, that node),
// also where strips of quantized width 0 lie between the curve and the cells on
// both sides (motorcycles parallel to the crease; their patch sides are there):
// the chart is carried across the arcs the coarse halfedge's transition crosses.
//
// Limit (refused with an AlgorithmError naming the arc): arcs of parametric
// length 0 with q > 0 (a patch of width 0 in the input, as in integer-grid maps
// whose cones share iso-lines) have no room for their interior grid points;
// two consecutive coarse vertices of a separatrix that are one point of the
// input (traces that coincide, as tmq-gen cones --n 17 at alpha 45 has them;
// at layout nodes only where no other candidate avoids it) would make cells of
// no width on the surface: refused naming the two (layout nodes where they
// are) and the T-mesh patches on either side there.
//
// Its steps, a file each: 1. where the grid points are on the input
// (chord_grid.h); 2. the points a coarse vertex may take, a layout node's
// candidates (chord_nodes.h); 3. per separatrix its passages through them,
// and the choice of the layout nodes' points (node_points.h, node_turns.h,
// strip_points.h); 4. which of its points are waypoints (chord_stops.h);
// 5. the waypoints made vertices of the finer mesh (point_insertion.h).
// chord_routes (chord_route.cpp) runs 3 and 5 and checks that no two
// consecutive coarse vertices of a separatrix are one point.
#pragma once
#include <vector>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/bent_route.h"
#include "tools/embed/chord_grid.h"
#include "tools/embed/point_insertion.h"
#include "tools/embed/quantized_layout.h"

namespace tmq::embed {

struct ChordRoutes {
  PointInsertion finer;                      // the input with the grid points made vertices
  std::vector<std::vector<Waypoint>> ways;   // per separatrix of layout.bc (boundary ones: none), on finer
  std::vector<Vec2> end_direction;           // per separatrix: its last unit's direction in its development
  long points = 0;                           // grid points inserted
};

// chord_grid_point (chord_grid.h): one grid point as the chord route places it.

// How the layout nodes' points are chosen (node_points.h).
struct ChordChoice {
  // before the lengths: the fewest first and last pieces of separatrices more than 15 degrees
  // off their directions at their cones (run_embed's second try, where the first fails: a patch
  // corner at a cone that the first or last piece opens to 180 degrees or more on the surface,
  // next to another cone, where no corner bend fits; tmq-gen cones --n 16 at alpha 45), and
  // pairs of consecutive nodes moved together (shorten_node_points' pairs: tmq-gen cones --n 18
  // at alpha 35)
  bool ends_along = false;
  // then (run_embed's third try, with ends_along, where the second fails): the nodes along each
  // separatrix chosen at once so that it turns by no more than 45 degrees at its passages where
  // it can (node_turns.h: a strip of q = 0 crossed between two nodes close along it turns the
  // piece steeply, and a crossing node there gets a corner of 180 degrees or more), a node that
  // merges two grid points also taking the points between them (strip_points.h)
  bool turns = false;
  // points of the input made vertices of the finer mesh too, after the grid points (run_embed's
  // last try: the edges at close cones split, cone_rings.h); not owned
  const std::vector<FacePoint>* extra_points = nullptr;
};

// Throws AlgorithmError naming the arc or separatrix for the limits above.
ChordRoutes chord_routes(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& mesh,
                         const ChordChoice& choice = {});

}  // namespace tmq::embed
