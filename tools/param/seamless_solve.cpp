#include "tools/param/seamless_solve.h"

#include "tools/param/eigen_config.h"  // before Eigen
#include "tools/param/multifrontal.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "formats/errors.h"

namespace tmq {

namespace {

using Row = std::map<int, double>;     // scalar unknown -> coefficient
using Expr = std::vector<std::pair<int, double>>;

// A wedge's uv: rotate(Y_vertex, a) + sum_j rotate(t_chain_j, b_j).
struct WedgeExpr {
  int a = 0;
  std::vector<std::pair<int, int>> t;  // (chain, rotation)
};

// Coordinate `axis` of rotate(p, k) = sign * p[src].
std::pair<int, double> rotated_coord(int k, int axis) {
  switch (((k % 4) + 4) % 4) {
    case 0: return {axis, 1.0};
    case 1: return axis == 0 ? std::pair<int, double>{1, -1.0} : std::pair<int, double>{0, 1.0};
    case 2: return {axis, -1.0};
    default: return axis == 0 ? std::pair<int, double>{1, 1.0} : std::pair<int, double>{0, -1.0};
  }
}

constexpr double kDrop = 1e-12;

void add_to(Row& row, int var, double c) {
  auto [it, inserted] = row.emplace(var, c);
  if (!inserted) {
    it->second += c;
    if (std::fabs(it->second) <= kDrop) row.erase(it);
  } else if (std::fabs(c) <= kDrop) {
    row.erase(it);
  }
}

}  // namespace

SeamlessSolver::~SeamlessSolver() = default;

SeamlessSolver::SeamlessSolver(const TriMesh& mesh, const Connectivity& conn,
                               const FaceFrames& frames, const CombedField& field,
                               const CutGraph& cut, const Wedges& wedges,
                               const std::vector<char>& is_cone, const IsoLines& iso,
                               const std::vector<AlignmentRow>& alignments)
    : mesh_(mesh), frames_(frames), field_(field), wedges_(wedges) {
  const int nv = mesh.num_vertices(), nw = wedges.count();
  const int nc = static_cast<int>(cut.chains.size());
  stats_.num_wedges = nw;
  stats_.num_chains = nc;
  const int t_base = 2 * nv;
  const int nvars = 2 * nv + 2 * nc;
  auto y_var = [&](int v, int axis) { return 2 * v + axis; };
  auto t_var = [&](int c, int axis) { return t_base + 2 * c + axis; };
  // The expression `cur` of a uv in the chart of face `from` rewritten in the
  // chart of the face across edge e (unchanged when e is not cut).
  auto carry_across = [&](WedgeExpr& cur, int e, int from) {
    if (!cut.edge_is_cut[e]) return;
    const int c = cut.edge_chain[e];
    const int hc = cut.edge_chain_halfedge[e];
    const int r = field.rotation[hc];
    if (from == face_of(hc)) {  // left -> right: W' = R^r W + t
      cur.a += r;
      for (auto& term : cur.t) term.second += r;
      cur.t.push_back({c, 0});
    } else {  // right -> left: W' = R^-r (W - t)
      cur.a -= r;
      for (auto& term : cur.t) term.second -= r;
      cur.t.push_back({c, 2 - r});
    }
    cur.a = ((cur.a % 4) + 4) % 4;
    for (auto& term : cur.t) term.second = ((term.second % 4) + 4) % 4;
  };

  // 1. Wedge expressions by walking each fan; closure rows at cut vertices.
  std::vector<WedgeExpr> wexpr(nw);
  std::vector<Row> rows;
  auto coord_row = [&](const WedgeExpr& e, int v, int axis, double s, Row& row) {
    auto [src, sign] = rotated_coord(e.a, axis);
    add_to(row, y_var(v, src), s * sign);
    for (auto [c, b] : e.t) {
      auto [tsrc, tsign] = rotated_coord(b, axis);
      add_to(row, t_var(c, tsrc), s * tsign);
    }
  };
  // Anchor first: the reference wedge of the first vertex at (0, 0) (a cone
  // works too: its closure rows then fix the translations around it).
  (void)is_cone;
  for (int v = 0; v < nv; ++v)
    if (conn.vertex_halfedge[v] >= 0) {
      rows.push_back(Row{{y_var(v, 0), 1.0}});
      rows.push_back(Row{{y_var(v, 1), 1.0}});
      break;
    }
  for (int v = 0; v < nv; ++v) {
    const std::vector<int> fan = vertex_fan(conn, v);
    const int m = static_cast<int>(fan.size());
    if (m == 0) continue;
    const bool interior = !conn.vertex_on_boundary[v];
    int first = 0;
    bool has_cut = false;
    for (int i = 0; i < m; ++i)
      if (cut.edge_is_cut[conn.edge_of[fan[i]]]) {
        if (!has_cut && interior) first = i;
        has_cut = true;
        if (interior) break;
      }
    WedgeExpr cur;
    auto cross_into = [&](int h_from, int h_to) {
      carry_across(cur, conn.edge_of[h_to], face_of(h_from));
    };
    for (int j = 0; j < m; ++j) {
      const int h = fan[(first + j) % m];
      if (j > 0) cross_into(fan[(first + j - 1) % m], h);
      const int w = wedges.corner_wedge[h];
      if (j == 0 || cut.edge_is_cut[conn.edge_of[h]]) wexpr[w] = cur;
    }
    if (interior && has_cut) {
      cross_into(fan[(first + m - 1) % m], fan[first]);
      for (int axis = 0; axis < 2; ++axis) {
        Row row;
        coord_row(cur, v, axis, 1.0, row);
        add_to(row, y_var(v, axis), -1.0);
        if (!row.empty()) rows.push_back(std::move(row));
      }
    }
  }
  // Iso-line rows.
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int h = iso.halfedge[e];
    if (h < 0) continue;
    const int axis = iso.axis[e];
    ++stats_.num_iso_edges;
    const int wa = wedges.corner_wedge[h], wb = wedges.corner_wedge[next_halfedge(h)];
    Row row;
    coord_row(wexpr[wa], wedges.wedge_vertex[wa], axis, 1.0, row);
    coord_row(wexpr[wb], wedges.wedge_vertex[wb], axis, -1.0, row);
    if (!row.empty()) rows.push_back(std::move(row));
  }
  // Cone alignment rows (after all others, so that a row already implied by
  // them is the one found dependent).
  const size_t first_alignment = rows.size();
  for (const AlignmentRow& al : alignments) {
    if (al.corner_a < 0 || al.corner_b < 0 || al.axis < 0 || al.axis > 1)
      throw AlgorithmError("seamless solve: malformed cone alignment row", mesh.source);
    WedgeExpr eb = wexpr[wedges.corner_wedge[al.corner_b]];
    int face = face_of(al.corner_b);
    for (int h : al.crossings) {
      if (face_of(h) != face || conn.twin[h] < 0)
        throw AlgorithmError("seamless solve: a cone alignment path is not a face path",
                             mesh.source);
      carry_across(eb, conn.edge_of[h], face);
      face = face_of(conn.twin[h]);
    }
    if (face != face_of(al.corner_a))
      throw AlgorithmError("seamless solve: a cone alignment path ends in the wrong face",
                           mesh.source);
    const int wa = wedges.corner_wedge[al.corner_a];
    Row row;
    coord_row(eb, wedges.wedge_vertex[wedges.corner_wedge[al.corner_b]], al.axis, 1.0, row);
    coord_row(wexpr[wa], wedges.wedge_vertex[wa], al.axis, -1.0, row);
    rows.push_back(std::move(row));  // an empty row counts as dependent below
  }
  stats_.num_alignment_rows = static_cast<int>(alignments.size());
  stats_.num_rows = static_cast<int>(rows.size());

