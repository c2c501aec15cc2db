// Singular values and Householder QR of include/ctl/core/dense.hpp: the only translation unit that
// instantiates Eigen's JacobiSVD and HouseholderQR.
#include <ctl/core/dense.hpp>

#include <Eigen/QR>
#include <Eigen/SVD>

namespace ctl {

HouseholderQr::HouseholderQr(const Eigen::Ref<const Eigen::MatrixXd>& a) : packed_(a), coefficients_(0) {
  if (a.size() == 0) return;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  packed_ = qr.matrixQR();
  coefficients_ = qr.hCoeffs();
}

namespace {

// The reflections as Eigen's HouseholderQR::householderQ() forms them.
Eigen::HouseholderSequence<Eigen::MatrixXd, Eigen::VectorXd> reflections(const Eigen::MatrixXd& packed,
                                                                         const Eigen::VectorXd& coefficients) {
  return {packed, coefficients};
}

}  // namespace

Eigen::MatrixXd HouseholderQr::q() const {
  const Eigen::Index m = packed_.rows();
  if (coefficients_.size() == 0) return Eigen::MatrixXd::Identity(m, m);
  return reflections(packed_, coefficients_);
}

Eigen::MatrixXd HouseholderQr::r() const { return packed_.triangularView<Eigen::Upper>(); }

void HouseholderQr::apply_transpose_on_the_left(Eigen::Ref<Eigen::MatrixXd> x) const {
  if (coefficients_.size() == 0 || x.size() == 0) return;
  x.applyOnTheLeft(reflections(packed_, coefficients_).transpose());
}

void HouseholderQr::apply_on_the_right(Eigen::Ref<Eigen::MatrixXd> x) const {
  if (coefficients_.size() == 0 || x.size() == 0) return;
  x.applyOnTheRight(reflections(packed_, coefficients_));
}

Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  if (a.size() == 0) return Eigen::VectorXd(0);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
}

Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXcd>& a) {
  if (a.size() == 0) return Eigen::VectorXd(0);
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(a).singularValues();
}

SingularValueFactors singular_value_decomposition(const Eigen::Ref<const Eigen::MatrixXd>& a, SvdVectors vectors) {
  const Eigen::Index m = a.rows(), n = a.cols(), k = std::min(m, n);
  const bool full = vectors == SvdVectors::Full;
  if (a.size() == 0)
    return {Eigen::MatrixXd::Identity(m, full ? m : k), Eigen::VectorXd(0), Eigen::MatrixXd::Identity(n, full ? n : k)};
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, full ? Eigen::ComputeFullU | Eigen::ComputeFullV
                                                     : Eigen::ComputeThinU | Eigen::ComputeThinV);
  return {svd.matrixU(), svd.singularValues(), svd.matrixV()};
}

}  // namespace ctl
