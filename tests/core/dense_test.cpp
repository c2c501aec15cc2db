// The dense factorizations of ctl/core/dense.hpp, checked by their defining identities (residuals,
// orthogonality, triangular structure) and by analytic values: each is a thin wrapper, so the
// properties are the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <ctl/core/real_schur.hpp>

namespace {

using Complex = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

MatrixXd sample(Eigen::Index rows, Eigen::Index cols) {
  MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double x = static_cast<double>(i), y = static_cast<double>(j);
      m(i, j) = std::sin(1.0 + 0.7 * x * x + 3.1 * x * y + y);  // the x·y term keeps it of full rank
    }
  }
  return m;
}

MatrixXcd complex_sample(Eigen::Index rows, Eigen::Index cols) {
  return sample(rows, cols).cast<Complex>() + Complex(0, 1) * sample(cols, rows).transpose().cast<Complex>();
}

TEST(LuFactorization, SolvesAndReconstructsPA) {
  const MatrixXd a = sample(5, 5), b = sample(5, 3);
  const ctl::LuFactorization<double> lu(a);
  EXPECT_LT((a * lu.solve(b) - b).norm(), 1e-12 * b.norm());
  // P A = L U with the stored row permutation.
  MatrixXd l = MatrixXd::Identity(5, 5);
  l.triangularView<Eigen::StrictlyLower>() = lu.packed().triangularView<Eigen::StrictlyLower>();
  const MatrixXd u = lu.packed().triangularView<Eigen::Upper>();
  MatrixXd pa(5, 5);
  for (int k = 0; k < 5; ++k) pa.row(k) = a.row(lu.row_permutation()(k));
  EXPECT_LT((pa - l * u).norm(), 1e-13 * a.norm());
  EXPECT_LT((a * lu.inverse() - MatrixXd::Identity(5, 5)).norm(), 1e-12);
  EXPECT_GT(lu.rcond(), 1e-4);
  EXPECT_FALSE(lu.has_zero_pivot());
}

TEST(LuFactorization, DeterminantAndPivotingOfAPermutation) {
  // [0 1; 1 0] needs a row swap; its determinant is -1.
  MatrixXd a(2, 2);
  a << 0, 2, 3, 0;
  const ctl::LuFactorization<double> lu(a);
  EXPECT_DOUBLE_EQ(lu.determinant(), -6.0);
  EXPECT_EQ(lu.row_permutation()(0), 1);
  EXPECT_EQ(lu.row_permutation()(1), 0);
  EXPECT_NEAR(lu.rcond(), 2.0 / 3.0, 1e-15);  // 1 / (‖A‖₁ ‖A⁻¹‖₁) = 1 / (3 · 1/2)
}

TEST(LuFactorization, SingularMatrixHasZeroRcond) {
  MatrixXd a(2, 2);
  a << 1, 2, 2, 4;
  const ctl::LuFactorization<double> lu(a);
  EXPECT_TRUE(lu.has_zero_pivot());
  EXPECT_EQ(lu.rcond(), 0.0);
  EXPECT_EQ(lu.determinant(), 0.0);
}

TEST(LuFactorization, ComplexSolveAndDeterminant) {
  MatrixXcd a(2, 2);
  a << Complex(1, 1), Complex(2, 0), Complex(0, -1), Complex(3, 2);
  const ctl::LuFactorization<Complex> lu(a);
  const Complex det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  EXPECT_LT(std::abs(lu.determinant() - det), 1e-14);
  const MatrixXcd b = complex_sample(2, 2);
  EXPECT_LT((a * lu.solve(b) - b).norm(), 1e-13 * b.norm());
}

TEST(LuFactorization, EmptyMatricesAndRightHandSides) {
  const ctl::LuFactorization<double> empty(MatrixXd(0, 0));
  EXPECT_EQ(empty.rcond(), 1.0);
  EXPECT_EQ(empty.determinant(), 1.0);
  EXPECT_EQ(empty.solve(MatrixXd(0, 4)).cols(), 4);
  const ctl::LuFactorization<double> lu(sample(3, 3));
  const MatrixXd none = lu.solve(MatrixXd(3, 0));
  EXPECT_EQ(none.rows(), 3);
  EXPECT_EQ(none.cols(), 0);
}

TEST(LuFactorization, RectangularMatrixIsAnError) {
  try {
    ctl::LuFactorization<double> lu(sample(2, 3));
    FAIL() << "no error";
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "lu: matrix must be square, not 2x3");
  }
}

TEST(RealSchur, OrthogonalQuasiTriangularForm) {
  const MatrixXd a = sample(6, 6);
  const ctl::RealSchurForm f = ctl::real_schur(a);
  ASSERT_TRUE(f.converged);
  EXPECT_LT((f.u * f.t * f.u.transpose() - a).norm(), 1e-13 * a.norm());
  EXPECT_LT((f.u.transpose() * f.u - MatrixXd::Identity(6, 6)).norm(), 1e-14);
  for (int j = 0; j < 6; ++j)
    for (int i = j + 2; i < 6; ++i) EXPECT_EQ(f.t(i, j), 0.0);
  // No two consecutive subdiagonal entries: the diagonal blocks are 1 × 1 or 2 × 2.
  for (int i = 1; i + 1 < 6; ++i) EXPECT_TRUE(f.t(i, i - 1) == 0.0 || f.t(i + 1, i) == 0.0);
  EXPECT_EQ(ctl::real_schur(MatrixXd(0, 0)).t.size(), 0);
}

