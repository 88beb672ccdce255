// A crease detected twice along a strip of slivers, and the gaps where its
// detection fell just below the threshold (rules 3 and 4 of feature_graph.h).
//
// A CAD model's sharp edge is often a fillet far narrower than a triangle: a
// strip of sliver triangles whose two long sides each turn by about half the
// crease's angle. The dihedral test then marks two nearly parallel chains a
// hair apart (on the shared block 2e-3 apart, the target edge 1.18), each
// broken where its dihedral dips just below the threshold. The chains share no
// face corner (rule 2 of feature_graph.h does not see them); as iso-lines they
// come out a hair apart, and the strip between them is a layout strip of width
// ~0. Two rules make such a strip one crease:
//
//  3. parallel: a vertex of chain C is beside chain D when it is a vertex of D,
//     or a face at it has a vertex of D, with an edge of D there (not at the
//     vertex) within `distance` of it and within parallel_angle of parallel to
//     C's edges at it. Edges of C with both ends beside D (at least one by
//     distance) are C's run beside D. When a run is at least `min_run` long or
//     all of C, C and D are one crease: of the two (both runs long enough), the
//     chain that leaves the strip at fewer places (edges with one end beside
//     the other chain) drops its run, else the one whose edges near the other
//     have the smaller mean dihedral angle (length-weighted), else the shorter
//     run, else the chain of the larger first edge id. Where the dropped chain
//     leaves the strip (an edge p-q of it with p beside the kept chain, q not),
//     the kept chain's dead end s next to q is joined to q by the mesh edge s-q
//     instead of p-q, when s-q continues the kept chain within bridge_turn.
//     Two chains with no such run whose dead ends s, t overlap side by side
//     (each beside the other's last edge, arriving from opposite sides) lose
//     the last edge of smaller dihedral (or the other, where only that one can
//     be joined), the other end joined to its far vertex.
//  4. bridge: two dead ends whose chains continue each other (each chain's
//     last edge and every edge of the path within bridge_turn of one
//     direction) joined by a mesh path of at most bridge_edges edges off the
//     feature graph, each with a dihedral of at least bridge_dihedral, are one
//     crease: the path becomes feature edges (fewest edges first, then the
//     largest smallest dihedral). Edges dropped by rules 1-3 are never used,
//     except that an added edge meeting a feature edge at the obtuse corner
//     (at least 180 - parallel_angle) of a sliver cap whose long edge is no
//     feature gives the crease to that long edge (the cap's three corners
//     would be on one iso-line): "caps straightened".
//
// Each change is one FeatureGraphChange (rule parallel: dropped, rule bridge:
// added). Deterministic: chains and vertices in index order.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/feature_graph.h"
#include "tools/param/frames.h"

namespace tmq {

struct CreaseStripOptions {
  double distance = 0;         // model units; 0 = rule 3 off
  double min_run = 0;          // model units
  double parallel_angle = 0;   // radians
  double bridge_dihedral = 0;  // radians; 0 = rule 4 and the joins of rule 3 off
  double bridge_turn = 0;      // radians
  int bridge_edges = 3;
};

struct CreaseStripCounts {
  int strips = 0;          // pairs of chains made one crease (rule 3)
  int parallel_edges = 0;  // edges dropped by rule 3
  int joins = 0;           // edges added by rule 3 where the dropped chain left the strip
  int bridges = 0;         // gaps bridged (rule 4)
  int bridge_edges = 0;    // edges added by rule 4
  int straightened = 0;    // sliver caps at added edges straightened (2 edges dropped, 1 added)
};

// fe: per edge the feature flags, changed in place; banned: per edge, 1 where an
// earlier rule dropped it (never added back); lost: per vertex, set where an
// edge is dropped (for the spur rule). Changes are appended to `changes`.
CreaseStripCounts merge_crease_strips(const TriMesh& mesh, const Connectivity& conn,
                                      const FaceFrames& frames, const CreaseStripOptions& options,
                                      const std::vector<char>& banned, std::vector<char>& fe,
                                      std::vector<char>& lost,
                                      std::vector<FeatureGraphChange>& changes);

}  // namespace tmq
