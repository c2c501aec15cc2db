// include/ctl/core/block_diagonal_schur.hpp — block diagonalization of a real matrix by a similarity
// of bounded condition number, as MATLAB's bdschur and SLICOT's MB03RD: the modal form that makes a
// frequency response cost O(n) per frequency instead of O(n²).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ctl {

/// A = X Λ X⁻¹ with X = U W.
struct BlockDiagonalSchur {
  Eigen::MatrixXd t;          // Λ, n × n, block diagonal; each block quasi upper triangular (real Schur
                              // form, 2 × 2 bumps standardized as LAPACK's); exact zeros elsewhere
  Eigen::MatrixXd u;          // U, n × n, orthogonal: Schur vectors of A (reordered)
  Eigen::MatrixXd w;          // W, n × n, upper triangular: a scalar multiple of I on each diagonal
                              // block of Λ, the solved couplings above
  Eigen::MatrixXd w_inverse;  // W⁻¹, upper triangular, accumulated alongside W (not by inversion)
  std::vector<Eigen::Index> block_sizes;  // orders of the diagonal blocks of Λ, top to bottom; sum n
  double condition = 1.0;  // an upper bound on κ₂(X) = κ₂(W) (1 when no split needed a coupling)

  Eigen::MatrixXd x() const { return u * w; }
  Eigen::MatrixXd x_inverse() const { return w_inverse * u.transpose(); }
};

/// A = X Λ X⁻¹ with Λ block diagonal, splitting the real Schur form of A as far as a bound on the
/// condition of X allows. The Bavely–Stewart method (SIAM J. Numer. Anal. 16, 1979; SLICOT MB03RD):
/// real Schur form A = U T Uᵀ (LAPACK dgees), then, from the top, the leading cluster T11 is split
/// from the rest T22 by [I P; 0 I], P solving T11 P - P T22 = -T12 (LAPACK dtrsyl). A split is
/// accepted only while the accumulated transformation stays well conditioned: every element of P at
/// most max_condition, and sqrt(‖W‖₁‖W‖∞‖W⁻¹‖₁‖W⁻¹‖∞) (an upper bound on κ₂(W), with each block's
/// part of W scaled to balance W and W⁻¹, which is free) at most max_condition. When a split is
/// refused, the block of T22 responsible (the first column block of P that is too large, else the
/// largest) is moved next to the cluster by orthogonal swaps (LAPACK dtrexc) and merged into it. So
/// well-separated eigenvalues end in blocks of order 1 or 2, while close or defective ones (a Jordan
/// chain, nearly repeated poles with strong coupling) share a block. The work is O(n³); to keep
/// pathological inputs there too, once refused splits have cost about 3 n³ flops the remaining part
/// becomes one block (still exact, only coarser).
/// @param a              n × n, finite (n = 0 gives empty factors)
/// @param max_condition  the bound on the condition of X, >= 1 (1 allows only splits that need no
///                       coupling, leaving the Schur form otherwise)
/// @throws InputError   "block_diagonal_schur: matrix must be square, not RxC",
///                      "block_diagonal_schur: matrix must be finite (no NaN or Inf)",
///                      "block_diagonal_schur: the condition bound must be >= 1"
/// @throws NumericError "block_diagonal_schur: the Schur decomposition did not converge"
BlockDiagonalSchur block_diagonal_schur(const Eigen::Ref<const Eigen::MatrixXd>& a, double max_condition = 1e4);

}  // namespace ctl
