// tmq-param: the multifrontal sparse Cholesky against Eigen's simplicial LDLT.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <complex>
#include <cstdint>

#include "formats/connectivity.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/multifrontal.h"

namespace tmq {
namespace {

uint64_t next_random(uint64_t& s) {
  s = s * 6364136223846793005ull + 1442695040888963407ull;
  return s >> 11;
}

// A mesh Laplacian (+ shift) with random positive weights, two coupled
// coordinates per vertex (like the seamless system), as real or complex.
template <typename Scalar>
Eigen::SparseMatrix<Scalar> test_matrix(const TriMesh& m, int blocks, uint64_t seed) {
  std::vector<Eigen::Triplet<Scalar>> t;
  const int n = m.num_vertices() * blocks;
  for (const auto& f : m.faces)
    for (int i = 0; i < 3; ++i) {
      const int a = f[i], b = f[(i + 1) % 3];
      const double w = 0.5 + (next_random(seed) % 1000) / 1000.0;
      for (int k = 0; k < blocks; ++k) {
        const int ka = blocks * a + k, kb = blocks * b + (k + (a % 3 == 0 ? 1 : 0)) % blocks;
        Scalar c = -w;
        if constexpr (!std::is_same_v<Scalar, double>) c = Scalar(-w * 0.6, w * 0.8);
        t.emplace_back(ka, kb, c);
        t.emplace_back(kb, ka, Eigen::numext::conj(c));
        t.emplace_back(ka, ka, w + 0.01);
        t.emplace_back(kb, kb, w + 0.01);
      }
    }
  Eigen::SparseMatrix<Scalar> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

template <typename Scalar>
void compare(const Eigen::SparseMatrix<Scalar>& A) {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  MultifrontalCholesky<Scalar> mf;
  mf.analyze(A);
  ASSERT_TRUE(mf.factorize(A));
  Vector b(A.rows());
  uint64_t s = 7;
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    if constexpr (std::is_same_v<Scalar, double>)
      b[i] = (next_random(s) % 2001) / 1000.0 - 1;
    else
      b[i] = Scalar((next_random(s) % 2001) / 1000.0 - 1, (next_random(s) % 2001) / 1000.0 - 1);
  }
  const Vector x = mf.solve(b);
  EXPECT_LT((A * x - b).norm(), 1e-9 * b.norm());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Scalar>> ref(A);
  const Vector xr = ref.solve(b);
  EXPECT_LT((x - xr).norm(), 1e-8 * xr.norm());
  // a second factorization with new values on the same pattern
  Eigen::SparseMatrix<Scalar> A2 = A;
  for (int k = 0; k < A2.outerSize(); ++k)
    for (typename Eigen::SparseMatrix<Scalar>::InnerIterator it(A2, k); it; ++it)
      if (it.row() == it.col()) it.valueRef() *= 2.0;
  ASSERT_TRUE(mf.factorize(A2));
  EXPECT_LT((A2 * mf.solve(b) - b).norm(), 1e-9 * b.norm());
}

TEST(ParamMultifrontal, RealMatchesSimplicialLdlt) {
  compare(test_matrix<double>(test::subdivided_cube(12), 1, 1));
  compare(test_matrix<double>(test::torus(40, 16), 2, 2));
  compare(test_matrix<double>(test::square_disk(30), 2, 3));
}

TEST(ParamMultifrontal, ComplexHermitianMatchesSimplicialLdlt) {
  compare(test_matrix<std::complex<double>>(test::subdivided_cube(10), 1, 4));
  compare(test_matrix<std::complex<double>>(test::torus(30, 12), 2, 5));
}

TEST(ParamMultifrontal, RefusesIndefinite) {
  Eigen::SparseMatrix<double> A(2, 2);
  A.insert(0, 0) = 1;
  A.insert(1, 1) = -1;
  MultifrontalCholesky<double> mf;
  mf.analyze(A);
  EXPECT_FALSE(mf.factorize(A));
}

}  // namespace
}  // namespace tmq
