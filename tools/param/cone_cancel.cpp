#include "tools/param/cone_cancel.h"

#include "tools/param/eigen_config.h"  // before Eigen

#include <Eigen/Sparse>
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <complex>
#include <cstdio>
#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <tuple>
#include <utility>

#include "formats/errors.h"
#include "tools/param/cross_field.h"
#include "tools/param/geodesic_ball.h"

namespace tmq {

namespace {

constexpr int kMaxSteps = 8;

int end_vertex(const TriMesh& mesh, int h) { return mesh.faces[face_of(h)][(h % 3 + 1) % 3]; }

// Coefficient of x_e (stored along edge_halfedge[e]) when a path crosses
// halfedge h from face(h) into face(twin h).
double crossing_sign(const Connectivity& conn, int h) {
  return conn.edge_halfedge[conn.edge_of[h]] == h ? 1.0 : -1.0;
}

}  // namespace

std::vector<std::tuple<double, int, int>> cone_pair_candidates(const TriMesh& mesh,
                                                               const Connectivity& conn,
                                                               const ConeSet& cones, double radius) {
  const int nv = mesh.num_vertices();
  EdgeBalls balls(mesh, conn);
  std::vector<std::tuple<double, int, int>> candidates;
  for (int c = 0; c < nv; ++c) {
    if (!cones.is_cone[c] || cones.valence[c] >= 4) continue;  // positive index: valence < 4
    const int want = 8 - cones.valence[c];                     // index -(4 - valence)
    balls.visit(c, radius, [&](int u, double d) {
      if (u != c && cones.is_cone[u] && cones.valence[u] == want) candidates.emplace_back(d, c, u);
    });
  }
  std::sort(candidates.begin(), candidates.end());
  return candidates;
}

std::vector<std::array<int, 2>> nearby_cone_pairs(const TriMesh& mesh, const Connectivity& conn,
                                                  const ConeSet& cones, double radius) {
  std::vector<char> used(mesh.num_vertices(), 0);
  std::vector<std::array<int, 2>> pairs;
  for (auto [d, a, b] : cone_pair_candidates(mesh, conn, cones, radius)) {
    if (used[a] || used[b]) continue;
    used[a] = used[b] = 1;
    pairs.push_back({a, b});
  }
  return pairs;
}

namespace {

// One least-squares step from `angle` towards the targets (see the header);
// the result's cones may still differ where |delta + x| > pi/4.
FieldWithCones connection_step(const TriMesh& mesh, const Connectivity& conn,
                               const FaceFrames& frames, const std::vector<double>& angle,
                               const std::vector<int>& target_valence, double smoothing,
                               HandleHolonomy holonomy) {
  const int nv = mesh.num_vertices(), nf = mesh.num_faces(), ne = conn.num_edges();
  for (int h = 0; h < 3 * nf; ++h)
    if (conn.twin[h] < 0)
      throw AlgorithmError("cone cancellation: the mesh has a boundary (only closed components)",
                       mesh.source);
  const ConeSet old = compute_cones(mesh, conn, frames, angle);
  int index_sum = 0;
  for (int v = 0; v < nv; ++v)
    if (conn.vertex_halfedge[v] >= 0) index_sum += 4 - target_valence[v];
  if (index_sum != 4 * old.euler_characteristic)
    throw AlgorithmError("cone cancellation: the target cone indices sum to " +
                         std::to_string(index_sum) + " quarter turns, not 4 chi = " +
                         std::to_string(4 * old.euler_characteristic),
                     mesh.source);
  // Tree-cotree: a primal spanning tree over vertices (breadth-first from the
  // first used vertex, edges in halfedge order), a dual spanning tree over
  // faces through the other edges; the edges in neither close the 2g
  // generator loops.
  std::vector<char> in_tree(ne, 0);
  {
    std::vector<char> seen(nv, 0);
    std::vector<int> queue;
    for (int v = 0; v < nv && queue.empty(); ++v)
      if (conn.vertex_halfedge[v] >= 0) queue.push_back(v), seen[v] = 1;
    for (size_t i = 0; i < queue.size(); ++i) {
      const int v = queue[i];
      const int start = conn.vertex_halfedge[v];
      int h = start;
      do {
        const int w = end_vertex(mesh, h);
        if (!seen[w]) seen[w] = 1, in_tree[conn.edge_of[h]] = 1, queue.push_back(w);
        h = conn.twin[prev_halfedge(h)];
      } while (h != start);
    }
  }
  std::vector<int> up(nf, -1), depth(nf, 0);  // up: halfedge of f crossing into its parent
  std::vector<char> in_cotree(ne, 0);
  std::vector<int> order{0};
  {
    std::vector<char> seen(nf, 0);
    seen[0] = 1;
    for (size_t i = 0; i < order.size(); ++i) {
      const int f = order[i];
      for (int k = 0; k < 3; ++k) {
        const int h = 3 * f + k, e = conn.edge_of[h];
        if (in_tree[e]) continue;
        const int g = face_of(conn.twin[h]);
        if (seen[g]) continue;
        seen[g] = 1;
        in_cotree[e] = 1;
        up[g] = conn.twin[h];
        depth[g] = depth[f] + 1;
        order.push_back(g);
      }
    }
    if (static_cast<int>(order.size()) != nf)
      throw AlgorithmError("cone cancellation: the mesh is not connected", mesh.source);
  }
  // Constraint rows over the edge unknowns: vertices (all but the last used
  // one, whose row is the negated sum of the others), then generators.
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<double> rhs;
  int row = 0, last_used = -1;
  for (int v = 0; v < nv; ++v)
    if (conn.vertex_halfedge[v] >= 0) last_used = v;
  for (int v = 0; v < nv; ++v) {
    if (conn.vertex_halfedge[v] < 0 || v == last_used) continue;
    const int start = conn.vertex_halfedge[v];
    int h = start;
    do {
      const int p = prev_halfedge(h);
      trip.emplace_back(row, conn.edge_of[p], crossing_sign(conn, p));
      h = conn.twin[p];
    } while (h != start);
    rhs.push_back((old.valence[v] - target_valence[v]) * (M_PI / 2));
    ++row;
  }
  const int vertex_rows = row;
  for (int e = 0; e < ne; ++e) {
    if (in_tree[e] || in_cotree[e]) continue;
    // The loop: across edge_halfedge[e] from f into g, then back from g to f
    // through the dual tree (up from g to the common ancestor, down to f).
    const int h = conn.edge_halfedge[e];
    int a = face_of(conn.twin[h]), b = face_of(h);
    std::vector<std::pair<int, double>> coef{{e, 1.0}};
    while (a != b) {
      if (depth[a] >= depth[b]) {
        coef.push_back({conn.edge_of[up[a]], crossing_sign(conn, up[a])});
        a = face_of(conn.twin[up[a]]);
      } else {
        coef.push_back({conn.edge_of[up[b]], -crossing_sign(conn, up[b])});  // parent -> b
        b = face_of(conn.twin[up[b]]);
      }
    }
    for (auto [edge, s] : coef) trip.emplace_back(row, edge, s);
    rhs.push_back(0.0);
    ++row;
  }
  Eigen::SparseMatrix<double> C(row, ne);
  C.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd winv(ne);
  for (int e = 0; e < ne; ++e) {
    const int h = conn.edge_halfedge[e];
    winv[e] = 1.0 / power_field_edge_weight(frames, h, conn.twin[h]);
  }
  const Eigen::SparseMatrix<double> Ct = C.transpose();
  const Eigen::SparseMatrix<double> M = C * winv.asDiagonal() * Ct;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(M);
  if (solver.info() != Eigen::Success)
    throw AlgorithmError("cone cancellation: factorization failed (" + std::to_string(row) +
                             " rows)",
                         mesh.source);
  // x = t + z: t = -smoothing * delta (a pull towards the smoothest field),
  // z of least weighted norm with C z = b - C t.
  Eigen::VectorXd t(ne);
  for (int e = 0; e < ne; ++e)
    t[e] = -smoothing * field_delta(frames, conn, angle, conn.edge_halfedge[e]);
  Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs.data(), row);
  FieldWithCones out;
  if (holonomy == HandleHolonomy::nearest && row > vertex_rows) {
    // The generators' rows r = k pi/2 (see the header). The solution is affine
    // in r: z(r) = z0 + sum_i r_i y_i (z = x - t, the least-squares part), its
    // weighted norm a quadratic in r whose continuous minimum is the step
    // without generator rows. The integer k nearest to it in that norm: every
    // k within one of the rounded minimum (coordinate descent from there when
    // the handles are many), and k = 0 (the old holonomy) among them.
    const int ng = row - vertex_rows;
    const Eigen::VectorXd z0 = winv.asDiagonal() * (Ct * solver.solve(b - C * t));
    Eigen::MatrixXd Y(ne, ng);
    for (int i = 0; i < ng; ++i) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(row);
      e[vertex_rows + i] = 1;
      Y.col(i) = winv.asDiagonal() * (Ct * solver.solve(e));
    }
    const Eigen::VectorXd w = winv.cwiseInverse();
    const Eigen::MatrixXd A = Y.transpose() * w.asDiagonal() * Y;
    const Eigen::VectorXd g = Y.transpose() * w.asDiagonal() * z0;
    const Eigen::VectorXd free_r = A.ldlt().solve(-g);
    if (!free_r.allFinite())
      throw AlgorithmError("cone cancellation: the connection solve failed", mesh.source);
    const double q = M_PI / 2;
    auto cost = [&](const Eigen::VectorXi& k) {
      const Eigen::VectorXd r = q * k.cast<double>();
      return r.dot(A * r) + 2 * g.dot(r);
    };
    Eigen::VectorXi best = Eigen::VectorXi::Zero(ng);
    double best_cost = cost(best);
    Eigen::VectorXi base(ng);
    for (int i = 0; i < ng; ++i) base[i] = static_cast<int>(std::lround(free_r[i] / q));
    auto consider = [&](const Eigen::VectorXi& k) {
      const double c = cost(k);
      if (c < best_cost - 1e-12 * (1 + std::fabs(best_cost))) best_cost = c, best = k;
    };
    if (ng <= 10) {
      long combos = 1;
      for (int i = 0; i < ng; ++i) combos *= 3;
      for (long m = 0; m < combos; ++m) {
        Eigen::VectorXi k = base;
        long code = m;
        for (int i = 0; i < ng; ++i, code /= 3) k[i] += static_cast<int>(code % 3) - 1;
        consider(k);
      }
    } else {
      consider(base);
      for (bool better = true; better;) {
        better = false;
        for (int i = 0; i < ng; ++i)
          for (int d : {-1, 1}) {
            Eigen::VectorXi k = best;
            k[i] += d;
            const double before = best_cost;
            consider(k);
            better = better || best_cost < before;
          }
      }
    }
    for (int i = 0; i < ng; ++i) {
      b[vertex_rows + i] = q * best[i];
      out.handle_turns += std::abs(best[i]);
    }
  }
  const Eigen::VectorXd lambda = solver.solve(b - C * t);
  const Eigen::VectorXd x = t + winv.asDiagonal() * (Ct * lambda);
  if (!x.allFinite() || (C * x - b).lpNorm<Eigen::Infinity>() > 1e-8)
    throw AlgorithmError("cone cancellation: the connection solve failed", mesh.source);
  out.max_change = x.lpNorm<Eigen::Infinity>();
  // Integrate along the dual tree: across h the new field turns by
  // transport + delta_h + x_h.
  out.angle = angle;
  for (size_t i = 1; i < order.size(); ++i) {
    const int g = order[i];
    const int h = conn.twin[up[g]];  // from the parent into g
    const int f = face_of(h);
    const double turn = frames.transport_angle(h, conn.twin) + field_delta(frames, conn, angle, h) +
                        crossing_sign(conn, h) * x[conn.edge_of[h]];
    // keep g's representative nearest to its old angle (any quarter turn is the same cross)
    const double a = out.angle[f] + turn;
    out.angle[g] = a - (M_PI / 2) * std::round((a - angle[g]) / (M_PI / 2));
  }
  return out;
}

}  // namespace

