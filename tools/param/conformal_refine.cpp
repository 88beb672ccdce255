#include "tools/param/conformal_refine.h"

#include <cmath>

namespace tmq {

ConformalRefineResult refine_conformal(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& conn, const FaceFrames& frames,
                                       const Wedges& wedges, const std::vector<double>& face_h,
                                       int iterations, const StiffeningOptions& options,
                                       StiffeningResult& best) {
  ConformalRefineResult out;
  const int nf = mesh.num_faces();
  double target_area = 0;
  for (int f = 0; f < nf; ++f) target_area += frames.area[f] * face_h[f] * face_h[f];
  std::vector<double> h(nf), angle(nf);
  for (int it = 0; it < iterations; ++it) {
    // Local step: per face the similarity nearest to the Jacobian. With
    // corner 0 at the frame's origin, J [p1 p2] = [q1 - q0, q2 - q0]; in the
    // energy's convention a similarity has grad u = s (cos t, sin t) and
    // grad v = s (-sin t, cos t).
    double area = 0;
    for (int f = 0; f < nf; ++f) {
      const Vec2 p1 = frames.corner_xy[f][1], p2 = frames.corner_xy[f][2];
      const double det = p1.u * p2.v - p1.v * p2.u;
      const Vec2 q0 = best.uv[wedges.corner_wedge[3 * f]], q1 = best.uv[wedges.corner_wedge[3 * f + 1]],
                 q2 = best.uv[wedges.corner_wedge[3 * f + 2]];
      auto gradient = [&](int axis) {
        const double d1 = q1[axis] - q0[axis], d2 = q2[axis] - q0[axis];
        return Vec2{(d1 * p2.v - d2 * p1.v) / det, (p1.u * d2 - p2.u * d1) / det};
      };
      const Vec2 gu = gradient(0), gv = gradient(1);
      const double p = (gu.u + gv.v) / 2, q = (gu.v - gv.u) / 2;
      h[f] = std::hypot(p, q);
      angle[f] = std::atan2(q, p);
      area += frames.area[f] * h[f] * h[f];
    }
    if (!(area > 0)) break;
    const double c = std::sqrt(target_area / area);
    for (double& x : h) x *= c;
    // Global step: the same Poisson problem with these targets (and its
    // stiffening loop, as for the first solve).
    StiffeningOptions so = options;
    so.initial_weight = best.weight;  // the weights that kept the last solution unfolded
    StiffeningResult next = solve_with_stiffening(solver, mesh, conn, frames, wedges, h, angle, so);
    ++out.tried;
    if (next.flipped.size() > best.flipped.size()) break;
    best.uv = std::move(next.uv);
    best.y = std::move(next.y);
    best.flipped = std::move(next.flipped);
    best.weight = std::move(next.weight);
    ++out.iterations;
  }
  return out;
}

}  // namespace tmq
