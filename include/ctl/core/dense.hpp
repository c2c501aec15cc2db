// include/ctl/core/dense.hpp — the dense factorizations libctl and the language use (LU, column-pivoted
// QR, Householder QR, SVD, complex eigenvalues, complex Schur and Hessenberg forms), each compiled once.
// Eigen's decompositions are header templates: every translation unit that names one instantiates
// thousands of lines of it, which made builds minutes slower. Callers go through these functions and
// classes instead, and only src/core/dense_*.cpp instantiate the Eigen code (same algorithms, same numbers).
#pragma once

#include <Eigen/Core>
#include <complex>

namespace ctl {

/// P A = L U with partial pivoting of a square real or complex matrix (Eigen's PartialPivLU): the
/// factorization behind solves, inverses, determinants and the reciprocal condition estimates that
/// decide whether a matrix is singular.
template <class Scalar>
class LuFactorization {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// @throws InputError "lu: matrix must be square, not RxC"
  explicit LuFactorization(const Eigen::Ref<const Matrix>& a);

  Eigen::Index size() const { return lu_.rows(); }
  /// A⁻¹ R; an empty right-hand side (no columns) gives an empty result.
  Matrix solve(const Eigen::Ref<const Matrix>& rhs) const;
  /// A⁻¹ as a matrix (for results that are inverses, such as inv(A); solve otherwise).
  Matrix inverse() const;
  /// Estimate of 1 / (‖A‖₁ ‖A⁻¹‖₁); 0 when a pivot is exactly zero, 1 for an empty matrix.
  double rcond() const { return rcond_; }
  Scalar determinant() const { return determinant_; }
  /// L (unit lower, its diagonal not stored) and U in one matrix, as LAPACK's getrf returns them.
  const Matrix& packed() const { return lu_; }
  /// Row k of P A is row row_permutation()(k) of A (0-based).
  const Eigen::VectorXi& row_permutation() const { return rows_; }
  /// True when some pivot of U is exactly zero.
  bool has_zero_pivot() const;

 private:
  Matrix lu_;
  Eigen::VectorXi rows_;
  double rcond_ = 1.0;
  Scalar determinant_ = Scalar(1);
};

extern template class LuFactorization<double>;
extern template class LuFactorization<std::complex<double>>;

/// Least-squares solution of A X = B for a rectangular or rank-deficient A by Householder QR with
/// column pivoting (the basic solution MATLAB's backslash returns for non-square A).
Eigen::MatrixXd least_squares_solve(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                    const Eigen::Ref<const Eigen::MatrixXd>& b);
Eigen::MatrixXcd least_squares_solve(const Eigen::Ref<const Eigen::MatrixXcd>& a,
                                     const Eigen::Ref<const Eigen::MatrixXcd>& b);

/// The minimum-norm least-squares solution of A X = B (complete orthogonal decomposition), for
/// underdetermined or rank-deficient problems.
Eigen::MatrixXd minimum_norm_solve(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b);

/// A = Q R by Householder reflections without pivoting (Eigen's HouseholderQR). Q (m × m, orthogonal)
/// is kept as its reflections, so applying it to a matrix costs O(m·k·cols) instead of forming Q.
class HouseholderQr {
 public:
  explicit HouseholderQr(const Eigen::Ref<const Eigen::MatrixXd>& a);

  /// Q as a dense m × m matrix.
  Eigen::MatrixXd q() const;
  /// R, m × n upper trapezoidal.
  Eigen::MatrixXd r() const;
  /// x ← Qᵀ x (x has m rows).
  void apply_transpose_on_the_left(Eigen::Ref<Eigen::MatrixXd> x) const;
  /// x ← x Q (x has m columns).
  void apply_on_the_right(Eigen::Ref<Eigen::MatrixXd> x) const;

 private:
  Eigen::MatrixXd packed_;       // R above the diagonal, the reflectors' essential parts below
  Eigen::VectorXd coefficients_;  // the reflectors' τ
};

/// Singular values, descending (one-sided Jacobi SVD, accurate for the small ones that decide ranks).
Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXd>& a);
Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXcd>& a);

/// A = U diag(s) Vᵀ (Jacobi SVD). Thin keeps min(m, n) columns of U and V; Full keeps all of them.
enum class SvdVectors { Thin, Full };
struct SingularValueFactors {
  Eigen::MatrixXd u;
  Eigen::VectorXd s;  // descending
  Eigen::MatrixXd v;
};
SingularValueFactors singular_value_decomposition(const Eigen::Ref<const Eigen::MatrixXd>& a, SvdVectors vectors);

/// Eigenvalues (and, when asked, unit eigenvectors as columns) of a complex square matrix, by
/// reduction to complex Schur form.
struct ComplexEigenDecomposition {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;  // empty unless with_vectors
  bool converged = true;     // false when the QR iteration did not converge
};
ComplexEigenDecomposition complex_eigen_decomposition(const Eigen::Ref<const Eigen::MatrixXcd>& a,
                                                      bool with_vectors);

/// A = U T Uᴴ with T upper triangular and U unitary.
struct ComplexSchurForm {
  Eigen::MatrixXcd t;
  Eigen::MatrixXcd u;
  bool converged = true;  // false when the QR iteration did not converge
};
ComplexSchurForm complex_schur(const Eigen::Ref<const Eigen::MatrixXcd>& a);

/// A = Q H Qᵀ with H upper Hessenberg and Q orthogonal (Householder reflections).
struct HessenbergForm {
  Eigen::MatrixXd h;
  Eigen::MatrixXd q;
};
HessenbergForm hessenberg(const Eigen::Ref<const Eigen::MatrixXd>& a);

}  // namespace ctl
