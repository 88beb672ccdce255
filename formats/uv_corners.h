// Corner angles and zero-length UV edges of a seamless parametrization.
//
// Integer-grid maps often have zero-area UV triangles: a quad strip of width 0
// collapses its quads to segments, so the edges across the strip have UV
// length 0 and the triangles next to them are segments (not folded). The UV
// vectors alone then say neither the rotation of the transition across such an
// edge nor the angle of a corner at it. Both are taken as the limit of the
// strip of width -> 0 (a thin rectangle): the zero edge is perpendicular to the
// segment its triangle collapsed to, so
//   * a corner with exactly one zero-length edge spans pi/2 (the corner of the
//     thin rectangle), a corner between two collinear non-zero edges 0 or pi;
//   * across a zero-length edge a-b between faces (a,b,c) and (b,a,d) the
//     rotation maps c - a onto the direction of a - d (c and d lie on the two
//     sides of the collapsed edge, so their directions are opposite).
// A triangle collapsed to a point (all three corners equal) has no such limit:
// its corner angles and the rotations across its edges are undetermined.
#pragma once
#include "formats/geometry.h"

namespace tmq {

// The UV angle of a triangle's corner from edge vector `out` (to the next
// corner) counter-clockwise to `in` (to the previous corner): atan2 for a
// proper corner (negative for a folded triangle), 0 or pi for collinear
// non-zero edges, pi/2 when exactly one of the two is the zero vector.
// Returns false (angle undetermined) when both are zero.
bool uv_corner_angle(Vec2 out, Vec2 in, double& angle);

// The quarter turn r (0..3) of the transition across a zero-length edge:
// u_f = c - a in the first face's chart, u_g = d - a in the second's; r is the
// rotation for which rotate(u_f, r) points opposite to u_g, accepted when the
// angle between them is at most 30 degrees. Returns -1 if u_f or u_g is
// shorter than min_length or no rotation is that close.
int rotation_across_zero_edge(Vec2 u_f, Vec2 u_g, double min_length);

}  // namespace tmq
