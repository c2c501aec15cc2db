// Complex eigenvalues, complex Schur and Hessenberg forms of include/ctl/core/dense.hpp: the only
// translation unit that instantiates Eigen's ComplexEigenSolver, ComplexSchur and HessenbergDecomposition.
#include <ctl/core/dense.hpp>

#include <Eigen/Eigenvalues>

namespace ctl {

ComplexEigenDecomposition complex_eigen_decomposition(const Eigen::Ref<const Eigen::MatrixXcd>& a, bool with_vectors) {
  if (a.size() == 0) return {Eigen::VectorXcd(0), Eigen::MatrixXcd(0, 0)};
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(a, with_vectors);
  ComplexEigenDecomposition result{solver.eigenvalues(), Eigen::MatrixXcd(), solver.info() == Eigen::Success};
  if (with_vectors) result.vectors = solver.eigenvectors();
  return result;
}

ComplexSchurForm complex_schur(const Eigen::Ref<const Eigen::MatrixXcd>& a) {
  if (a.size() == 0) return {Eigen::MatrixXcd(0, 0), Eigen::MatrixXcd(0, 0)};
  const Eigen::ComplexSchur<Eigen::MatrixXcd> schur(a);
  return {schur.matrixT(), schur.matrixU(), schur.info() == Eigen::Success};
}

HessenbergForm hessenberg(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  if (a.size() == 0) return {Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 0)};
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(a);
  return {hess.matrixH(), hess.matrixQ()};
}

}  // namespace ctl
