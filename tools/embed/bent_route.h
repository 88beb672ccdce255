// Bent separatrices: where the straight segment of a separatrix in the input
// parametrization passes cones of the patches along it on the other side than
// the layout has them (so no straight segment is in its homotopy class), a
// route through one mesh vertex next to each such cone, on the layout's side
// of it, straight in the parametrization in between. Positions are in the
// separatrix's development (the chart of its first cell's T-mesh patch,
// continued along its cells).
#pragma once
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/patch_frames.h"

namespace tmq::embed {

// A cone the straight segment passes on the wrong side.
struct WrongCone {
  int node = -1;          // T-mesh node
  Vec2 pos;               // in the development
  double tt = 0;          // where it is along the segment (0..1)
  int side = 0;           // the side of the route the layout has it on (+1 left, -1 right)
  int patch = -1, corner = -1;  // a T-mesh patch along the separatrix with the cone at this corner
  Transition dev_to_patch;      // development -> that patch's chart
};

// A vertex the route passes through.
struct Waypoint {
  int vertex = -1;
  int face = -1;          // a face at it, whose chart face_to_dev carries into the development
  Vec2 dev;               // its position in the development
  Transition face_to_dev;
};

// One waypoint per cone, in order along the segment from `from` to `to`: of
// the mesh vertices of the cone's faces inside its corner of the patch (regular,
// interior), the nearest to the cone that leaves it on its side of both the
// piece arriving at the waypoint and the straight line on to `to`. False when
// some cone has none (or an arc of its corner does not leave it).
bool bent_route_waypoints(const TMesh& t, const PatchFrames& frames, const SeamlessMesh& mesh, Vec2 from, Vec2 to,
                          std::vector<WrongCone> cones, std::vector<Waypoint>& waypoints);

}  // namespace tmq::embed
