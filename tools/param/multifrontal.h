// A supernodal multifrontal sparse Cholesky factorization (A = P' L L' P) for
// the symmetric positive definite systems of tmq-param (the Poisson system of
// the seamless parametrization, real; the power cross field, complex
// Hermitian). Eigen's simplicial factorizations update the factor one entry
// at a time; on the seamless system, whose unknowns form a double cover of the
// surface, the fronts are large and dense kernels (Eigen's dense Cholesky,
// triangular solve, rank-k update) are several times faster.
//
// analyze():   approximate minimum degree ordering (Eigen's AMD), elimination
//              tree, postorder, column structures (row subtrees), fundamental
//              supernodes merged with their parent when that adds few zeros.
// factorize(): per supernode in postorder, a dense front assembled from A and
//              the children's update matrices (extend-add), partially factored.
// solve():     forward and backward substitution by supernodal blocks.
// The pattern of A must be the same at every factorize() after analyze().
#pragma once
#include "tools/param/eigen_config.h"  // before Eigen

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

namespace tmq {

template <typename Scalar>
class MultifrontalCholesky {
 public:
  using SparseMatrix = Eigen::SparseMatrix<Scalar>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  // A: square, symmetric (Hermitian), full storage (both triangles present).
  void analyze(const SparseMatrix& A);
  // Returns false when A is not (numerically) positive definite.
  bool factorize(const SparseMatrix& A);
  Vector solve(const Vector& b) const;

  bool analyzed() const { return analyzed_; }
  long factor_nonzeros() const { return factor_size_; }  // stored entries of L

 private:
  struct Supernode {
    int first = 0, last = 0;   // columns [first, last] (in the permuted order)
    std::vector<int> rows;     // the front's rows: first..last, then the rest, sorted
    int parent = -1;           // supernode
    int children = 0;
    size_t offset = 0;         // of its L block (rows.size() x ncols, column-major)
    int ncols() const { return last - first + 1; }
  };
  int n_ = 0;
  bool analyzed_ = false;
  std::vector<int> perm_;      // perm_[old] = new
  std::vector<Supernode> super_;
  std::vector<int> column_super_;  // permuted column -> supernode
  // Per stored entry of A (in A's storage order): the supernode, and the
  // position in the front (row-local * front size + col-local); -1 = upper part.
  std::vector<int> entry_super_;
  std::vector<long> entry_pos_;
  std::vector<Scalar> factor_;
  long factor_size_ = 0;
};

extern template class MultifrontalCholesky<double>;
extern template class MultifrontalCholesky<std::complex<double>>;

}  // namespace tmq