  // 2. Sparse Gauss-Jordan elimination of the rows.
  std::vector<int> step(nvars, -1);
  std::vector<Expr> expr(nvars);
  std::vector<int> order;  // eliminated variables in elimination order
  for (size_t ri = 0; ri < rows.size(); ++ri) {
    Row& row = rows[ri];
    // Substitute eliminated variables, earliest eliminated first.
    while (true) {
      int best = -1;
      for (const auto& [var, c] : row)
        if (step[var] >= 0 && (best < 0 || step[var] < step[best])) best = var;
      if (best < 0) break;
      const double c = row[best];
      row.erase(best);
      for (auto [var, d] : expr[best]) add_to(row, var, c * d);
    }
    if (row.empty()) {
      ++stats_.num_dependent;
      if (ri >= first_alignment) ++stats_.num_alignment_dependent;
      continue;
    }
    // Pivot: a coefficient that is a power of two (then the elimination stays
    // exact in double: all coefficients remain dyadic), the largest, then a
    // vertex unknown, then the lowest id.
    auto power_of_two = [](double c) {
      int e;
      return std::frexp(std::fabs(c), &e) == 0.5;
    };
    int pivot = -1;
    double pc = 0;
    bool p2 = false;
    for (const auto& [var, c] : row) {
      const double a = std::fabs(c);
      const bool q2 = power_of_two(c);
      const bool better =
          pivot < 0 || (q2 && !p2) ||
          (q2 == p2 && (a > std::fabs(pc) * (1 + 1e-9) ||
                        (a >= std::fabs(pc) * (1 - 1e-9) && var < t_base && pivot >= t_base)));
      if (better) {
        pivot = var;
        pc = c;
        p2 = q2;
      }
    }
    Expr ex;
    for (const auto& [var, c] : row)
      if (var != pivot) ex.push_back({var, -c / pc});
    expr[pivot] = std::move(ex);
    step[pivot] = static_cast<int>(order.size());
    order.push_back(pivot);
  }
  // Back-substitution: final expressions in free variables only.
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    Row full;
    for (auto [var, c] : expr[*it]) {
      if (step[var] >= 0) {
        for (auto [fv, d] : expr[var]) add_to(full, fv, c * d);
      } else {
        add_to(full, var, c);
      }
    }
    expr[*it].assign(full.begin(), full.end());
  }

  // 3. Q: wedge coordinates in the free variables.
  std::vector<Row> qrows(2 * nw);
  for (int w = 0; w < nw; ++w)
    for (int axis = 0; axis < 2; ++axis) {
      Row direct;
      coord_row(wexpr[w], wedges.wedge_vertex[w], axis, 1.0, direct);
      Row& out = qrows[2 * w + axis];
      for (auto [var, c] : direct) {
        if (step[var] >= 0) {
          for (auto [fv, d] : expr[var]) add_to(out, fv, c * d);
        } else {
          add_to(out, var, c);
        }
      }
    }
  std::vector<int> column(nvars, -1);
  for (const Row& r : qrows)
    for (const auto& [var, c] : r) column[var] = 0;
  int ncol = 0;
  for (int var = 0; var < nvars; ++var)
    if (column[var] == 0) column[var] = ncol++;
  stats_.num_free = ncol;
  std::vector<Eigen::Triplet<double>> trip;
  for (int i = 0; i < 2 * nw; ++i)
    for (const auto& [var, c] : qrows[i]) trip.emplace_back(i, column[var], c);
  q_.resize(2 * nw, ncol);
  q_.setFromTriplets(trip.begin(), trip.end());
  q_.makeCompressed();
  // The smallest k with every entry of Q a multiple of 2^-k.
  dyadic_shift_ = 0;
  for (int k = 0; k < q_.nonZeros(); ++k) {
    const double c = q_.valuePtr()[k];
    int shift = 0;
    while (shift <= 20 && std::ldexp(c, shift) != std::nearbyint(std::ldexp(c, shift))) ++shift;
    if (shift > 20) {
      dyadic_shift_ = -1;
      break;
    }
    dyadic_shift_ = std::max(dyadic_shift_, shift);
  }
  ldlt_ = std::make_unique<MultifrontalCholesky<double>>();
}

