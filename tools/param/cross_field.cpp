#include "tools/param/cross_field.h"

#include "tools/param/eigen_config.h"  // before Eigen

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>

#include "formats/errors.h"
#include "tools/param/curvature.h"

namespace tmq {

double power_field_edge_weight(const FaceFrames& fr, int h, int t) {
  const int f = face_of(h);
  const Vec2 d = fr.corner_xy[f][(h % 3 + 1) % 3] - fr.corner_xy[f][h % 3];
  return 3 * dot(d, d) / (fr.area[f] + fr.area[face_of(t)]);
}

namespace {

double edge_weight(const FaceFrames& fr, int h, int t) { return power_field_edge_weight(fr, h, t); }

// Deterministic pseudo-random value in [-1, 1) (splitmix64 of the index).
double hash_unit(uint64_t i) {
  uint64_t z = i + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

}  // namespace

double cross_field_energy(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                          const std::vector<double>& angle) {
  double e = 0;
  for (int h = 0; h < 3 * mesh.num_faces(); ++h) {
    const int t = conn.twin[h];
    if (t < h) continue;  // boundary (-1) or counted from the other side
    const std::complex<double> rho = std::polar(1.0, 4 * frames.transport_angle(h, conn.twin));
    const std::complex<double> uf = std::polar(1.0, 4 * angle[face_of(h)]);
    const std::complex<double> ug = std::polar(1.0, 4 * angle[face_of(t)]);
    e += edge_weight(frames, h, t) * std::norm(rho * uf - ug);
  }
  return e;
}

CrossField compute_cross_field(const TriMesh& mesh, const Connectivity& conn,
                               const FaceFrames& frames, const FieldConstraints& constraints,
                               const CrossFieldOptions& options) {
  const int nf = mesh.num_faces();
  CrossField out;
  out.angle.assign(nf, 0.0);
  // Free faces get consecutive indices.
  std::vector<int> index(nf, -1);
  int n = 0;
  for (int f = 0; f < nf; ++f)
    if (!constraints.fixed[f]) index[f] = n++;
  std::vector<std::complex<double>> fixed_u(nf, 0.0);
  for (int f = 0; f < nf; ++f)
    if (constraints.fixed[f]) {
      fixed_u[f] = std::polar(1.0, 4 * constraints.angle[f]);
      out.angle[f] = constraints.angle[f];
    }
  if (n == 0) {
    out.energy = cross_field_energy(mesh, conn, frames, out.angle);
    return out;
  }
  using Complex = std::complex<double>;
  std::vector<Eigen::Triplet<Complex>> trip;
  trip.reserve(5 * static_cast<size_t>(nf));
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
  Eigen::VectorXd mass(n);
  double trace_a = 0, trace_m = 0;
  for (int f = 0; f < nf; ++f)
    if (index[f] >= 0) {
      mass[index[f]] = frames.area[f];
      trace_m += frames.area[f];
    }
  for (int h = 0; h < 3 * nf; ++h) {
    const int t = conn.twin[h];
    if (t < h) continue;
    const int f = face_of(h), g = face_of(t);
    const double w = edge_weight(frames, h, t);
    const Complex rho = std::polar(1.0, 4 * frames.transport_angle(h, conn.twin));
    // w |rho u_f - u_g|^2 = w|u_f|^2 + w|u_g|^2 - 2 Re(conj(u_g) w rho u_f)
    const int i = index[f], j = index[g];
    if (i >= 0) trip.emplace_back(i, i, w), trace_a += w;
    if (j >= 0) trip.emplace_back(j, j, w), trace_a += w;
    if (i >= 0 && j >= 0) {
      trip.emplace_back(j, i, -w * rho);
      trip.emplace_back(i, j, -w * std::conj(rho));
    } else if (i >= 0 && j < 0) {
      rhs[i] += w * std::conj(rho) * fixed_u[g];
    } else if (j >= 0 && i < 0) {
      rhs[j] += w * rho * fixed_u[f];
    }
  }
  const double kappa = trace_m > 0 ? trace_a / trace_m : 1.0;
  std::vector<std::complex<double>> q;
  if (options.curvature_weight > 0) q = principal_direction_field(mesh, conn, frames, options.curvature);
  // A flat mesh has no principal directions (q = 0): the smoothest field then.
  const bool curvature = std::any_of(q.begin(), q.end(), [](std::complex<double> z) { return z != 0.0; });
  const bool eigen = constraints.num_fixed == 0 && !curvature;
  if (curvature) {
    const double s = options.curvature_weight * kappa;
    for (int f = 0; f < nf; ++f)
      if (index[f] >= 0) {
        trip.emplace_back(index[f], index[f], s * frames.area[f]);
        rhs[index[f]] += s * frames.area[f] * q[f];
      }
  }
  if (eigen) {
    // Small shift: A itself is singular when a parallel field exists.
    const double shift = 1e-9 * kappa;
    for (int i = 0; i < n; ++i) trip.emplace_back(i, i, shift * mass[i]);
  }
  Eigen::SparseMatrix<Complex> A(n, n);
  A.setFromTriplets(trip.begin(), trip.end());
  // (The face graph has degree 3: small fronts, where Eigen's simplicial
  // factorization is faster than the multifrontal one of the Poisson system.)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>> solver;
  solver.compute(A);
  if (solver.info() != Eigen::Success)
    throw AlgorithmError("cross field: factorization of the power-field matrix failed (" +
                             std::to_string(n) + " unknowns)",
                         mesh.source);
  Eigen::VectorXcd x;
  if (!eigen) {
    x = solver.solve(rhs);
  } else {
    out.eigen = true;
    x.resize(n);
    for (int i = 0; i < n; ++i)
      x[i] = Complex(hash_unit(2 * static_cast<uint64_t>(i)),
                     hash_unit(2 * static_cast<uint64_t>(i) + 1));
    auto mnorm = [&](const Eigen::VectorXcd& y) {
      return std::sqrt((y.cwiseAbs2().cwiseProduct(mass)).sum());
    };
    x /= mnorm(x);
    for (int it = 0; it < options.max_iterations; ++it) {
      Eigen::VectorXcd y = solver.solve(mass.cast<Complex>().cwiseProduct(x));
      y /= mnorm(y);
      const double change = mnorm(y - x);
      x = y;
      out.iterations = it + 1;
      if (change < 1e-6) break;
    }
  }
  if (!x.allFinite())
    throw AlgorithmError("cross field: the power-field solve failed", mesh.source);
  for (int f = 0; f < nf; ++f)
    if (index[f] >= 0) out.angle[f] = std::arg(x[index[f]]) / 4;
  out.energy = cross_field_energy(mesh, conn, frames, out.angle);
  return out;
}

}  // namespace tmq
