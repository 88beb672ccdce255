#include "tools/embed/quad_layout_param.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

// A local vertex's rectangle position as an affine function of the unknowns:
// uv = c + sum_k a[k] x[col[k]] (at most two terms).
struct Affine {
  Vec2 c;
  int n = 0;
  int col[2] = {-1, -1};
  Vec2 a[2];
};

// The squared 3D gradients of u and of v (and their dot product) over a triangle whose corners have 3D positions p and
// rectangle positions uv; false for a triangle of no area.
bool squared_gradients(const std::array<Vec3, 3>& p, const std::array<Vec2, 3>& uv, double* gu, double* gv,
                       double* guv = nullptr) {
  const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det = g11 * g22 - g12 * g12;
  if (!(det > 1e-12 * (g11 + g22) * (g11 + g22))) return false;
  const Vec2 f1 = uv[1] - uv[0], f2 = uv[2] - uv[0];
  // |grad f|^2 = (df)^T G^-1 (df) with df the differences along e1, e2 and G their Gram matrix
  auto sq = [&](double a1, double a2) { return (g22 * a1 * a1 - 2 * g12 * a1 * a2 + g11 * a2 * a2) / det; };
  *gu = sq(f1.u, f2.u), *gv = sq(f1.v, f2.v);
  if (guv) *guv = (g22 * f1.u * f1.v - g12 * (f1.u * f2.v + f2.u * f1.v) + g11 * f2.u * f2.v) / det;
  return true;
}

// The patch's 3D length per unit along u over that along v: its sides 0 and 2 (along u) and 1 and
// 3 (along v) measured on the split mesh (1 when a side has no length).
double patch_aspect(const SplitMesh& S, const Layout& L, int p) {
  const LayoutPatch& P = L.patches[p];
  double len[4] = {0, 0, 0, 0};
  for (int side = 0; side < 4; ++side)
    for (const LayoutHalfArc& h : P.sides[side]) {
      const auto& vs = S.arc_vertices[h.arc];
      for (size_t j = 1; j < vs.size(); ++j) len[side] += norm(S.mesh.positions[vs[j]] - S.mesh.positions[vs[j - 1]]);
    }
  const double lu = 0.5 * (len[0] + len[2]) / static_cast<double>(std::max(1L, P.width));
  const double lv = 0.5 * (len[1] + len[3]) / static_cast<double>(std::max(1L, P.height));
  return lu > 0 && lv > 0 ? lu / lv : 1;
}

bool positive(const PatchParam& pp, const std::vector<Vec2>& uv) {
  for (const auto& t : pp.tris)
    if (!(cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]) > 0)) return false;
  return true;
}

}  // namespace

// The unknowns of the global solve (one parameter per run of equal vertices inside an arc, two
// coordinates per local vertex inside a patch), its matrix's pattern and symbolic analysis: all
// fixed by the starting maps, the same for every energy.
struct LayoutParamSolver::Impl {
  const SplitMesh& S;
  const Layout& L;
  std::vector<std::vector<int>> run_col;  // per arc, per index into arc_vertices: its column (-1: a node)
  std::vector<double> x0;                 // the starting maps' values of the unknowns
  std::vector<std::vector<Affine>> expr;  // per patch, per local vertex: its position in the unknowns
  std::vector<int> slot;  // per term of the assembly (in its order): its entry in H, ~entry for the entry's first term
  Eigen::SparseMatrix<double> H;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  size_t patches = 0;

  Impl(const SplitMesh& split, const SplitCharts& C, const Layout& layout, const std::vector<PatchParam>& params);
  // Calls term(row, col, h, on_diagonal_of_its_triangle_edge) and rhs(row, value) for every term of
  // the energy with per-triangle weights (su, sv), in a fixed order (the pattern's and the
  // assembly's), then diag(c) for every column.
  template <class Term, class Rhs>
  void energy_terms(const std::vector<PatchParam>& params, const std::vector<std::vector<Vec2>>* weight, Term&& term,
                    Rhs&& rhs) const;
  Eigen::VectorXd solve(const std::vector<PatchParam>& params, const std::vector<std::vector<Vec2>>& weight);
};

