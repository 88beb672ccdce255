#include "tools/param/multifrontal.h"

#include <algorithm>
#include <complex>
#include <numeric>

namespace tmq {

template <typename Scalar>
void MultifrontalCholesky<Scalar>::analyze(const SparseMatrix& A) {
  n_ = static_cast<int>(A.rows());
  const int n = n_;
  // 1. Fill-reducing order (Eigen's AMD; pinv.indices()[new] = old).
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
  {
    Eigen::SparseMatrix<double> pattern(n, n);
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<size_t>(A.nonZeros()));
    for (int c = 0; c < A.outerSize(); ++c)
      for (typename SparseMatrix::InnerIterator it(A, c); it; ++it)
        t.emplace_back(static_cast<int>(it.row()), c, 1.0);
    pattern.setFromTriplets(t.begin(), t.end());
    Eigen::AMDOrdering<int> amd;
    amd(pattern, pinv);
  }
  std::vector<int> order(pinv.indices().data(), pinv.indices().data() + n);
  std::vector<int> perm(n);
  for (int i = 0; i < n; ++i) perm[order[i]] = i;
  // Lower-triangle rows: rows[i] = columns j < i with A(i, j) != 0 (permuted).
  auto build_rows = [&](const std::vector<int>& p) {
    std::vector<std::vector<int>> rows(n);
    for (int c = 0; c < A.outerSize(); ++c)
      for (typename SparseMatrix::InnerIterator it(A, c); it; ++it) {
        const int a = p[it.row()], b = p[c];
        if (a > b) rows[a].push_back(b);
      }
    return rows;
  };
  // 2. Elimination tree (Liu), then a postorder.
  std::vector<int> parent(n, -1);
  {
    const std::vector<std::vector<int>> rows = build_rows(perm);
    std::vector<int> ancestor(n, -1);
    for (int k = 0; k < n; ++k)
      for (int i : rows[k]) {
        int r = i;
        while (ancestor[r] != -1 && ancestor[r] != k) {
          const int next = ancestor[r];
          ancestor[r] = k;
          r = next;
        }
        if (ancestor[r] == -1) ancestor[r] = k, parent[r] = k;
      }
  }
  std::vector<int> post(n);
  {
    std::vector<int> head(n, -1), next(n, -1);
    for (int k = n - 1; k >= 0; --k)
      if (parent[k] >= 0) next[k] = head[parent[k]], head[parent[k]] = k;
    int label = 0;
    std::vector<int> stack;
    for (int root = 0; root < n; ++root) {
      if (parent[root] != -1) continue;
      stack.push_back(root);
      while (!stack.empty()) {
        const int k = stack.back();
        if (head[k] != -1) {
          const int child = head[k];
          head[k] = next[child];
          stack.push_back(child);
        } else {
          stack.pop_back();
          post[k] = label++;
        }
      }
    }
  }
  std::vector<int> parent2(n, -1);
  for (int k = 0; k < n; ++k)
    if (parent[k] >= 0) parent2[post[k]] = post[parent[k]];
  parent.swap(parent2);
  for (int i = 0; i < n; ++i) perm[i] = post[perm[i]];
  perm_ = perm;
  // 3. Column structures by row subtrees: column k of L has the rows > k in
  // cols[col_start[k] .. col_start[k + 1]) (two passes: count, then fill).
  std::vector<long> col_start(n + 1, 0);
  std::vector<int> cols;
  {
    const std::vector<std::vector<int>> rows = build_rows(perm);
    std::vector<int> mark(n, -1);
    for (int i = 0; i < n; ++i) {
      mark[i] = i;
      for (int j : rows[i])
        for (int k = j; mark[k] != i; k = parent[k]) {
          ++col_start[k + 1];
          mark[k] = i;
        }
    }
    for (int k = 0; k < n; ++k) col_start[k + 1] += col_start[k];
    cols.resize(static_cast<size_t>(col_start[n]));
    std::vector<long> fill(col_start.begin(), col_start.end() - 1);
    std::fill(mark.begin(), mark.end(), -1);
    for (int i = 0; i < n; ++i) {
      mark[i] = i;
      for (int j : rows[i])
        for (int k = j; mark[k] != i; k = parent[k]) {
          cols[fill[k]++] = i;
          mark[k] = i;
        }
    }
  }
  auto col_size = [&](int k) { return col_start[k + 1] - col_start[k]; };
  // 4. Fundamental supernodes, then merge a supernode into its parent when it
  // is the parent's last child and the merge adds few explicit zeros.
  super_.clear();
  for (int k = 0; k < n;) {
    Supernode s;
    s.first = k;
    while (k + 1 < n && parent[k] == k + 1 && col_size(k) == col_size(k + 1) + 1) ++k;
    s.last = k;
    s.rows.reserve(static_cast<size_t>(s.ncols() + col_size(k)));
    for (int c = s.first; c <= s.last; ++c) s.rows.push_back(c);
    s.rows.insert(s.rows.end(), cols.begin() + col_start[k], cols.begin() + col_start[k + 1]);
    super_.push_back(std::move(s));
    ++k;
  }
  cols.clear();
  cols.shrink_to_fit();
  {
    std::vector<Supernode> merged;
    merged.reserve(super_.size());
    for (int s = 0; s < static_cast<int>(super_.size()); ++s) {
      Supernode cur = std::move(super_[s]);
      // absorb the previously merged supernode when it is a child ending right before
      while (!merged.empty()) {
        Supernode& prev = merged.back();
        const int pp = parent[prev.last];
        if (pp != cur.first) break;
        const long ks = prev.ncols(), kp = cur.ncols();
        const long ms = static_cast<long>(prev.rows.size()), mp = static_cast<long>(cur.rows.size());
        const long separate = ms * ks + mp * kp;
        const long together = (ks + mp) * (ks + kp);
        if (!(ks + kp <= 16 || together <= separate + separate / 4)) break;
        Supernode m;
        m.first = prev.first;
        m.last = cur.last;
        for (int c = prev.first; c <= prev.last; ++c) m.rows.push_back(c);
        m.rows.insert(m.rows.end(), cur.rows.begin(), cur.rows.end());
        merged.pop_back();
        cur = std::move(m);
      }
      merged.push_back(std::move(cur));
    }
    super_.swap(merged);
  }
  column_super_.assign(n, -1);
  for (int s = 0; s < static_cast<int>(super_.size()); ++s)
    for (int c = super_[s].first; c <= super_[s].last; ++c) column_super_[c] = s;
  factor_size_ = 0;
  for (Supernode& s : super_) {
    s.parent = parent[s.last] >= 0 ? column_super_[parent[s.last]] : -1;
    s.children = 0;
    s.offset = static_cast<size_t>(factor_size_);
    factor_size_ += static_cast<long>(s.rows.size()) * s.ncols();
  }
  for (const Supernode& s : super_)
    if (s.parent >= 0) ++super_[s.parent].children;
  // 5. Where every stored lower entry of A goes in its front.
  entry_super_.assign(static_cast<size_t>(A.nonZeros()), -1);
  entry_pos_.assign(static_cast<size_t>(A.nonZeros()), -1);
  {
    std::vector<std::vector<std::pair<long, int>>> by_super(super_.size());  // (entry, row of L)
    std::vector<int> entry_col_of(static_cast<size_t>(A.nonZeros()));
    long e = 0;
    for (int c = 0; c < A.outerSize(); ++c)
      for (typename SparseMatrix::InnerIterator it(A, c); it; ++it, ++e) {
        const int a = perm[it.row()], b = perm[c];
        entry_col_of[e] = b;
        if (a >= b) by_super[column_super_[b]].push_back({e, a});
      }
    std::vector<int> where(n, -1);
    for (int s = 0; s < static_cast<int>(super_.size()); ++s) {
      const Supernode& sn = super_[s];
      const long m = static_cast<long>(sn.rows.size());
      for (size_t i = 0; i < sn.rows.size(); ++i) where[sn.rows[i]] = static_cast<int>(i);
      for (auto [entry, a] : by_super[s]) {
        entry_super_[entry] = s;
        entry_pos_[entry] = where[a] + m * (entry_col_of[entry] - sn.first);
      }
    }
  }
  analyzed_ = true;
}

