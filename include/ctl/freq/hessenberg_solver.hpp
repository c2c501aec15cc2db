// include/ctl/freq/hessenberg_solver.hpp — shifted linear systems (s I - H) X = R with H upper
// Hessenberg, the inner step of every frequency response: O(n²) per shift instead of O(n³).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace ctl {

/// Solves (s I - H) X = R for many complex shifts s with one real upper Hessenberg H (n × n).
/// Gaussian elimination with partial pivoting between neighbouring rows (the only rows that can hold
/// a nonzero below the diagonal), then back substitution: n²/2 complex multiply-adds for the
/// factorization plus n²/2 per right-hand side (Laub 1981, "Efficient multivariable frequency
/// response computations", IEEE TAC 26(2)). Real and imaginary parts are kept in separate row-major
/// arrays so that the inner loops are contiguous real arithmetic the compiler vectorizes (std::complex
/// products go through the slow NaN-checking __muldc3 path otherwise).
/// The workspace makes a solver non-reentrant: use one per thread.
class ShiftedHessenbergSolver {
 public:
  ShiftedHessenbergSolver() = default;
  /// @param h n × n upper Hessenberg (entries below the first subdiagonal are ignored)
  explicit ShiftedHessenbergSolver(const Eigen::Ref<const Eigen::MatrixXd>& h);

  Eigen::Index size() const { return n_; }

  /// Overwrites x (n × k, on entry the right-hand side R) with (s I - H)⁻¹ R.
  /// @return false when s I - H is singular to working precision (s is an eigenvalue of H); x is then
  ///         unspecified.
  bool solve(std::complex<double> s, Eigen::MatrixXcd& x) const;

 private:
  Eigen::Index n_ = 0;
  std::vector<double> h_;  // row-major copy of H
  double scale_ = 0.0;     // 1-norm of H, for the singularity test
  mutable std::vector<double> ure_, uim_;  // row-major triangular factor, real and imaginary parts
  mutable std::vector<double> yre_, yim_;  // right-hand sides, row-major n × k
};

}  // namespace ctl