TEST(LeastSquares, OverdeterminedSatisfiesNormalEquations) {
  const MatrixXd a = sample(6, 3), b = sample(6, 2);
  const MatrixXd x = ctl::least_squares_solve(a, b);
  EXPECT_LT((a.transpose() * (a * x - b)).norm(), 1e-12);
  const MatrixXcd ac = complex_sample(6, 3), bc = complex_sample(6, 2);
  const MatrixXcd xc = ctl::least_squares_solve(ac, bc);
  EXPECT_LT((ac.adjoint() * (ac * xc - bc)).norm(), 1e-12);
}

TEST(LeastSquares, MinimumNormSolutionOfAnUnderdeterminedSystem) {
  // x1 + x2 = 2: the minimum-norm solution is (1, 1).
  MatrixXd a(1, 2), b(1, 1);
  a << 1, 1;
  b << 2;
  const MatrixXd x = ctl::minimum_norm_solve(a, b);
  EXPECT_NEAR(x(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(x(1, 0), 1.0, 1e-15);
}

TEST(HouseholderQr, OrthogonalTimesTriangularAndAppliedReflections) {
  const MatrixXd a = sample(5, 3);
  const ctl::HouseholderQr qr(a);
  const MatrixXd q = qr.q(), r = qr.r();
  EXPECT_LT((q.transpose() * q - MatrixXd::Identity(5, 5)).norm(), 1e-14);
  EXPECT_LT((q * r - a).norm(), 1e-13 * a.norm());
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < std::min(i, 3); ++j) EXPECT_EQ(r(i, j), 0.0);
  MatrixXd left = sample(5, 4), right = sample(2, 5);
  const MatrixXd expected_left = q.transpose() * left, expected_right = right * q;
  qr.apply_transpose_on_the_left(left);
  qr.apply_on_the_right(right);
  EXPECT_LT((left - expected_left).norm(), 1e-13);
  EXPECT_LT((right - expected_right).norm(), 1e-13);
}

TEST(Svd, ReconstructsAndOrdersSingularValues) {
  const MatrixXd a = sample(4, 6);
  for (ctl::SvdVectors which : {ctl::SvdVectors::Thin, ctl::SvdVectors::Full}) {
    const ctl::SingularValueFactors f = ctl::singular_value_decomposition(a, which);
    ASSERT_EQ(f.s.size(), 4);
    EXPECT_EQ(f.v.cols(), which == ctl::SvdVectors::Full ? 6 : 4);
    EXPECT_LT((f.u * f.s.asDiagonal() * f.v.leftCols(4).transpose() - a).norm(), 1e-13 * a.norm());
    for (int k = 1; k < 4; ++k) EXPECT_GE(f.s(k - 1), f.s(k));
  }
  // diag(3, 4) rotated has singular values 4 and 3; a complex phase leaves them unchanged.
  MatrixXd d(2, 2);
  d << 3, 0, 0, 4;
  const Eigen::VectorXd s = ctl::singular_values(d);
  EXPECT_NEAR(s(0), 4.0, 1e-15);
  EXPECT_NEAR(s(1), 3.0, 1e-15);
  const Eigen::VectorXd sc = ctl::singular_values(MatrixXcd(Complex(0, 1) * d.cast<Complex>()));
  EXPECT_NEAR(sc(0), 4.0, 1e-15);
  EXPECT_EQ(ctl::singular_values(MatrixXd(0, 3)).size(), 0);
}

TEST(ComplexEigen, EigenpairsSatisfyAVEqualsVLambda) {
  const MatrixXcd a = complex_sample(4, 4);
  const ctl::ComplexEigenDecomposition e = ctl::complex_eigen_decomposition(a, true);
  ASSERT_TRUE(e.converged);
  EXPECT_LT((a * e.vectors - e.vectors * e.values.asDiagonal()).norm(), 1e-12 * a.norm());
  // Rotation generator [0 1; -1 0] has eigenvalues ±i.
  MatrixXcd r(2, 2);
  r << 0, 1, -1, 0;
  const Eigen::VectorXcd values = ctl::complex_eigen_decomposition(r, false).values;
  EXPECT_NEAR(std::abs(values(0) * values(1) - Complex(1, 0)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(values(0) + values(1)), 0.0, 1e-15);
}

TEST(ComplexSchur, UnitaryTriangularForm) {
  const MatrixXcd a = complex_sample(5, 5);
  const ctl::ComplexSchurForm f = ctl::complex_schur(a);
  ASSERT_TRUE(f.converged);
  EXPECT_LT((f.u * f.t * f.u.adjoint() - a).norm(), 1e-12 * a.norm());
  EXPECT_LT((f.u.adjoint() * f.u - MatrixXcd::Identity(5, 5)).norm(), 1e-13);
  for (int i = 1; i < 5; ++i)
    for (int j = 0; j < i; ++j) EXPECT_EQ(f.t(i, j), Complex(0, 0));
}

TEST(Hessenberg, OrthogonalSimilarityToUpperHessenberg) {
  const MatrixXd a = sample(6, 6);
  const ctl::HessenbergForm f = ctl::hessenberg(a);
  EXPECT_LT((f.q * f.h * f.q.transpose() - a).norm(), 1e-13 * a.norm());
  EXPECT_LT((f.q.transpose() * f.q - MatrixXd::Identity(6, 6)).norm(), 1e-14);
  for (int i = 2; i < 6; ++i)
    for (int j = 0; j + 1 < i; ++j) EXPECT_EQ(f.h(i, j), 0.0);
  EXPECT_EQ(ctl::hessenberg(MatrixXd(0, 0)).h.size(), 0);
}

}  // namespace
