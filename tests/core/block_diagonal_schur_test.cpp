#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <ctl/core/block_diagonal_schur.hpp>
#include <ctl/core/dense.hpp>
#include <ctl/core/eigenvalues.hpp>
#include <ctl/core/error.hpp>
#include <algorithm>
#include <numeric>
#include <vector>

#include "core/test_helpers.hpp"

namespace {

using Eigen::Index;
using Eigen::MatrixXd;

double condition_number(const MatrixXd& x) {
  const Eigen::VectorXd s = ctl::singular_values(x);
  return s(0) / s(s.size() - 1);
}

MatrixXd random_orthogonal(Index n) { return ctl::HouseholderQr(MatrixXd::Random(n, n)).q(); }

// The identities every result must satisfy, whatever the blocks: A X = X Λ, X X⁻¹ = I, U orthogonal,
// W and W⁻¹ upper triangular, Λ zero outside its diagonal blocks, each block in real Schur form,
// κ₂(X) <= condition <= bound, and the eigenvalues of A kept (within eigen_tol: defective ones are
// only determined to about eps^(1/multiplicity)).
void expect_valid(const MatrixXd& a, const ctl::BlockDiagonalSchur& r, double bound, double eigen_tol = 1e-8) {
  const Index n = a.rows();
  ASSERT_EQ(r.t.rows(), n);
  ASSERT_EQ(std::accumulate(r.block_sizes.begin(), r.block_sizes.end(), Index{0}), n);
  const MatrixXd x = r.x(), xi = r.x_inverse(), eye = MatrixXd::Identity(n, n);
  const double scale = std::max(1.0, a.norm());
  EXPECT_LE((a * x - x * r.t).norm(), 1e-13 * scale * x.norm()) << "A X = X Λ";
  EXPECT_LE((x * xi - eye).norm(), 1e-13 * r.condition * std::sqrt(static_cast<double>(n))) << "X X⁻¹ = I";
  EXPECT_LE((r.u.transpose() * r.u - eye).norm(), 1e-13 * std::sqrt(static_cast<double>(n)));
  for (Index j = 0; j < n; ++j)
    for (Index i = j + 1; i < n; ++i) {
      EXPECT_EQ(r.w(i, j), 0.0);
      EXPECT_EQ(r.w_inverse(i, j), 0.0);
    }
  std::vector<Index> block_of(static_cast<std::size_t>(n));
  Index start = 0;
  for (std::size_t k = 0; k < r.block_sizes.size(); ++k) {
    ASSERT_GE(r.block_sizes[k], 1);
    for (Index i = start; i < start + r.block_sizes[k]; ++i) block_of[static_cast<std::size_t>(i)] = static_cast<Index>(k);
    start += r.block_sizes[k];
  }
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) {
      if (block_of[static_cast<std::size_t>(i)] != block_of[static_cast<std::size_t>(j)]) {
        EXPECT_EQ(r.t(i, j), 0.0) << "Λ(" << i << "," << j << ") outside the blocks";
      }
    }
  // Quasi upper triangular: nothing below the subdiagonal, no two subdiagonal entries in a row, and
  // every 2 × 2 bump standardized (equal diagonal, a complex pair).
  for (Index j = 0; j < n; ++j)
    for (Index i = j + 2; i < n; ++i) EXPECT_EQ(r.t(i, j), 0.0);
  for (Index i = 1; i < n; ++i) {
    if (r.t(i, i - 1) == 0.0) continue;
    if (i + 1 < n) {
      EXPECT_EQ(r.t(i + 1, i), 0.0);
    }
    EXPECT_EQ(r.t(i, i), r.t(i - 1, i - 1));
    EXPECT_LT(r.t(i, i - 1) * r.t(i - 1, i), 0.0);
  }
  EXPECT_GE(r.condition, 1.0);
  EXPECT_LE(r.condition, bound);
  EXPECT_LE(condition_number(x), r.condition * (1.0 + 1e-10));
  EXPECT_TRUE(ctl::test::same_roots(ctl::eigenvalues(r.t), ctl::eigenvalues(a), eigen_tol));
}

Index largest_block(const ctl::BlockDiagonalSchur& r) {
  return *std::max_element(r.block_sizes.begin(), r.block_sizes.end());
}

TEST(BlockDiagonalSchur, EmptyMatrix) {
  const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(MatrixXd(0, 0));
  EXPECT_EQ(r.t.size(), 0);
  EXPECT_EQ(r.x().size(), 0);
  EXPECT_TRUE(r.block_sizes.empty());
  EXPECT_EQ(r.condition, 1.0);
}

TEST(BlockDiagonalSchur, OneByOne) {
  const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(MatrixXd::Constant(1, 1, -2.5));
  EXPECT_EQ(r.t(0, 0), -2.5);
  EXPECT_EQ(std::abs(r.x()(0, 0)), 1.0);
  EXPECT_EQ(r.x()(0, 0) * r.x_inverse()(0, 0), 1.0);
  EXPECT_EQ(r.block_sizes, std::vector<Index>{1});
  EXPECT_EQ(r.condition, 1.0);
}

