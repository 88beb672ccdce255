#include "tools/param/cone_metric.h"

#include "tools/param/eigen_config.h"  // before Eigen

#include <Eigen/Sparse>
#include <cmath>
#include <string>

#include "formats/errors.h"
#include "tools/param/multifrontal.h"

namespace tmq {

std::vector<double> cone_metric_log_scale(const TriMesh& mesh, const Connectivity& conn,
                                          const FaceFrames& frames, const ConeSet& cones) {
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  constexpr double kPi = 3.14159265358979323846;
  std::vector<double> angle_sum(nv, 0.0);
  std::vector<char> used(nv, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      angle_sum[mesh.faces[f][k]] += frames.corner_angle[3 * f + k];
      used[mesh.faces[f][k]] = 1;
    }
  // The unknowns: every used vertex but the first (phi = 0 there; the
  // reduced Laplacian of a connected mesh is positive definite).
  std::vector<int> index(nv, -1);
  int n = 0, pinned = -1;
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    if (pinned < 0) {
      pinned = v;
      continue;
    }
    index[v] = n++;
  }
  std::vector<double> phi(nv, 0.0);
  if (n == 0) return phi;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < nv; ++v) {
    if (index[v] < 0) continue;
    const double full = conn.vertex_on_boundary[v] ? kPi : 2 * kPi;
    const double defect = full - angle_sum[v];
    const double target = full - cones.valence[v] * (kPi / 2);
    rhs[index[v]] = target - defect;
  }
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(12 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      // the edge opposite corner k, weighted by half the cotangent of its angle
      const double w = 0.5 / std::tan(frames.corner_angle[3 * f + k]);
      const int i = index[mesh.faces[f][(k + 1) % 3]], j = index[mesh.faces[f][(k + 2) % 3]];
      if (i >= 0) trip.emplace_back(i, i, w);
      if (j >= 0) trip.emplace_back(j, j, w);
      if (i >= 0 && j >= 0) {
        trip.emplace_back(i, j, -w);
        trip.emplace_back(j, i, -w);
      }
    }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(trip.begin(), trip.end());
  MultifrontalCholesky<double> chol;
  chol.analyze(L);
  if (!chol.factorize(L))
    throw AlgorithmError("cone metric: the cotangent Laplacian is not positive definite (" +
                             std::to_string(n) + " unknowns)",
                         mesh.source);
  const Eigen::VectorXd x = chol.solve(rhs);
  if (!x.allFinite()) throw AlgorithmError("cone metric: the scale is not finite", mesh.source);
  double mean = 0;
  int count = 0;
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    if (index[v] >= 0) phi[v] = x[index[v]];
    mean += phi[v];
    ++count;
  }
  mean /= count;
  for (int v = 0; v < nv; ++v)
    if (used[v]) phi[v] -= mean;
  return phi;
}

std::vector<double> cone_metric_face_scale(const TriMesh& mesh, const FaceFrames& frames,
                                           const std::vector<double>& log_scale, double h,
                                           double strength) {
  const int nf = mesh.num_faces();
  std::vector<double> face_phi(nf, 0.0);
  double area = 0, scaled = 0;
  for (int f = 0; f < nf; ++f) {
    const auto& F = mesh.faces[f];
    face_phi[f] = strength * (log_scale[F[0]] + log_scale[F[1]] + log_scale[F[2]]) / 3;
    area += frames.area[f];
    scaled += frames.area[f] * std::exp(2 * face_phi[f]);
  }
  const double c = area > 0 && scaled > 0 ? 0.5 * std::log(scaled / area) : 0;
  std::vector<double> out(nf);
  for (int f = 0; f < nf; ++f) out[f] = h * std::exp(face_phi[f] - c);
  return out;
}

}  // namespace tmq