FieldWithCones field_with_cones(const TriMesh& mesh, const Connectivity& conn,
                                const FaceFrames& frames, const std::vector<double>& angle,
                                const std::vector<int>& target_valence, double smoothing,
                                HandleHolonomy holonomy) {
  // Where a step turns the field by more than pi/4 against transport across
  // an edge, the cones there come out wrong; the next step starts from that
  // field (whose deltas are reduced again) and corrects them.
  FieldWithCones out;
  out.angle = angle;
  const int nv = mesh.num_vertices();
  int wrong = 0;
  for (int step = 0; step < kMaxSteps; ++step) {
    FieldWithCones next = connection_step(mesh, conn, frames, out.angle, target_valence,
                                          step == 0 ? smoothing : 0.0, holonomy);
    out.handle_turns += next.handle_turns;
    out.angle = std::move(next.angle);
    out.max_change = std::max(out.max_change, next.max_change);
    const ConeSet now = compute_cones(mesh, conn, frames, out.angle);
    wrong = 0;
    int first = -1;
    for (int v = 0; v < nv; ++v)
      if (conn.vertex_halfedge[v] >= 0 && now.valence[v] != target_valence[v])
        ++wrong, first = first < 0 ? v : first;
    if (wrong == 0) return out;
    if (step + 1 == kMaxSteps)
      throw AlgorithmError("cone cancellation: vertex " + std::to_string(first) + " has valence " +
                               std::to_string(now.valence[first]) + " after " +
                               std::to_string(kMaxSteps) + " steps, not " +
                               std::to_string(target_valence[first]) + " (" +
                               std::to_string(wrong) + " vertices wrong)",
                           mesh.source);
  }
  return out;
}

