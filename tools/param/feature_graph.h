// The feature graph cleaned as curves, before it constrains the field.
//
// Detected by the dihedral angle, a crease of a badly shaped CAD triangulation
// zig-zags through sliver triangles: a sliver along the crease is almost a
// segment, its normal is noise, and the dihedral test marks edges of it on
// both sides of the true crease. As iso-lines, such doubled edges meet at an
// angle of a few degrees in one face (which the parametrization must open to a
// quarter turn or fold), and a sliver with three feature edges is a triangle
// bounded by iso-lines. Three rules make the graph a set of curves again, each
// change reported:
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
//  3. spur: a dangling chain left by rules 1-2 (starting at a vertex that lost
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

struct FeatureGraphOptions {
  double sliver_angle_deg = kDefaultSliverAngle;  // 0 = no cleaning
  double spur_length = 0;  // model units; 0 = no spur removal
};

struct FeatureGraphChange {
  enum class Rule { cap, doubled, spur };
  Rule rule = Rule::cap;
  int edge = -1;       // Connectivity edge id dropped
  int face = -1;       // the face that decided it (-1 for a spur)
  std::string reason;  // one line naming the vertices, face, angles
};

struct FeatureGraphCleaning {
  std::vector<char> feature;  // per edge, after cleaning
  std::vector<FeatureGraphChange> changes;  // in the order they were made
  int caps = 0, doubled = 0, spur_edges = 0;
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
