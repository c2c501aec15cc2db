#include "imaginary_axis.hpp"

#include <algorithm>
#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/core/eigenvalues.hpp>
#include <ctl/core/error.hpp>
#include <limits>

namespace ctl::detail {

std::optional<std::vector<double>> singular_value_crossings(const Realization& g, double gamma, double tolerance) {
  const Eigen::Index n = g.a.rows(), m = g.b.cols(), p = g.c.rows();
  if (n == 0) return std::vector<double>{};
  const double g2 = gamma * gamma;
  const Eigen::MatrixXd r = g.d.transpose() * g.d - g2 * Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd s = g.d * g.d.transpose() - g2 * Eigen::MatrixXd::Identity(p, p);
  const LuFactorization<double> rlu(r), slu(s);
  const double rs = std::max(1.0, g2);
  // Singular (or nearly, relative to gamma²) R or S: the Hamiltonian test does not apply.
  const auto singular = [rs](const LuFactorization<double>& lu) {
    const double n = static_cast<double>(lu.size());
    return !(lu.rcond() > n * std::numeric_limits<double>::epsilon()) ||
           std::abs(lu.determinant()) < 1e-13 * std::pow(rs, n);
  };
  if (singular(rlu) || singular(slu)) return std::nullopt;
  const Eigen::MatrixXd rinv_dtc = rlu.solve(g.d.transpose() * g.c);
  const Eigen::MatrixXd rinv_bt = rlu.solve(g.b.transpose());
  Eigen::MatrixXd h(2 * n, 2 * n);
  h.topLeftCorner(n, n) = g.a - g.b * rinv_dtc;
  h.topRightCorner(n, n) = -gamma * g.b * rinv_bt;
  h.bottomLeftCorner(n, n) = gamma * g.c.transpose() * slu.solve(g.c);
  h.bottomRightCorner(n, n) = -g.a.transpose() + g.c.transpose() * g.d * rinv_bt;
  const Eigen::VectorXcd lambda = eigenvalues(h);
  std::vector<double> w;
  for (Eigen::Index k = 0; k < lambda.size(); ++k)
    if (std::abs(lambda(k).real()) <= tolerance * std::max(1.0, std::abs(lambda(k))) && lambda(k).imag() >= 0)
      w.push_back(lambda(k).imag());
  std::sort(w.begin(), w.end());
  return w;
}

std::vector<double> real_response_frequencies(const Realization& g, double tolerance) {
  const Eigen::Index n = g.a.rows();
  std::vector<double> w;
  if (n == 0) return w;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n + 1, 2 * n + 1), e = Eigen::MatrixXd::Zero(2 * n + 1, 2 * n + 1);
  a.topLeftCorner(n, n) = g.a;
  a.block(n, n, n, n) = -g.a;
  a.block(0, 2 * n, n, 1) = g.b;
  a.block(n, 2 * n, n, 1) = g.b;
  a.block(2 * n, 0, 1, n) = g.c;
  a.block(2 * n, n, 1, n) = g.c;
  e.topLeftCorner(2 * n, 2 * n).setIdentity();
  Eigen::VectorXcd z;
  try {
    z = finite_generalized_eigenvalues(a, e);
  } catch (const NumericError&) {
    return w;  // the grid search still finds the crossings
  }
  for (Eigen::Index k = 0; k < z.size(); ++k)
    if (std::abs(z(k).real()) <= tolerance * std::max(1.0, std::abs(z(k))) && z(k).imag() > 0) w.push_back(z(k).imag());
  std::sort(w.begin(), w.end());
  return w;
}

std::optional<Realization> bilinear_to_continuous(const Realization& g) {
  const Eigen::Index n = g.a.rows();
  if (n == 0) return g;
  const Eigen::MatrixXd ia = Eigen::MatrixXd::Identity(n, n) + g.a;
  const LuFactorization<double> lu(ia);
  if (!(lu.rcond() > 1e-12)) return std::nullopt;
  Realization r;
  const Eigen::MatrixXd inv_b = lu.solve(g.b);
  // C (I + A)⁻¹ as the transpose of (I + A)'⁻¹ C'.
  const Eigen::MatrixXd c_inv = LuFactorization<double>(ia.transpose()).solve(g.c.transpose()).transpose();
  r.a = lu.solve(g.a - Eigen::MatrixXd::Identity(n, n));
  r.b = std::sqrt(2.0) * inv_b;
  r.c = std::sqrt(2.0) * c_inv;
  r.d = g.d - g.c * inv_b;
  return r;
}

}  // namespace ctl::detail
