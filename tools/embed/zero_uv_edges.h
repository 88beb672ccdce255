// Mesh edges of UV length 0: a strip of width 0 in an integer-grid map (zero-area,
// not folded, UV triangles) puts the vertices on its two sides at one UV point,
// joined by edges that have a length on the surface but none in the charts. The
// vertices joined that way form a cluster at one point of the parametrization:
// the iso-directions there are shared out among their corners (tmq-trace starts a
// cone's traces round the whole cluster), so a curve that reaches the point at one
// vertex of the cluster may have to leave it at another, along those edges.
#pragma once
#include <vector>

#include "formats/seamless.h"

namespace tmq::embed {

// An edge of UV length 0 walked from corner `from_corner` to `to_corner` of `face`.
// The face is the one whose halfedge runs from the step's first vertex to its
// second (corner to_corner == from_corner + 1), so that from the first vertex the
// edge is the first edge of its corner there.
struct ZeroEdgeStep {
  int face = -1, from_corner = -1, to_corner = -1;
};

// True when an edge at v has UV length 0.
bool has_zero_uv_edge(const SeamlessMesh& mesh, int v);

// The vertices joined to v by paths of UV edges of length 0, v first, in
// breadth-first order (deterministic); just {v} when there are none.
std::vector<int> zero_uv_cluster(const SeamlessMesh& mesh, int v);

// The shortest path from vertex a to vertex b along UV edges of length 0
// (breadth-first, deterministic), in *path (empty when a == b); false when b is
// not in a's cluster.
bool zero_uv_path(const SeamlessMesh& mesh, int a, int b, std::vector<ZeroEdgeStep>* path);

// The corner of face f at vertex v, or else at a vertex of v's cluster; -1 when
// face f has no corner in the cluster.
int cluster_corner(const SeamlessMesh& mesh, int f, int v);

// The number of UV edges of length 0 on the shortest path from a to b (0 when
// a == b), -1 when b is not in a's cluster.
int zero_uv_distance(const SeamlessMesh& mesh, int a, int b);

// A mesh edge along which a curve can leave a UV point in a given direction:
// the first edge (corner -> corner + 1) of `corner` of `face`; `to_face` maps
// the chart the direction was given in onto the face's chart.
struct EdgeAlong {
  int face = -1, corner = -1;
  Transition to_face;
};

// Every mesh edge that leaves the UV point of corner c of face f along direction
// d (in f's chart), given the first: the first edge of that corner runs along d.
// Round a UV point where strips of width 0 meet, one direction of the charts is
// that of several mesh edges, at several vertices of the cluster (the two sides
// of a strip along it, its diagonals), separated by corners of angle 0 in the
// charts (zero-area triangles) and edges of UV length 0: the run of them round
// the point (zero_uv_edges.h's rotation: across an edge of UV length 0 on round
// the vertex at its other end). In rotation order from the given one: the given
// edge first, then those clockwise from it, then those counter-clockwise; just
// the given one where the charts have no such run.
std::vector<EdgeAlong> edges_along(const SeamlessMesh& mesh, int f, int c, Vec2 d);

}  // namespace tmq::embed