// Random matrices have distinct, well-separated eigenvalues: blocks of order 1 (real) and 2
// (complex pairs) only, with a modest condition.
TEST(BlockDiagonalSchur, RandomMatricesSplitCompletely) {
  std::srand(11);
  for (Index n : {2, 5, 12, 40, 100}) {
    const MatrixXd a = MatrixXd::Random(n, n);
    const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
    SCOPED_TRACE(n);
    expect_valid(a, r, 1e4);
    EXPECT_LE(largest_block(r), 2);
  }
}

// A = V diag(1..n) V⁻¹ with V well conditioned: every eigenvalue its own block.
TEST(BlockDiagonalSchur, DiagonalizableRealSpectrum) {
  std::srand(12);
  const Index n = 8;
  const MatrixXd v = MatrixXd::Random(n, n) + 4.0 * MatrixXd::Identity(n, n);
  const Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, static_cast<double>(n));
  const MatrixXd a = v * d.asDiagonal() * ctl::LuFactorization<double>(v).inverse();
  const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
  expect_valid(a, r, 1e4);
  EXPECT_EQ(r.block_sizes, std::vector<Index>(n, 1));
  // X diagonalizes A: its columns are eigenvectors.
  for (Index k = 0; k < n; ++k) EXPECT_NEAR(std::abs(r.t(k, k) - std::round(r.t(k, k))), 0.0, 1e-12);
}

// An orthogonally similar block-diagonal matrix: the Schur form is already block diagonal, nothing
// non-orthogonal is needed (the 120-state Bode benchmark is of this kind).
TEST(BlockDiagonalSchur, OrthogonallySeparatedModesNeedNoCoupling) {
  std::srand(13);
  const Index n = 40;
  MatrixXd modes = MatrixXd::Zero(n, n);
  for (Index k = 0; k < n / 2; ++k) {
    const double w = std::pow(10.0, -1.0 + 2.0 * static_cast<double>(k) / (n / 2 - 1));
    modes(2 * k, 2 * k + 1) = 1.0;
    modes(2 * k + 1, 2 * k) = -w * w;
    modes(2 * k + 1, 2 * k + 1) = -0.1 * w;
  }
  const MatrixXd q = random_orthogonal(n);
  const MatrixXd a = q * modes * q.transpose();
  const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
  expect_valid(a, r, 1e4);
  EXPECT_EQ(r.block_sizes, std::vector<Index>(n / 2, 2));
  EXPECT_LT(r.condition, 10.0);
}

// A Jordan block cannot be split by any similarity: one block, and X stays the orthogonal U.
TEST(BlockDiagonalSchur, JordanBlockStaysWhole) {
  std::srand(14);
  for (Index n : {2, 4, 9}) {
    MatrixXd j = 2.0 * MatrixXd::Identity(n, n);
    for (Index i = 0; i + 1 < n; ++i) j(i, i + 1) = 1.0;
    const MatrixXd q = random_orthogonal(n);
    const MatrixXd a = q * j * q.transpose();
    const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
    SCOPED_TRACE(n);
    EXPECT_EQ(r.block_sizes, std::vector<Index>{n});
    EXPECT_EQ(r.condition, 1.0);
    EXPECT_LE((a * r.x() - r.x() * r.t).norm(), 1e-13 * a.norm());
  }
}

// Defective and separate parts together: a Jordan chain J3(1), a real pole -2 and a pair -1 ± 2j
// under a random similarity end in blocks of orders 3, 1 and 2, the chain's eigenvalues together.
TEST(BlockDiagonalSchur, DefectivePartMergedOthersSplit) {
  std::srand(15);
  MatrixXd j = MatrixXd::Zero(6, 6);
  j.topLeftCorner(3, 3) << 1, 1, 0, 0, 1, 1, 0, 0, 1;
  j(3, 3) = -2.0;
  j.bottomRightCorner(2, 2) << -1, 2, -2, -1;
  const MatrixXd v = MatrixXd::Random(6, 6) + 3.0 * MatrixXd::Identity(6, 6);
  const MatrixXd a = v * j * ctl::LuFactorization<double>(v).inverse();
  const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
  expect_valid(a, r, 1e4, 1e-3);
  std::vector<Index> sizes = r.block_sizes;
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<Index>{1, 2, 3}));
  Index start = 0;
  for (Index size : r.block_sizes) {
    if (size == 3) {
      // The computed triple eigenvalue spreads by about eps^(1/3); it stays one block.
      const Eigen::VectorXcd ev = ctl::eigenvalues(r.t.block(start, start, 3, 3));
      for (Index k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(ev(k) - 1.0), 0.0, 1e-4);
    }
    start += size;
  }
}