LayoutParamSolver::Impl::Impl(const SplitMesh& split, const SplitCharts& C, const Layout& layout,
                              const std::vector<PatchParam>& params)
    : S(split), L(layout), patches(params.size()) {
  const size_t NA = S.arc_vertices.size();
  run_col.resize(NA);
  for (size_t a = 0; a < NA; ++a) {
    const auto& vs = S.arc_vertices[a];
    const auto& acc = C.arc_length[a];
    const int m = static_cast<int>(vs.size());
    run_col[a].assign(m, -1);
    int first = 0, last = m - 1;
    while (first + 1 < m && vs[first + 1] == vs[0]) ++first;
    while (last > 0 && vs[last - 1] == vs[m - 1]) --last;
    for (int j = first + 1; j < last; ++j) {
      if (vs[j] == vs[j - 1] && run_col[a][j - 1] >= 0) {
        run_col[a][j] = run_col[a][j - 1];
        continue;
      }
      run_col[a][j] = static_cast<int>(x0.size());
      x0.push_back(acc[j] / acc.back());
    }
  }
  expr.resize(params.size());
  for (size_t p = 0; p < params.size(); ++p) {
    const PatchParam& pp = params[p];
    const int n = static_cast<int>(pp.pos.size());
    expr[p].resize(n);
    for (int v = 0; v < n; ++v) {
      Affine& e = expr[p][v];
      const int a = pp.side_arc[v];
      if (a < 0) {
        e.n = 2;
        e.col[0] = static_cast<int>(x0.size()), e.a[0] = {1, 0};
        e.col[1] = e.col[0] + 1, e.a[1] = {0, 1};
        x0.push_back(pp.uv[v].u), x0.push_back(pp.uv[v].v);
        continue;
      }
      const int col = run_col[a][pp.side_index[v]];
      if (col < 0) {
        e.c = pp.uv[v];  // a node: fixed where the patch map has it
        continue;
      }
      e.c = pp.side_base[v];
      e.n = 1, e.col[0] = col, e.a[0] = pp.side_dir[v];
    }
  }
  const int N = static_cast<int>(x0.size());
  if (N == 0) return;
  // the pattern: per column its rows, sorted, once each (what setFromTriplets makes of the terms),
  // and every term's entry in it; the terms' order is the assembly's, which sums an entry's terms
  // in that order (as setFromTriplets does)
  std::vector<int> term_row, term_col;
  energy_terms(params, nullptr, [&](int r, int c, double, bool) { term_row.push_back(r), term_col.push_back(c); }, [](int, double) {});
  for (int c = 0; c < N; ++c) term_row.push_back(c), term_col.push_back(c);
  const size_t T = term_row.size();
  std::vector<int> start(N + 1, 0);  // the terms by column, each column's in their order (a counting sort)
  for (int c : term_col) ++start[c + 1];
  for (int c = 0; c < N; ++c) start[c + 1] += start[c];
  std::vector<int> by_col(T);
  {
    std::vector<int> next(start.begin(), start.end() - 1);
    for (size_t k = 0; k < T; ++k) by_col[next[term_col[k]]++] = static_cast<int>(k);
  }
  std::vector<int> outer(N + 1, 0), inner, where(N, -1), in_col(N, -1), seen_in(N, -1);
  slot.resize(T);
  for (int c = 0; c < N; ++c) {
    const size_t first = inner.size();
    for (int i = start[c]; i < start[c + 1]; ++i) {
      const int r = term_row[by_col[i]];
      if (in_col[r] != c) in_col[r] = c, inner.push_back(r);
    }
    std::sort(inner.begin() + static_cast<long>(first), inner.end());
    for (size_t e = first; e < inner.size(); ++e) where[inner[e]] = static_cast<int>(e);
    for (int i = start[c]; i < start[c + 1]; ++i) {
      const int k = by_col[i], r = term_row[k];
      slot[k] = seen_in[r] == c ? where[r] : ~where[r];
      seen_in[r] = c;
    }
    outer[c + 1] = static_cast<int>(inner.size());
  }
  H.resize(N, N);
  H.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), H.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), H.innerIndexPtr());
  std::fill(H.valuePtr(), H.valuePtr() + inner.size(), 0.0);
  ldlt.analyzePattern(H);  // the same pattern for every energy and reweighting
}

