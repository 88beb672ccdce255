#include "tools/param/flips.h"

#include <algorithm>
#include <cmath>

namespace tmq {

double signed_uv_area2(const Wedges& wedges, const std::vector<Vec2>& uv, int f) {
  const Vec2 a = uv[wedges.corner_wedge[3 * f]], b = uv[wedges.corner_wedge[3 * f + 1]],
             c = uv[wedges.corner_wedge[3 * f + 2]];
  return cross(b - a, c - a);
}

std::vector<int> flipped_faces(const TriMesh& mesh, const Wedges& wedges,
                               const std::vector<Vec2>& uv) {
  std::vector<int> out;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (!(signed_uv_area2(wedges, uv, f) > 0)) out.push_back(f);
  return out;
}

double face_distortion(const FaceFrames& frames, const Wedges& wedges,
                       const std::vector<Vec2>& uv, int f, double h) {
  const auto& p = frames.corner_xy[f];
  const Vec2 q0 = uv[wedges.corner_wedge[3 * f]], q1 = uv[wedges.corner_wedge[3 * f + 1]],
             q2 = uv[wedges.corner_wedge[3 * f + 2]];
  // J * [p1-p0, p2-p0] = [q1-q0, q2-q0]
  const Vec2 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const Vec2 d1 = q1 - q0, d2 = q2 - q0;
  const double det = cross(e1, e2);
  // inverse of [[e1.u, e2.u], [e1.v, e2.v]]
  const double i00 = e2.v / det, i01 = -e2.u / det, i10 = -e1.v / det, i11 = e1.u / det;
  const double a = d1.u * i00 + d2.u * i10, b = d1.u * i01 + d2.u * i11;
  const double c = d1.v * i00 + d2.v * i10, d = d1.v * i01 + d2.v * i11;
  const double E = (a + d) / 2, F = (a - d) / 2, G = (c + b) / 2, H = (c - b) / 2;
  const double Q = std::hypot(E, H), R = std::hypot(F, G);
  const double s1 = (Q + R) / h, s2 = (Q - R) / h;
  return std::fabs(s1 - 1) + std::fabs(s2 - 1);
}

StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& conn, const FaceFrames& frames,
                                       const Wedges& wedges, double h,
                                       const StiffeningOptions& options) {
  return solve_with_stiffening(solver, mesh, conn, frames, wedges,
                               std::vector<double>(mesh.num_faces(), h), options);
}

StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& conn, const FaceFrames& frames,
                                       const Wedges& wedges, const std::vector<double>& face_h,
                                       const StiffeningOptions& options) {
  return solve_with_stiffening(solver, mesh, conn, frames, wedges, face_h, {}, options);
}

namespace {

// The stiffening loop round solve(weights) (one of SeamlessSolver's solves); a face's distortion
// is measured against its face_h.
template <typename Solve>
StiffeningResult stiffen(SeamlessSolver& solver, const TriMesh& mesh, const FaceFrames& frames,
                         const Wedges& wedges, const std::vector<double>& face_h,
                         const StiffeningOptions& options, Solve solve) {
  const int nf = mesh.num_faces();
  std::vector<double> weight = options.initial_weight;
  if (static_cast<int>(weight.size()) != nf) weight.assign(nf, 1.0);
  StiffeningResult best;
  for (int round = 0; round <= options.max_rounds; ++round) {
    std::vector<Vec2> uv = solve(weight);
    std::vector<int> flipped = flipped_faces(mesh, wedges, uv);
    best.flips_per_round.push_back(static_cast<int>(flipped.size()));
    if (round == 0 || flipped.size() < best.flipped.size()) {
      best.uv = std::move(uv);
      best.y = solver.last_solution();
      best.flipped = std::move(flipped);
      best.weight = weight;
      best.best_round = round;
    }
    if (best.flipped.empty() || round == options.max_rounds) break;
    // Raise the weights multiplicatively by the distortion of the current
    // solution (flipped faces have the largest), then rescale so that the
    // smallest weight is 1; the ratio is capped at 1e8 for the conditioning.
    const std::vector<Vec2>& cur = best.best_round == round ? best.uv : uv;
    double lowest = 0;
    for (int f = 0; f < nf; ++f) {
      double d = face_distortion(frames, wedges, cur, f, face_h[f]);
      if (!std::isfinite(d)) d = 10;
      weight[f] *= 1 + options.strength * std::min(d, 10.0);
      lowest = f == 0 ? weight[f] : std::min(lowest, weight[f]);
    }
    for (double& w : weight) w = std::min(w / lowest, 1e8);
  }
  return best;
}

}  // namespace

StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& /*conn*/, const FaceFrames& frames,
                                       const Wedges& wedges, const std::vector<double>& face_h,
                                       const std::vector<double>& face_angle,
                                       const StiffeningOptions& options) {
  return stiffen(solver, mesh, frames, wedges, face_h, options, [&](const std::vector<double>& w) {
    return face_angle.empty() ? solver.solve(w, face_h) : solver.solve(w, face_h, face_angle);
  });
}

StiffeningResult solve_with_stiffening(SeamlessSolver& solver, const TriMesh& mesh,
                                       const Connectivity& /*conn*/, const FaceFrames& frames,
                                       const Wedges& wedges, const FaceTargets& targets,
                                       const std::vector<double>& face_h,
                                       const StiffeningOptions& options) {
  return stiffen(solver, mesh, frames, wedges, face_h, options,
                 [&](const std::vector<double>& w) { return solver.solve(w, targets); });
}

}  // namespace tmq