// Two Jordan chains of one eigenvalue: neither chain is ever split, though the two may part (they
// are independent invariant subspaces) or share a block, as rounding decides. The same eigenvalues
// without coupling (a normal matrix): every eigenvalue its own block, X nearly orthogonal.
TEST(BlockDiagonalSchur, RepeatedEigenvalues) {
  std::srand(16);
  MatrixXd chains = MatrixXd::Zero(5, 5);
  chains.diagonal().setConstant(-1.0);
  chains(0, 1) = chains(2, 3) = 1.0;
  chains(4, 4) = 3.0;
  const MatrixXd q = random_orthogonal(5);
  const MatrixXd a = q * chains * q.transpose();
  const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
  expect_valid(a, r, 1e4, 1e-5);
  Index start = 0;
  for (Index size : r.block_sizes) {
    const bool chain = std::abs(r.t(start, start) + 1.0) < 1e-3;
    EXPECT_EQ(size == 1, !chain) << "block at " << start << " of order " << size;
    start += size;
  }

  const Eigen::VectorXd d = (Eigen::VectorXd(5) << -1, -1, -1, -1, 3).finished();
  const MatrixXd normal = q * d.asDiagonal() * q.transpose();
  const ctl::BlockDiagonalSchur s = ctl::block_diagonal_schur(normal);
  expect_valid(normal, s, 1e4);
  EXPECT_EQ(s.block_sizes, std::vector<Index>(5, 1));
  EXPECT_LT(s.condition, 10.0);
}

// Nearly repeated eigenvalues 1 and 1 + δ: with a coupling of order one their eigenvectors are
// nearly parallel (κ ~ 1/δ), and they share a block; without coupling they split.
TEST(BlockDiagonalSchur, NearlyRepeatedEigenvalues) {
  for (double delta : {1e-3, 1e-6, 1e-10}) {
    MatrixXd a(3, 3);
    a << 1, 1, 0.5, 0, 1 + delta, 0.3, 0, 0, 5;
    const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
    SCOPED_TRACE(delta);
    expect_valid(a, r, 1e4);
    // 1/δ = 1e3 is within the bound (two blocks of order 1); beyond it the pair is one block.
    EXPECT_EQ(r.block_sizes.size(), delta > 1e-4 ? 3u : 2u);
    const MatrixXd d = (Eigen::VectorXd(3) << 1, 1 + delta, 5).finished().asDiagonal();
    EXPECT_EQ(ctl::block_diagonal_schur(d).block_sizes, std::vector<Index>(3, 1));
  }
}

// Eigenvectors with κ ≈ 1e5: the bound decides how far the split goes, and is always kept.
TEST(BlockDiagonalSchur, ConditionBoundIsKept) {
  std::srand(17);
  const Index n = 20;
  MatrixXd v = MatrixXd::Random(n, n);
  v.col(0) = v.col(1) + 1e-5 * v.col(0);
  const Eigen::VectorXd d = -Eigen::VectorXd::LinSpaced(n, 1.0, static_cast<double>(n));
  const MatrixXd a = v * d.asDiagonal() * ctl::LuFactorization<double>(v).inverse();
  for (double bound : {1.0, 10.0, 1e2, 1e4, 1e6, 1e9}) {
    const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a, bound);
    SCOPED_TRACE(bound);
    expect_valid(a, r, bound, 1e-4);  // eigenvalues of sensitivity 1e5
    if (bound == 1.0) {
      EXPECT_EQ(r.block_sizes, std::vector<Index>{n});
    } else if (bound >= 1e4 && bound <= 1e6) {
      // The pair of nearly parallel eigenvectors (-1 and -2) shares a block; the rest split.
      EXPECT_EQ(largest_block(r), 2);
    } else if (bound == 1e9) {
      EXPECT_EQ(r.block_sizes, std::vector<Index>(n, 1));
    }
  }
}

// A long Jordan chain under a rotation: its computed eigenvalues spread on a circle of radius
// about eps^(1/n), but they are one block, found within the work budget.
TEST(BlockDiagonalSchur, LongJordanChainIsOneBlock) {
  std::srand(18);
  const Index n = 80;
  MatrixXd j = MatrixXd::Zero(n, n);
  for (Index i = 0; i + 1 < n; ++i) j(i, i + 1) = 1.0;
  const MatrixXd q = random_orthogonal(n);
  const MatrixXd a = q * j * q.transpose();
  const ctl::BlockDiagonalSchur r = ctl::block_diagonal_schur(a);
  EXPECT_EQ(r.block_sizes, std::vector<Index>{n});
  EXPECT_LE((a * r.x() - r.x() * r.t).norm(), 1e-13 * a.norm());
}

TEST(BlockDiagonalSchur, RejectsBadInput) {
  CTL_EXPECT_ERROR(ctl::block_diagonal_schur(MatrixXd::Zero(2, 3)), ctl::InputError,
                   "block_diagonal_schur: matrix must be square, not 2x3");
  MatrixXd a = MatrixXd::Identity(2, 2);
  a(1, 0) = std::nan("");
  CTL_EXPECT_ERROR(ctl::block_diagonal_schur(a), ctl::InputError,
                   "block_diagonal_schur: matrix must be finite (no NaN or Inf)");
  CTL_EXPECT_ERROR(ctl::block_diagonal_schur(MatrixXd::Identity(2, 2), 0.5), ctl::InputError,
                   "block_diagonal_schur: the condition bound must be >= 1");
}

}  // namespace