// Per triangle and edge ij (opposite corner k) cot(k)/2 (su (u_i - u_j)^2 + sv (v_i - v_j)^2), a
// positive semidefinite quadratic form whatever the signs of the cotangents; triangles of no area
// are left out.
template <class Term, class Rhs>
void LayoutParamSolver::Impl::energy_terms(const std::vector<PatchParam>& params, const std::vector<std::vector<Vec2>>* weight,
                                           Term&& term, Rhs&& rhs) const {
  for (size_t p = 0; p < params.size(); ++p) {
    const PatchParam& pp = params[p];
    for (size_t ti = 0; ti < pp.tris.size(); ++ti) {
      const auto& t = pp.tris[ti];
      const double su = weight ? (*weight)[p][ti].u : 1, sv = weight ? (*weight)[p][ti].v : 1;
      const Vec3 e01 = pp.pos[t[1]] - pp.pos[t[0]], e02 = pp.pos[t[2]] - pp.pos[t[0]];
      const double area2 = norm(cross(e01, e02));
      const double scale = dot(e01, e01) + dot(e02, e02);
      if (!(area2 > 1e-12 * scale)) continue;
      for (int k = 0; k < 3; ++k) {
        const int i = t[(k + 1) % 3], j = t[(k + 2) % 3];
        const Vec3 a = pp.pos[i] - pp.pos[t[k]], b = pp.pos[j] - pp.pos[t[k]];
        const double w = 0.5 * dot(a, b) / area2;
        const Affine &ei = expr[p][i], &ej = expr[p][j];
        // u_i - u_j = d + sum_r g_r x[c_r]
        const Vec2 d = ei.c - ej.c;
        int cols[4];
        Vec2 g[4];
        int nr = 0;
        for (int r = 0; r < ei.n; ++r) cols[nr] = ei.col[r], g[nr++] = ei.a[r];
        for (int r = 0; r < ej.n; ++r) cols[nr] = ej.col[r], g[nr++] = -1.0 * ej.a[r];
        for (int r = 0; r < nr; ++r) {
          rhs(cols[r], w * (su * g[r].u * d.u + sv * g[r].v * d.v));
          for (int c = 0; c < nr; ++c) term(cols[r], cols[c], w * (su * g[r].u * g[c].u + sv * g[r].v * g[c].v), r == c);
        }
      }
    }
  }
}

Eigen::VectorXd LayoutParamSolver::Impl::solve(const std::vector<PatchParam>& params, const std::vector<std::vector<Vec2>>& weight) {
  const int N = static_cast<int>(x0.size());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(N);
  double trace = 0;
  double* val = H.valuePtr();
  size_t k = 0;
  auto add = [&](double h) {
    const int at = slot[k++];
    if (at < 0) val[~at] = h;
    else val[at] += h;
  };
  energy_terms(
      params, &weight,
      [&](int, int, double h, bool diagonal) {
        add(h);
        if (diagonal) trace += h;
      },
      [&](int r, double v) { rhs[r] -= v; });
  // a faint pull towards the input maps keeps unknowns that no triangle with area holds
  const double lambda = 1e-9 * (trace > 0 ? trace / N : 1);
  for (int c = 0; c < N; ++c) add(lambda), rhs[c] += lambda * x0[c];
  if (k != slot.size()) throw AlgorithmError("optimizing the layout's parametrization: the energy's terms changed");
  ldlt.factorize(H);
  if (ldlt.info() != Eigen::Success) throw AlgorithmError("optimizing the layout's parametrization: the energy's system cannot be factored");
  Eigen::VectorXd x = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !x.allFinite())
    throw AlgorithmError("optimizing the layout's parametrization: the energy's system cannot be solved");
  return x;
}