std::vector<Vec2> SeamlessSolver::solve(const std::vector<double>& face_weight, double h) {
  return solve(face_weight, std::vector<double>(mesh_.num_faces(), h));
}

std::vector<Vec2> SeamlessSolver::solve(const std::vector<double>& face_weight,
                                        const std::vector<double>& face_h) {
  return solve(face_weight, face_h, field_.angle);
}

std::vector<Vec2> SeamlessSolver::solve(const std::vector<double>& face_weight,
                                        const std::vector<double>& face_h,
                                        const std::vector<double>& face_angle) {
  return solve_with_rhs(face_weight, [&](int f, Vec2 grad, double s, double& bu, double& bv) {
    const double th = face_angle[f];
    const Vec2 X{std::cos(th), std::sin(th)}, Y{-std::sin(th), std::cos(th)};
    bu += s * face_h[f] * dot(grad, X);
    bv += s * face_h[f] * dot(grad, Y);
  });
}

std::vector<Vec2> SeamlessSolver::solve(const std::vector<double>& face_weight,
                                        const FaceTargets& targets) {
  return solve_with_rhs(face_weight, [&](int f, Vec2 grad, double s, double& bu, double& bv) {
    bu += s * dot(grad, targets.grad_u[f]);
    bv += s * dot(grad, targets.grad_v[f]);
  });
}

