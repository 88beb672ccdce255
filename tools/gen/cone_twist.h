// tmq-gen --twist-cones K: the surface round K cones twisted so that one
// patch corner at each spans far more on the surface than in the chart (as
// charts distorted near a cone have them, e.g. the shared duck's), for the
// tests of tmq-embed's corner bends. The parametrization does not change:
// only 3D positions move.
//
// K cones are drawn (SplitMix64 from --seed, Fisher-Yates over the cones in
// vertex order), each at least 2 rho apart from the cones drawn before, where
// rho is half the 3D distance from the cone to the nearest other cone or
// boundary vertex. Round a cone c (normal n: the area-weighted mean of its
// faces' normals), every vertex x closer than rho (in 3D) is written as height
// h along n and polar coordinates (r, theta) in the tangent plane; its angle
// becomes
//   theta + w(|x - c| / rho) (psi(theta) - theta),  w(t) = 1 - smoothstep((t - 0.25) / 0.75),
// at the same r and h, where psi is the piecewise linear map of the circle
// that widens the wedge between two consecutive quad edges at the cone that
// holds the most triangles (one triangle cannot span 180 degrees; cones with
// one triangle per wedge are skipped) to `share` of the full turn, the other
// wedges narrowed evenly. For every distance that is
// increasing in theta, so where the surface near the cone is a graph over the
// tangent plane (as at the corners of the cube) it stays one.
#pragma once
#include <cstdint>
#include <vector>

#include "formats/mesh.h"

namespace tmq {

struct ConeTwist {
  int cone = -1;
  int moved = 0;        // vertices moved
  double widest = 0;    // the widest patch corner at the cone on the surface afterwards (degrees)
};

// Throws UsageError when fewer than `count` cones qualify (interior, quad edges at them found).
std::vector<ConeTwist> twist_cones(TriMesh& mesh, int count, std::uint64_t seed, double share = 0.95);

}  // namespace tmq