template <typename Scalar>
bool MultifrontalCholesky<Scalar>::factorize(const SparseMatrix& A) {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  factor_.assign(static_cast<size_t>(factor_size_), Scalar(0));
  // Values of A per supernode (in entry order), gathered once.
  std::vector<std::vector<std::pair<long, Scalar>>> values(super_.size());
  {
    long e = 0;
    for (int c = 0; c < A.outerSize(); ++c)
      for (typename SparseMatrix::InnerIterator it(A, c); it; ++it, ++e)
        if (entry_super_[e] >= 0) values[entry_super_[e]].push_back({entry_pos_[e], it.value()});
  }
  std::vector<int> where(n_, -1);
  struct Update {
    int super;  // the supernode it came from
    Matrix u;   // lower triangle valid; rows = super_[super].rows[ncols...]
  };
  std::vector<Update> stack;
  for (int s = 0; s < static_cast<int>(super_.size()); ++s) {
    const Supernode& sn = super_[s];
    const int m = static_cast<int>(sn.rows.size()), k = sn.ncols();
    Matrix F = Matrix::Zero(m, m);
    for (auto [pos, v] : values[s]) F.data()[pos] += v;
    values[s].clear();
    values[s].shrink_to_fit();
    for (int i = 0; i < m; ++i) where[sn.rows[i]] = i;
    // extend-add the children's update matrices (the top of the stack)
    for (int c = 0; c < sn.children; ++c) {
      Update& up = stack.back();
      const Supernode& child = super_[up.super];
      const int kc = child.ncols();
      const int mu = static_cast<int>(up.u.rows());
      std::vector<int> idx(mu);
      for (int i = 0; i < mu; ++i) idx[i] = where[child.rows[kc + i]];
      for (int j = 0; j < mu; ++j) {
        const int fj = idx[j];
        for (int i = j; i < mu; ++i) {
          const int fi = idx[i];
          // keep F lower: fi >= fj holds since both row lists are sorted
          F(fi, fj) += up.u(i, j);
        }
      }
      stack.pop_back();
    }
    // partial factorization of the front
    auto F11 = F.topLeftCorner(k, k);
    Eigen::LLT<Eigen::Ref<Matrix>> llt(F11);
    if (llt.info() != Eigen::Success) return false;
    if (m > k) {
      auto F21 = F.bottomLeftCorner(m - k, k);
      F11.template triangularView<Eigen::Lower>().adjoint().template solveInPlace<Eigen::OnTheRight>(F21);
      Update up;
      up.super = s;
      up.u = F.bottomRightCorner(m - k, m - k);
      up.u.template selfadjointView<Eigen::Lower>().rankUpdate(F21, -1);
      // store L
      Eigen::Map<Matrix> L(factor_.data() + sn.offset, m, k);
      L.topRows(k) = F11.template triangularView<Eigen::Lower>();
      L.bottomRows(m - k) = F21;
      if (sn.parent >= 0) stack.push_back(std::move(up));
    } else {
      Eigen::Map<Matrix> L(factor_.data() + sn.offset, m, k);
      L = F11.template triangularView<Eigen::Lower>();
    }
  }
  return true;
}

