// Points between the two grid points of a layout node for the chord route's
// third choice (chord_route.h, ChordChoice::turns). A layout node that merges
// two grid points across a strip of quantized width 0 (positive parametric
// width) may lie anywhere on the segment between them: the strip is collapsed
// in the layout, and the separatrix crossing it there runs along that segment
// anyway. A separatrix that runs along such a strip and must get from one side
// of it to the other (its end cone lies past the far side) then crosses it
// gradually, node by node, where the grid points alone leave only a steep
// piece between two nodes close along the strip (the shared block through
// tmq-param --feature-angle 40 at alpha 45: a strip 3.19 wide whose nodes lie
// at most 0.87 apart, every crossing a turn of 74 degrees or more, and a
// crossing node's corner of 182 degrees in the chart).
#pragma once
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "tools/embed/chord_grid.h"
#include "tools/embed/node_points.h"
#include "tools/embed/point_insertion.h"

namespace tmq::embed {

// Fractions k / kStripSteps (k = 1 .. kStripSteps - 1) of the way from a to b.
inline constexpr int kStripSteps = 8;

// The points at those fractions of the segment from a to b (grid points of the node, chord_grid.h,
// both with face_to_patch into one chart: the chord route's patch chart of the node's view), each
// located on the input by walking from a's face along the segment, put on the sanitization grid
// (step) in its face's chart; the key of point k is (kStripKey - vertex, k) from the candidate of
// smaller key, so that every passage of the node (coarse vertex `vertex`) names it alike. Points
// the walk does not reach (the boundary, a face of no area) are left out.
inline constexpr int kStripKey = -(1 << 29);
std::vector<GridView> points_between(const SeamlessMesh& mesh, const GridView& a, const GridView& b, int vertex,
                                     double step);

// The face of `mesh` at x (in the chart of face f0), walking from `from` (a point of f0's chart
// inside or on f0) along the straight segment to x through the transitions; *f0_to_face: f0's
// chart -> the face's. False when the walk leaves the mesh or does not end.
bool walk_to(const SeamlessMesh& mesh, int f0, Vec2 from, Vec2 x, int* face, Transition* f0_to_face);

}  // namespace tmq::embed