std::vector<Vec2> SeamlessSolver::solve_with_rhs(
    const std::vector<double>& face_weight,
    const std::function<void(int, Vec2, double, double&, double&)>& add_rhs) {
  const int nf = mesh_.num_faces(), nw = wedges_.count();
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(18 * static_cast<size_t>(nf));
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * nw);
  for (int f = 0; f < nf; ++f) {
    const auto& p = frames_.corner_xy[f];
    const double area = frames_.area[f];
    Vec2 grad[3];
    for (int i = 0; i < 3; ++i) {
      const Vec2 d = p[(i + 2) % 3] - p[(i + 1) % 3];
      grad[i] = (1.0 / (2 * area)) * Vec2{-d.v, d.u};
    }
    const double s = area * face_weight[f];
    for (int i = 0; i < 3; ++i) {
      const int wi = wedges_.corner_wedge[3 * f + i];
      for (int j = 0; j < 3; ++j) {
        const int wj = wedges_.corner_wedge[3 * f + j];
        const double k = s * dot(grad[i], grad[j]);
        trip.emplace_back(2 * wi, 2 * wj, k);
        trip.emplace_back(2 * wi + 1, 2 * wj + 1, k);
      }
      add_rhs(f, grad[i], s, b[2 * wi], b[2 * wi + 1]);
    }
  }
  Eigen::SparseMatrix<double> L(2 * nw, 2 * nw);
  L.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseMatrix<double> K = Eigen::SparseMatrix<double>(q_.transpose()) * L * q_;
  const Eigen::VectorXd rhs = q_.transpose() * b;
  if (!analyzed_) {
    ldlt_->analyze(K);
    analyzed_ = true;
  }
  const bool ok = ldlt_->factorize(K);
  if (!ok)
    throw AlgorithmError("seamless solve: factorization failed (" + std::to_string(K.rows()) +
                             " unknowns)",
                         mesh_.source);
  last_y_ = ldlt_->solve(rhs);
  if (!last_y_.allFinite())
    throw AlgorithmError("seamless solve: the solution is not finite", mesh_.source);
  return uv_of(last_y_);
}

std::vector<Vec2> SeamlessSolver::uv_of(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd x = q_ * y;
  const int nw = wedges_.count();
  std::vector<Vec2> uv(nw);
  for (int w = 0; w < nw; ++w) uv[w] = {x[2 * w], x[2 * w + 1]};
  return uv;
}

Eigen::VectorXd SeamlessSolver::round_to_grid(const Eigen::VectorXd& y, double step) const {
  const double s = std::ldexp(step, std::max(dyadic_shift_, 0));
  Eigen::VectorXd r(y.size());
  for (Eigen::Index i = 0; i < y.size(); ++i) r[i] = std::nearbyint(y[i] / s) * s;
  return r;
}

}  // namespace tmq
