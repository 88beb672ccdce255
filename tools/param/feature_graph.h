// The feature graph cleaned as curves, before it constrains the field.
//
// Detected by the dihedral angle, a crease of a badly shaped CAD triangulation
// zig-zags through sliver triangles: a sliver along the crease is almost a
// segment, its normal is noise, and the dihedral test marks edges of it on
// both sides of the true crease. As iso-lines, such doubled edges meet at an
// angle of a few degrees in one face (which the parametrization must open to a
// quarter turn or fold), and a sliver with three feature edges is a triangle
// bounded by iso-lines. Five rules make the graph a set of curves again, each
// change reported (in the order they run):
//
//  1. cap: a face whose three edges are features and whose largest angle is at
//     least 180 - sliver_angle degrees (a cap: its obtuse corner m lies on its
//     long edge). The crease cannot run through m along both short edges (the
//     cap would have two edges on one iso-line: zero area). When no other
//     feature edge meets m, the two short edges go and the long edge carries
//     the crease; else the long edge goes and rule 2 keeps one of the short
//     edges with the curve that continues at m.
//  2. doubled: two feature edges of one face meeting at a corner of less than
//     sliver_angle degrees are one crease drawn twice. The one whose far end is
//     a dead end (no other feature edge there) goes; when both or neither end
//     so, the one with the larger dihedral angle goes (the sliver strip between
//     the two is folded against its neighbours, which inflates the dihedral of
//     its edges); equal: the longer. Repeated until no face has such a pair.
//  3. parallel and 4. bridge (crease_strips.h): a crease detected twice along
//     a strip of slivers (two nearly parallel chains a small fraction of an
//     edge apart, sharing no face corner) keeps one chain; gaps a few edges
//     long where a crease's dihedral fell just below the feature angle are
//     bridged.
//  5. spur: a dangling chain left by rules 1-4 (starting at a vertex that lost
//     a feature edge and is now a curve end) shorter than spur_length is removed
//     up to the next vertex that is not an interior vertex of a curve.
//
// A face whose three feature edges are not a cap (a true triangle between
// three creases) and corners of at least sliver_angle are left alone (the
// iso-line sectors of iso_lines.h deal with what would fold there).
#pragma once
#include <string>
#include <vector>

#include "formats/mesh.h"
#include "tools/param/frames.h"

namespace tmq {

constexpr double kDefaultSliverAngle = 10;  // degrees

// Rules 3-4 (crease_strips.h): chains closer than kStripDistanceFraction of the
// spur length (the target edge length) are beside each other, and a run beside
// another chain counts from half the spur length; gaps are bridged by at most
// kBridgeEdges edges whose dihedral is at least kBridgeFraction of the
// feature angle, each within kBridgeTurnDeg of the crease's direction.
constexpr double kStripDistanceFraction = 0.05;
constexpr double kBridgeFraction = 0.8;
constexpr double kBridgeTurnDeg = 30;
constexpr int kBridgeEdges = 3;

struct FeatureGraphOptions {
  double sliver_angle_deg = kDefaultSliverAngle;  // 0 = no cleaning
  double spur_length = 0;  // model units; 0 = no spur removal (and no rule 3)
  double feature_angle_deg = 0;  // the detection threshold; 0 = no bridges (rule 4)
  bool crease_strips = true;     // rules 3-4 (false: the graph of rules 1, 2 and 5 alone)
};

struct FeatureGraphChange {
  enum class Rule { cap, doubled, spur, parallel, bridge };
  Rule rule = Rule::cap;
  int edge = -1;       // Connectivity edge id dropped (added: rule bridge)
  int face = -1;       // the face that decided it (-1 for a spur, parallel, bridge)
  std::string reason;  // one line naming the vertices, face, angles
  bool added = false;  // the edge became a feature edge (rule bridge)
};

struct FeatureGraphCleaning {
  std::vector<char> feature;  // per edge, after cleaning
  std::vector<FeatureGraphChange> changes;  // in the order they were made
  int caps = 0, doubled = 0, spur_edges = 0;
  int strips = 0, parallel_edges = 0;  // rule 3: chains made one, edges dropped
  int bridged_edges = 0;               // rules 3-4: edges added (joins and bridges)
  int straightened = 0;                // rules 3-4: sliver caps at added edges straightened
  int dropped = 0;                     // edges dropped by all rules
};

// Input: the mesh, its connectivity and frames (corner angles, normals),
// per edge the feature flags (never set on boundary edges).
// Output: the cleaned flags and the changes. Deterministic (faces and
// vertices in index order).
FeatureGraphCleaning clean_feature_graph(const TriMesh& mesh, const Connectivity& conn,
                                         const FaceFrames& frames,
                                         const std::vector<char>& feature,
                                         const FeatureGraphOptions& options);

}  // namespace tmq
