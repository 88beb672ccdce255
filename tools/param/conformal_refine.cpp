#include "tools/param/conformal_refine.h"

#include <algorithm>
#include <cmath>

namespace tmq {

namespace {

// The Jacobian with orthogonal rows nearest to (grad_u, grad_v) in the Frobenius norm
// (RefineTarget::orthogonal): with e = (cos t, sin t) and e' = (-sin t, cos t), the best a, b
// for a fixed t are grad_u . e and grad_v . e', and the t maximizing their squares' sum is half
// the argument of grad_u^2 - grad_v^2 (as complex numbers). False where the nearest one is not
// orientation-preserving (a or b <= 0).
bool nearest_orthogonal(Vec2 gu, Vec2 gv, double& a, double& b, double& t) {
  const double wu = gu.u * gu.u - gu.v * gu.v - (gv.u * gv.u - gv.v * gv.v);
  const double wv = 2 * gu.u * gu.v - 2 * gv.u * gv.v;
  t = std::atan2(wv, wu) / 2;
  Vec2 e{std::cos(t), std::sin(t)}, e2{-std::sin(t), std::cos(t)};
  a = dot(gu, e);
  b = dot(gv, e2);
  if (a + b < 0) {
    t += t > 0 ? -M_PI : M_PI;
    a = -a;
    b = -b;
  }
  if (!(a > 0 && b > 0)) return false;
  // the two spacings' ratio within kMaxOrthogonalStretch, their product kept
  const double r = std::clamp(a / b, 1 / kMaxOrthogonalStretch, kMaxOrthogonalStretch);
  const double g = std::sqrt(a * b);
  a = g * std::sqrt(r);
  b = g / std::sqrt(r);
  return true;
}

}  // namespace

void refine_conformal(SeamlessSolver& solver, const TriMesh& mesh, const Connectivity& conn,
                      const FaceFrames& frames, const Wedges& wedges,
                      const std::vector<double>& face_h, int iterations,
                      const StiffeningOptions& options, StiffeningResult& best, RefineTarget target) {
  const int nf = mesh.num_faces();
  double target_area = 0;
  for (int f = 0; f < nf; ++f) target_area += frames.area[f] * face_h[f] * face_h[f];
  std::vector<double> h(nf), angle(nf), stretch(nf, 1);
  for (int it = 0; it < iterations; ++it) {
    // Local step: per face the nearest target (RefineTarget) to the Jacobian (rows
    // grad u, grad v: map_gradients, frames.h); in the energy's convention a
    // similarity has grad u = s (cos t, sin t) and grad v = s (-sin t, cos t).
    double area = 0;
    for (int f = 0; f < nf; ++f) {
      Vec2 gu, gv;
      if (!map_gradients(frames, f, best.uv[wedges.corner_wedge[3 * f]], best.uv[wedges.corner_wedge[3 * f + 1]],
                         best.uv[wedges.corner_wedge[3 * f + 2]], gu, gv))
        gu = gv = Vec2{};
      double a = 0, b = 0, t = 0;
      if (target == RefineTarget::orthogonal && nearest_orthogonal(gu, gv, a, b, t)) {
        h[f] = std::sqrt(a * b);
        angle[f] = t;
        stretch[f] = std::sqrt(a / b);
      } else {
        const double p = (gu.u + gv.v) / 2, q = (gu.v - gv.u) / 2;
        h[f] = std::hypot(p, q);
        angle[f] = std::atan2(q, p);
        stretch[f] = 1;
      }
      area += frames.area[f] * h[f] * h[f];
    }
    if (!(area > 0)) break;
    const double c = std::sqrt(target_area / area);
    for (double& x : h) x *= c;
    // Global step: the same Poisson problem with these targets (and its
    // stiffening loop, as for the first solve).
    StiffeningOptions so = options;
    so.initial_weight = best.weight;  // the weights that kept the last solution unfolded
    StiffeningResult next;
    if (target == RefineTarget::similarity) {
      next = solve_with_stiffening(solver, mesh, conn, frames, wedges, h, angle, so);
    } else {
      FaceTargets goal;
      goal.grad_u.resize(nf);
      goal.grad_v.resize(nf);
      for (int f = 0; f < nf; ++f) {
        const double a = h[f] * stretch[f], b = h[f] / stretch[f];
        goal.grad_u[f] = a * Vec2{std::cos(angle[f]), std::sin(angle[f])};
        goal.grad_v[f] = b * Vec2{-std::sin(angle[f]), std::cos(angle[f])};
      }
      next = solve_with_stiffening(solver, mesh, conn, frames, wedges, goal, h, so);
    }
    if (next.flipped.size() > best.flipped.size()) {
      // a part of the step: best + lambda (next - best) for lambda = 1/2, 1/4, ..., the first
      // that folds no more than best (every constraint is linear in y, so each blend keeps
      // them all); none: the loop ends
      bool taken = false;
      for (int i = 1; i <= kRefineBlends && !taken; ++i) {
        const double lambda = std::ldexp(1.0, -i);
        Eigen::VectorXd y = best.y + lambda * (next.y - best.y);
        std::vector<Vec2> uv = solver.uv_of(y);
        std::vector<int> flipped = flipped_faces(mesh, wedges, uv);
        if (flipped.size() > best.flipped.size()) continue;
        best.uv = std::move(uv);
        best.y = std::move(y);
        best.flipped = std::move(flipped);
        taken = true;
      }
      if (!taken) break;
      continue;
    }
    best.uv = std::move(next.uv);
    best.y = std::move(next.y);
    best.flipped = std::move(next.flipped);
    best.weight = std::move(next.weight);
  }
}

}  // namespace tmq
