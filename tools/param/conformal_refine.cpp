#include "tools/param/conformal_refine.h"

#include <cmath>

namespace tmq {

void refine_conformal(SeamlessSolver& solver, const TriMesh& mesh, const Connectivity& conn,
                      const FaceFrames& frames, const Wedges& wedges,
                      const std::vector<double>& face_h, int iterations,
                      const StiffeningOptions& options, StiffeningResult& best) {
  const int nf = mesh.num_faces();
  double target_area = 0;
  for (int f = 0; f < nf; ++f) target_area += frames.area[f] * face_h[f] * face_h[f];
  std::vector<double> h(nf), angle(nf);
  for (int it = 0; it < iterations; ++it) {
    // Local step: per face the similarity nearest to the Jacobian (rows
    // grad u, grad v: map_gradients, frames.h); in the energy's convention a
    // similarity has grad u = s (cos t, sin t) and grad v = s (-sin t, cos t).
    double area = 0;
    for (int f = 0; f < nf; ++f) {
      Vec2 gu, gv;
      if (!map_gradients(frames, f, best.uv[wedges.corner_wedge[3 * f]], best.uv[wedges.corner_wedge[3 * f + 1]],
                         best.uv[wedges.corner_wedge[3 * f + 2]], gu, gv))
        gu = gv = Vec2{};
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
    if (next.flipped.size() > best.flipped.size()) break;
    best.uv = std::move(next.uv);
    best.y = std::move(next.y);
    best.flipped = std::move(next.flipped);
    best.weight = std::move(next.weight);
  }
}

}  // namespace tmq