LayoutParamSolver::LayoutParamSolver(const SplitMesh& split, const SplitCharts& charts, const Layout& layout,
                                     const std::vector<PatchParam>& params)
    : impl_(std::make_unique<Impl>(split, charts, layout, params)) {}

LayoutParamSolver::~LayoutParamSolver() = default;

void LayoutParamSolver::run(SplitCharts& C, std::vector<PatchParam>& params, LayoutParamStats* stats,
                            const LayoutParamEnergy& energy) {
  Impl& I = *impl_;
  const SplitMesh& S = I.S;
  const Layout& L = I.L;
  if (params.size() != I.patches)
    throw AlgorithmError("optimizing the layout's parametrization: " + std::to_string(params.size()) + " patch maps for a solver of " +
                         std::to_string(I.patches));
  LayoutParamStats st;
  const size_t NA = S.arc_vertices.size();
  const std::vector<std::vector<int>>& run_col = I.run_col;
  const std::vector<std::vector<Affine>>& expr = I.expr;
  const int N = static_cast<int>(I.x0.size());
  st.unknowns = N;
  if (N > 0) {
    // weights (s, 1/s): the patch's aspect (the first solve), then each triangle's own (reweighting)
    std::vector<std::vector<Vec2>> weight(params.size());
    std::vector<double> aspect(params.size(), 1);
    for (size_t p = 0; p < params.size(); ++p) {
      if (energy.patch_aspect) aspect[p] = patch_aspect(S, L, static_cast<int>(p));
      weight[p].assign(params[p].tris.size(), Vec2{aspect[p], 1 / aspect[p]});
    }
    Eigen::VectorXd x = I.solve(params, weight);
    // the rectangle position of a local vertex of patch p under x
    auto at = [&](size_t p, int v) {
      const Affine& e = expr[p][v];
      Vec2 r = e.c;
      for (int q = 0; q < e.n; ++q) r = r + x[e.col[q]] * e.a[q];
      return r;
    };
    for (int round = 0; round < energy.reweights; ++round) {
      // each triangle's weight moves halfway (geometrically) to its map's own |grad v| / |grad u|,
      // at which its axis stretch costs nothing more than a conformal map's, and stays within
      // a factor kMaxReweight of its patch's aspect
      for (size_t p = 0; p < params.size(); ++p) {
        const PatchParam& pp = params[p];
        for (size_t ti = 0; ti < pp.tris.size(); ++ti) {
          const auto& t = pp.tris[ti];
          double gu, gv;
          if (!squared_gradients({pp.pos[t[0]], pp.pos[t[1]], pp.pos[t[2]]}, {at(p, t[0]), at(p, t[1]), at(p, t[2])}, &gu, &gv) ||
              !(gu > 0 && gv > 0))
            continue;
          const double own = std::sqrt(std::sqrt(gv / gu));  // sqrt of |grad v| / |grad u|
          const double s = std::clamp(own * std::sqrt(weight[p][ti].u), aspect[p] / kMaxReweight, aspect[p] * kMaxReweight);
          weight[p][ti] = {s, 1 / s};
        }
      }
      x = I.solve(params, weight);
      ++st.reweights;
    }
    // ---- every arc: the solved parameters where they keep the order along it, else a blend
    for (size_t a = 0; a < NA; ++a) {
      const auto& vs = S.arc_vertices[a];
      const int m = static_cast<int>(vs.size());
      std::vector<double> r0(m), r1(m);
      for (int j = 0; j < m; ++j) {
        r0[j] = C.arc_length[a][j] / C.arc_length[a].back();
        const int c = run_col[a][j];
        r1[j] = c < 0 ? r0[j] : x[c];
      }
      std::vector<double> r(m);
      double s = 1;
      for (int tries = 0;; ++tries) {
        bool ok = true;
        for (int j = 0; j < m; ++j) r[j] = s == 0 ? r0[j] : r0[j] + s * (r1[j] - r0[j]);
        for (int j = 1; j < m && ok; ++j)
          if (vs[j] != vs[j - 1] && r0[j] > r0[j - 1] && !(r[j] > r[j - 1])) ok = false;
        if (ok || s == 0) break;
        s = tries < 10 ? 0.5 * s : 0;
      }
      if (s < 1) ++st.arcs_blended;
      C.arc_length[a] = r;
    }
    // ---- every patch: the solve's map where all its triangles are positive (the arcs' parameters
    // as taken above); else mapped again by mean-value weights with those parameters on its sides,
    // its inside moved from there towards the solve's as far as every triangle stays positive
    for (size_t p = 0; p < params.size(); ++p) {
      PatchParam& pp = params[p];
      const std::vector<Affine>& ex = expr[p];
      std::vector<Vec2> target(pp.uv.size());
      for (size_t v = 0; v < ex.size(); ++v) {
        const Affine& e = ex[v];
        if (pp.side_arc[v] < 0) target[v] = {x[e.col[0]], x[e.col[1]]};
        else if (e.n == 0) target[v] = e.c;
        else target[v] = e.c + C.arc_length[pp.side_arc[v]][pp.side_index[v]] * e.a[0];
      }
      if (positive(pp, target)) {
        pp.uv = std::move(target);
        pp.flipped = 0;
        continue;
      }
      PatchParam mv = parametrize_patch(S, C, L, static_cast<int>(p));
      if (mv.pos.size() != pp.pos.size() || mv.tris.size() != pp.tris.size())
        throw AlgorithmError("optimizing the layout's parametrization: patch " + std::to_string(p) + " changed its triangles");
      for (size_t v = 0; v < ex.size(); ++v)
        if (mv.side_arc[v] >= 0) target[v] = mv.uv[v];
      ++st.patches_blended;
      double s = 0.5;
      std::vector<Vec2> uv(mv.uv.size());
      bool ok = false;
      for (int tries = 0; tries < 7 && !ok; ++tries, s *= 0.5) {
        for (size_t v = 0; v < uv.size(); ++v) uv[v] = mv.uv[v] + s * (target[v] - mv.uv[v]);
        ok = positive(mv, uv);
      }
      if (ok) {
        mv.uv = std::move(uv);
        mv.flipped = 0;
      } else {
        ++st.patches_kept;
      }
      pp = std::move(mv);
    }
  }
  // ---- the maps' grid orthogonality: what MSJ_avg of ever finer quads tends to
  double area = 0, sum = 0;
  for (const PatchParam& pp : params)
    for (const auto& t : pp.tris) {
      const std::array<Vec3, 3> p{pp.pos[t[0]], pp.pos[t[1]], pp.pos[t[2]]};
      double gu, gv, guv;
      if (!squared_gradients(p, {pp.uv[t[0]], pp.uv[t[1]], pp.uv[t[2]]}, &gu, &gv, &guv) || !(gu > 0 && gv > 0)) continue;
      const double a = 0.5 * norm(cross(p[1] - p[0], p[2] - p[0]));
      area += a, sum += a * std::sqrt(std::max(0.0, 1 - guv * guv / (gu * gv)));
    }
  st.orthogonality = area > 0 ? sum / area : 0;
  if (stats) *stats = st;
}


void optimize_layout_param(const SplitMesh& S, SplitCharts& C, const Layout& L, std::vector<PatchParam>& params,
                           LayoutParamStats* stats, const LayoutParamEnergy& energy) {
  LayoutParamSolver(S, C, L, params).run(C, params, stats, energy);
}

}  // namespace tmq::embed
