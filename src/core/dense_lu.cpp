// The LU factorization and the least-squares solve of include/ctl/core/dense.hpp: the only translation
// unit that instantiates Eigen's PartialPivLU and ColPivHouseholderQR.
#include <ctl/core/dense.hpp>

#include <Eigen/LU>
#include <ctl/core/error.hpp>
#include <string>
#include <Eigen/QR>

namespace ctl {

template <class Scalar>
LuFactorization<Scalar>::LuFactorization(const Eigen::Ref<const Matrix>& a) {
  require(a.rows() == a.cols(), "lu",
          "matrix must be square, not " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()));
  if (a.size() == 0) {
    lu_ = Matrix(a.rows(), a.cols());
    rows_ = Eigen::VectorXi(a.rows());
    return;
  }
  const Eigen::PartialPivLU<Matrix> lu(a);
  lu_ = lu.matrixLU();
  // Eigen's P sends row i of A to row indices(i) of P A; store the inverse map.
  const auto& sent_to = lu.permutationP().indices();
  rows_ = Eigen::VectorXi(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) rows_(sent_to(i)) = static_cast<int>(i);
  rcond_ = has_zero_pivot() ? 0.0 : lu.rcond();
  determinant_ = lu.determinant();
}

template <class Scalar>
bool LuFactorization<Scalar>::has_zero_pivot() const {
  for (Eigen::Index k = 0; k < lu_.rows(); ++k)
    if (lu_(k, k) == Scalar(0)) return true;
  return false;
}

template <class Scalar>
typename LuFactorization<Scalar>::Matrix LuFactorization<Scalar>::solve(const Eigen::Ref<const Matrix>& rhs) const {
  // Eigen's triangular solvers touch coefficient (0, 0) even when there is nothing to solve.
  if (rhs.size() == 0) return Matrix(lu_.rows(), rhs.cols());
  // P A = L U, so A⁻¹ R = U⁻¹ L⁻¹ (P R), as PartialPivLU::solve computes it.
  Matrix x(rhs.rows(), rhs.cols());
  for (Eigen::Index k = 0; k < rhs.rows(); ++k) x.row(k) = rhs.row(rows_(k));
  lu_.template triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu_.template triangularView<Eigen::Upper>().solveInPlace(x);
  return x;
}

template <class Scalar>
typename LuFactorization<Scalar>::Matrix LuFactorization<Scalar>::inverse() const {
  return solve(Matrix::Identity(lu_.rows(), lu_.rows()));
}

template class LuFactorization<double>;
template class LuFactorization<std::complex<double>>;

namespace {

template <class Matrix>
Matrix column_pivoted_qr_solve(const Eigen::Ref<const Matrix>& a, const Eigen::Ref<const Matrix>& b) {
  if (a.cols() == 0 || b.cols() == 0) return Matrix::Zero(a.cols(), b.cols());
  if (a.rows() == 0) return Matrix::Zero(a.cols(), b.cols());
  return Eigen::ColPivHouseholderQR<Matrix>(a).solve(b);
}

}  // namespace

Eigen::MatrixXd least_squares_solve(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                    const Eigen::Ref<const Eigen::MatrixXd>& b) {
  return column_pivoted_qr_solve<Eigen::MatrixXd>(a, b);
}

Eigen::MatrixXcd least_squares_solve(const Eigen::Ref<const Eigen::MatrixXcd>& a,
                                     const Eigen::Ref<const Eigen::MatrixXcd>& b) {
  return column_pivoted_qr_solve<Eigen::MatrixXcd>(a, b);
}

Eigen::MatrixXd minimum_norm_solve(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b) {
  if (a.size() == 0 || b.cols() == 0) return Eigen::MatrixXd::Zero(a.cols(), b.cols());
  return Eigen::MatrixXd(a).completeOrthogonalDecomposition().solve(b);
}

}  // namespace ctl