template <typename Scalar>
typename MultifrontalCholesky<Scalar>::Vector MultifrontalCholesky<Scalar>::solve(
    const Vector& b) const {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Vector y(n_);
  for (int i = 0; i < n_; ++i) y[perm_[i]] = b[i];
  Vector tmp;
  for (const Supernode& sn : super_) {
    const int m = static_cast<int>(sn.rows.size()), k = sn.ncols();
    Eigen::Map<const Matrix> L(factor_.data() + sn.offset, m, k);
    auto y1 = y.segment(sn.first, k);
    L.topRows(k).template triangularView<Eigen::Lower>().solveInPlace(y1);
    if (m > k) {
      tmp.noalias() = L.bottomRows(m - k) * y1;
      for (int i = k; i < m; ++i) y[sn.rows[i]] -= tmp[i - k];
    }
  }
  for (int s = static_cast<int>(super_.size()) - 1; s >= 0; --s) {
    const Supernode& sn = super_[s];
    const int m = static_cast<int>(sn.rows.size()), k = sn.ncols();
    Eigen::Map<const Matrix> L(factor_.data() + sn.offset, m, k);
    auto y1 = y.segment(sn.first, k);
    if (m > k) {
      tmp.resize(m - k);
      for (int i = k; i < m; ++i) tmp[i - k] = y[sn.rows[i]];
      y1.noalias() -= L.bottomRows(m - k).adjoint() * tmp;
    }
    L.topRows(k).template triangularView<Eigen::Lower>().adjoint().solveInPlace(y1);
  }
  Vector x(n_);
  for (int i = 0; i < n_; ++i) x[i] = y[perm_[i]];
  return x;
}

template class MultifrontalCholesky<double>;
template class MultifrontalCholesky<std::complex<double>>;

}  // namespace tmq
