// Boundary and feature edges as iso-lines of the parametrization.
//
// Around a vertex, the iso edges (boundary and feature edges) split the fan
// into sectors. The field predicts the parametric angle of each sector in
// quarter turns (its "valence"), like the valence of a boundary vertex in
// cones.h: each bounding edge is snapped to the nearest field axis. A sector
// of valence <= 0 (a narrow wedge between two features, a hairpin, a face
// with three feature edges) cannot be mapped without folding while both its
// edges are iso-lines: one of its feature edges is released (the shorter),
// until no such sector is left. Likewise a face with two iso edges along the
// same field axis (all three corners on one iso-line). Boundary edges are
// never released: at a boundary sector of valence <= 0 (a cusp, a spike
// narrower than 45 degrees) one of its two edges is turned to the other axis,
// which makes the sector a right angle; so is a boundary "ear" (a vertex with
// a single face) of valence >= 2, which no triangle can realize. The sector at
// the turned edge's other end gives up (takes) the quarter turn: the edge is
// the one nearer its other field axis, unless that end would then span k * 180
// degrees or more on the surface with k quarter turns in the chart (no convex
// quads fill it) where the other end would not. What is left is counted.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/features.h"
#include "tools/param/frames.h"

namespace tmq {

struct IsoRelaxation {
  std::vector<char> edge_is_iso;   // per edge: boundary, or feature kept as iso-line
  std::vector<int> released;       // feature edges released, in order
  std::vector<int> turned;         // boundary edges turned to the other axis (cusps)
  std::vector<long> snaps;         // per halfedge: iso_snaps(), with the turns applied
  int cusps = 0;                   // boundary sectors of valence <= 0 left
  int isolated = 0;                // of `released`: edges of isolated short creases
};

// The halfedge of edge e whose face's chart holds its iso constraint: one
// whose face follows e (constraints.primary_halfedge), else edge_halfedge[e].
int iso_reference_halfedge(const Connectivity& conn, const FieldConstraints& constraints, int e);

// Per halfedge (of every edge): its direction relative to its face's field in
// quarter turns, snapped once per edge at the reference halfedge and carried
// to the twin through the period jump, so that both faces agree.
std::vector<long> iso_snaps(const Connectivity& conn, const FaceFrames& frames,
                            const std::vector<double>& field_angle,
                            const FieldConstraints& constraints);

// Input: field angles per face (uncombed), constraints, per edge the feature flags.
IsoRelaxation relax_iso_edges(const TriMesh& mesh, const Connectivity& conn,
                              const FaceFrames& frames, const std::vector<double>& field_angle,
                              const FieldConstraints& constraints,
                              const std::vector<char>& edge_is_feature);

// After relax_iso_edges: a whole feature curve left with two dead ends (its
// ends meet no other iso edge, boundary or feature) shorter than max_length
// (model units) is released too, its edges in id order appended to
// r.released and counted in r.isolated. Releases above split creases: on a
// CAD triangulation such a piece is the edge of a fold-over sliver (a face
// folded back onto its neighbours, dihedral 130-180 degrees), no crease of the
// shape, and a layout of patches the target edge long keeps no arc that short
// (the ILP quantizes it to 0, so its edge lies on no layout arc). Returns the
// number of edges released.
int release_isolated_creases(const TriMesh& mesh, const Connectivity& conn,
                             const std::vector<char>& edge_is_feature, double max_length,
                             IsoRelaxation& r);

// Valences of the sectors of vertex v bounded by iso edges, counter-clockwise
// from the first (for a boundary vertex: from its outgoing boundary edge).
// Empty if no iso edge touches v.
std::vector<int> sector_valences(const Connectivity& conn, const FaceFrames& frames,
                                 const std::vector<double>& field_angle,
                                 const std::vector<long>& snaps,
                                 const std::vector<char>& edge_is_iso, int v);

struct IsoLines {
  std::vector<int> halfedge;  // per edge: the halfedge whose face's chart holds the
                              // constraint (-1: not an iso edge)
  std::vector<int> axis;      // per edge: 0 = u constant, 1 = v constant, -1 none
  int count = 0;
};

// The iso constraint of every iso edge, expressed in the chart of a face whose
// field follows it (constraints.primary_halfedge) when there is one, with the
// axis across the combed field direction it runs along.
// field_angle: the uncombed field (as for iso_snaps), combed_angle: after comb.
IsoLines assign_iso_lines(const Connectivity& conn, const FaceFrames& frames,
                          const std::vector<double>& field_angle,
                          const std::vector<double>& combed_angle,
                          const FieldConstraints& constraints, const IsoRelaxation& relaxed);

}  // namespace tmq
