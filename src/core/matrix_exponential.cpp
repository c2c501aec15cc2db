#include <ctl/core/matrix_exponential.hpp>

#include <array>
#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <string>

namespace ctl {
namespace {

// Padé coefficients b_0..b_m of r_m (Higham 2005, Table 2.2 and eq. 2.1).
constexpr std::array<double, 4> kPade3 = {120.0, 60.0, 12.0, 1.0};
constexpr std::array<double, 6> kPade5 = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
constexpr std::array<double, 8> kPade7 = {17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0};
constexpr std::array<double, 10> kPade9 = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0,
                                           2162160.0,     110880.0,     3960.0,       90.0,        1.0};
constexpr std::array<double, 14> kPade13 = {64764752532480000.0, 32382376266240000.0, 7771770303897600.0,
                                            1187353796428800.0,  129060195264000.0,   10559470521600.0,
                                            670442572800.0,      33522128640.0,       1323241920.0,
                                            40840800.0,          960960.0,            16380.0,
                                            182.0,               1.0};
// θ_m: the largest ‖A‖₁ for which r_m(A) has backward error below unit roundoff (Higham 2005, Table 2.3).
constexpr double kTheta3 = 1.495585217958292e-2;
constexpr double kTheta5 = 2.539398330063230e-1;
constexpr double kTheta7 = 9.504178996162932e-1;
constexpr double kTheta9 = 2.097847961257068e0;
constexpr double kTheta13 = 5.371920351148152e0;

// r_m(A) = (V - U)⁻¹ (V + U) for U the odd and V the even part of p_m.
template <std::size_t N>
Eigen::MatrixXd pade_low_degree(const Eigen::MatrixXd& a, const std::array<double, N>& b) {
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd a2 = a * a;
  Eigen::MatrixXd power = identity;  // A^(2k)
  Eigen::MatrixXd u_inner = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t j = 0; j + 1 < N; j += 2) {
    v += b[j] * power;
    u_inner += b[j + 1] * power;
    power = power * a2;
  }
  const Eigen::MatrixXd u = a * u_inner;
  return LuFactorization<double>(v - u).solve(v + u);
}

Eigen::MatrixXd pade13(const Eigen::MatrixXd& a) {
  const auto& b = kPade13;
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd a2 = a * a;
  const Eigen::MatrixXd a4 = a2 * a2;
  const Eigen::MatrixXd a6 = a4 * a2;
  const Eigen::MatrixXd u =
      a * (a6 * (b[13] * a6 + b[11] * a4 + b[9] * a2) + b[7] * a6 + b[5] * a4 + b[3] * a2 + b[1] * identity);
  const Eigen::MatrixXd v =
      a6 * (b[12] * a6 + b[10] * a4 + b[8] * a2) + b[6] * a6 + b[4] * a4 + b[2] * a2 + b[0] * identity;
  return LuFactorization<double>(v - u).solve(v + u);
}

void check_hold_arguments(const char* function, const Eigen::Ref<const Eigen::MatrixXd>& a,
                          const Eigen::Ref<const Eigen::MatrixXd>& b, double h, bool allow_zero) {
  require(a.rows() == a.cols(), function,
          "A must be square, not " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()));
  require(b.rows() == a.rows(), function,
          "B must have " + std::to_string(a.rows()) + " rows like A, not " + std::to_string(b.rows()));
  require(std::isfinite(h) && (allow_zero ? h >= 0.0 : h > 0.0), function,
          allow_zero ? "step length must be finite and >= 0" : "step length must be finite and > 0");
}

}  // namespace

Eigen::MatrixXd expm(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  require(a.rows() == a.cols(), "expm",
          "matrix must be square, not " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()));
  require(a.allFinite(), "expm", "matrix must be finite (no NaN or Inf)");
  const Eigen::MatrixXd m = a;
  if (m.size() == 0) return m;
  const double norm1 = m.cwiseAbs().colwise().sum().maxCoeff();
  if (norm1 <= kTheta3) return pade_low_degree(m, kPade3);
  if (norm1 <= kTheta5) return pade_low_degree(m, kPade5);
  if (norm1 <= kTheta7) return pade_low_degree(m, kPade7);
  if (norm1 <= kTheta9) return pade_low_degree(m, kPade9);
  const int squarings = std::max(0, static_cast<int>(std::ceil(std::log2(norm1 / kTheta13))));
  Eigen::MatrixXd result = pade13(m * std::ldexp(1.0, -squarings));
  for (int i = 0; i < squarings; ++i) result = result * result;
  return result;
}

ZohIntegrals zoh_integrals(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                           double h) {
  check_hold_arguments("zoh_integrals", a, b, h, true);
  const Eigen::Index n = a.rows(), m = b.cols();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = a * h;
  augmented.topRightCorner(n, m) = b * h;
  const Eigen::MatrixXd e = expm(augmented);
  return {e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

FohIntegrals foh_integrals(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                           double h) {
  check_hold_arguments("foh_integrals", a, b, h, false);
  const Eigen::Index n = a.rows(), m = b.cols();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  augmented.topLeftCorner(n, n) = a * h;
  augmented.block(0, n, n, m) = b * h;
  augmented.block(n, n + m, m, m) = Eigen::MatrixXd::Identity(m, m) * h;
  const Eigen::MatrixXd e = expm(augmented);
  return {e.topLeftCorner(n, n), e.block(0, n, n, m), e.block(0, n + m, n, m) / h};
}

}  // namespace ctl