std::vector<double> align_with_cones(const TriMesh& mesh, const Connectivity& conn,
                                     const FaceFrames& frames, const std::vector<double>& angle,
                                     const std::vector<std::complex<double>>& q, double weight) {
  const int nf = mesh.num_faces();
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  double trace_a = 0, trace_m = 0;
  for (int h = 0; h < 3 * nf; ++h) {
    const int t = conn.twin[h];
    if (t < h) continue;
    const int f = face_of(h), g = face_of(t);
    const double w = power_field_edge_weight(frames, h, t);
    const double d = field_delta(frames, conn, angle, h);
    trip.emplace_back(f, f, w);
    trip.emplace_back(g, g, w);
    trip.emplace_back(f, g, -w);
    trip.emplace_back(g, f, -w);
    rhs[f] += w * d;
    rhs[g] -= w * d;
    trace_a += 2 * w;
  }
  for (int f = 0; f < nf; ++f) trace_m += frames.area[f];
  const double kappa = trace_m > 0 ? trace_a / trace_m : 1.0;
  for (int f = 0; f < nf; ++f) {
    // (plus a tiny pull to 0 where q = 0, so that the system is never singular)
    const double s = kappa * frames.area[f] * (weight * std::abs(q[f]) + 1e-12);
    const double phi = std::arg(q[f]) / 4;
    double a = phi - angle[f];
    a -= (M_PI / 2) * std::round(a / (M_PI / 2));
    trip.emplace_back(f, f, s);
    rhs[f] += kappa * frames.area[f] * weight * std::abs(q[f]) * a;
  }
  Eigen::SparseMatrix<double> A(nf, nf);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(A);
  if (solver.info() != Eigen::Success) return angle;
  const Eigen::VectorXd eta = solver.solve(rhs);
  if (!eta.allFinite()) return angle;
  std::vector<double> out(angle);
  for (int f = 0; f < nf; ++f) out[f] += eta[f];
  const ConeSet before = compute_cones(mesh, conn, frames, angle);
  const ConeSet after = compute_cones(mesh, conn, frames, out);
  if (before.valence != after.valence) return angle;
  return out;
}

}  // namespace tmq
