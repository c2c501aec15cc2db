#include "siso_realization.hpp"

#include <Eigen/Householder>  // single reflections, applied in place
#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/core/eigenvalues.hpp>
#include <limits>
#include <vector>

namespace ctl::detail {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

}  // namespace

void balance(Eigen::MatrixXd& a, Eigen::Ref<Eigen::MatrixXd> b, Eigen::Ref<Eigen::MatrixXd> c) {
  const Eigen::Index n = a.rows();
  if (n < 2) return;
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double column = 0.0, row = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        column += std::abs(a(j, i));
        row += std::abs(a(i, j));
      }
      if (column == 0.0 || row == 0.0) continue;
      double f = 1.0;
      const double s = column + row;
      while (column < row / 2.0) column *= 2.0, row /= 2.0, f *= 2.0;
      while (column >= row * 2.0) column /= 2.0, row *= 2.0, f /= 2.0;
      if ((column + row) < 0.95 * s) {
        converged = false;
        // x_i -> x_i / f: column i times f, row i divided by f.
        a.col(i) *= f;
        a.row(i) /= f;
        b.row(i) /= f;
        c.col(i) *= f;
      }
    }
  }
}

namespace {

// Reduces (a, b, c) to its controllable part in controller-Hessenberg form: returns the size k and
// overwrites a (k × k, upper Hessenberg), c (k) and beta (b = beta e1).
Eigen::Index controllable_part(Eigen::MatrixXd& a, const Eigen::VectorXd& b, Eigen::RowVectorXd& c, double& beta) {
  const Eigen::Index n = a.rows();
  const double tol = static_cast<double>(n * n) * kEps * std::max({a.norm(), b.norm(), 1e-300});
  // Householder H with H b = beta e1.
  Eigen::VectorXd essential(n > 1 ? n - 1 : 0);
  double tau = 0.0;
  b.makeHouseholder(essential, tau, beta);
  if (std::abs(beta) <= tol) {
    beta = 0.0;
    return 0;
  }
  Eigen::VectorXd workspace(n);
  if (n > 1) {
    a.applyHouseholderOnTheLeft(essential, tau, workspace.data());
    a.applyHouseholderOnTheRight(essential, tau, workspace.data());
    c.applyHouseholderOnTheRight(essential, tau, workspace.data());
  }
  // The Hessenberg reduction's Q fixes e1, so b stays beta e1 while a becomes Hessenberg; a zero
  // subdiagonal entry marks the end of the controllable subspace.
  const HessenbergForm form = hessenberg(a);
  const Eigen::MatrixXd q = form.q;
  a = form.h;
  c = c * q;
  Eigen::Index k = 1;
  while (k < n && std::abs(a(k, k - 1)) > tol) ++k;
  a = a.topLeftCorner(k, k).eval();
  c = c.head(k).eval();
  return k;
}

}  // namespace

SisoRealization controllable_canonical(const Polynomial& num, const Polynomial& den, bool balanced) {
  const Eigen::Index n = den.degree();
  const double lead = den.leading();
  SisoRealization r;
  Eigen::VectorXd numerator = Eigen::VectorXd::Zero(n + 1);
  if (!num.is_zero()) numerator.tail(num.coefficients().size()) = num.coefficients() / lead;
  const Eigen::VectorXd monic = den.coefficients() / lead;
  r.d = numerator(0);
  r.a = Eigen::MatrixXd::Zero(n, n);
  r.b = Eigen::VectorXd::Zero(n);
  r.c = Eigen::RowVectorXd::Zero(n);
  if (n == 0) return r;
  for (Eigen::Index j = 0; j < n; ++j) {
    r.a(0, j) = -monic(j + 1);
    r.c(j) = numerator(j + 1) - r.d * monic(j + 1);
  }
  for (Eigen::Index i = 1; i < n; ++i) r.a(i, i - 1) = 1.0;
  r.b(0) = 1.0;
  if (balanced) {
    Eigen::MatrixXd b = r.b, c = r.c;
    balance(r.a, b, c);
    r.b = b.col(0);
    r.c = c.row(0);
  }
  return r;
}

SisoRealization cascade(const SisoRealization& first, const SisoRealization& second) {
  const Eigen::Index n1 = first.a.rows(), n2 = second.a.rows();
  SisoRealization r;
  r.a = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  r.a.topLeftCorner(n1, n1) = first.a;
  r.a.bottomRightCorner(n2, n2) = second.a;
  r.a.bottomLeftCorner(n2, n1) = second.b * first.c;
  r.b.resize(n1 + n2);
  r.b << first.b, second.b * first.d;
  r.c.resize(n1 + n2);
  r.c << second.d * first.c, second.c;
  r.d = second.d * first.d;
  return r;
}

namespace {

struct Section {
  std::vector<std::complex<double>> poles;  // one real, two reals, or a conjugate pair (imag > 0 first)
  std::vector<std::complex<double>> zeros;  // at most as many as poles, same pairing rule
};

bool is_real(std::complex<double> v) { return v.imag() == 0.0; }

// Splits into real values and the upper members of conjugate pairs (the constructor of ZeroPoleGain
// checked the pairing, up to rounding; the lower members are taken as exact conjugates).
void split(const Eigen::VectorXcd& v, std::vector<double>& reals, std::vector<std::complex<double>>& pairs) {
  const double tol = 1e-3 * std::sqrt(kEps);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::abs(v(i).imag()) <= tol * std::max(1.0, std::abs(v(i))))
      reals.push_back(v(i).real());
    else if (v(i).imag() > 0)
      pairs.push_back(v(i));
  }
}

// Realization of one section: a 1st-order or 2nd-order denominator and a numerator of lower or equal
// degree (monic factors).
SisoRealization realize(const Section& s) {
  SisoRealization r;
  Eigen::VectorXcd z(static_cast<Eigen::Index>(s.zeros.size()));
  for (std::size_t i = 0; i < s.zeros.size(); ++i) z(static_cast<Eigen::Index>(i)) = s.zeros[i];
  if (s.zeros.size() == 2 && !is_real(s.zeros[0])) z(1) = std::conj(z(0));
  const Eigen::VectorXd num = poly(z);
  if (s.poles.size() == 1) {
    const double p = s.poles[0].real();
    r.a = Eigen::MatrixXd::Constant(1, 1, p);
    r.b = Eigen::VectorXd::Ones(1);
    r.c = Eigen::RowVectorXd::Constant(1, num.size() == 2 ? p + num(1) : 1.0);  // (s - z)/(s - p) = 1 + (p - z)/(s - p)
    r.d = num.size() == 2 ? 1.0 : 0.0;
    return r;
  }
  // Second order: the feedthrough is the s^2 coefficient of num, the rest r1 s + r0.
  Eigen::VectorXd den(3);
  const bool complex_pair = !is_real(s.poles[0]);
  if (complex_pair) {
    const std::complex<double> p = s.poles[0];
    den << 1.0, -2.0 * p.real(), std::norm(p);
  } else {
    const double p1 = s.poles[0].real(), p2 = s.poles[1].real();
    den << 1.0, -(p1 + p2), p1 * p2;
  }
  Eigen::VectorXd padded = Eigen::VectorXd::Zero(3);
  padded.tail(num.size()) = num;
  r.d = padded(0);
  const double r1 = padded(1) - r.d * den(1), r0 = padded(2) - r.d * den(2);
  r.a.resize(2, 2);
  r.b.resize(2);
  r.c.resize(2);
  if (complex_pair) {
    // Real modal form [σ ω; −ω σ], b = e2: (sI − a)⁻¹ b = [ω; s − σ] / den.
    const double sigma = s.poles[0].real(), omega = s.poles[0].imag();
    r.a << sigma, omega, -omega, sigma;
    r.b << 0.0, 1.0;
    r.c << (r0 + r1 * sigma) / omega, r1;
  } else {
    // Two real poles in cascade form [p1 0; 1 p2], b = e1: (sI − a)⁻¹ b = [1/(s − p1); 1/den].
    const double p1 = s.poles[0].real(), p2 = s.poles[1].real();
    r.a << p1, 0.0, 1.0, p2;
    r.b << 1.0, 0.0;
    r.c << r1, r0 + r1 * p2;
  }
  return r;
}

}  // namespace

SisoRealization zpk_sections(const Eigen::VectorXcd& zeros, const Eigen::VectorXcd& poles, double gain) {
  std::vector<double> real_poles, real_zeros;
  std::vector<std::complex<double>> pole_pairs, zero_pairs;
  split(poles, real_poles, pole_pairs);
  split(zeros, real_zeros, zero_pairs);
  std::vector<Section> sections;
  for (auto p : pole_pairs) sections.push_back({{p, std::conj(p)}, {}});
  // Complex zero pairs go with complex pole pairs, then with two real poles (always enough: a proper
  // model has at most as many zeros as poles).
  std::size_t next_zero_pair = 0;
  for (auto& s : sections)
    if (next_zero_pair < zero_pairs.size()) {
      const auto z = zero_pairs[next_zero_pair++];
      s.zeros = {z, std::conj(z)};
    }
  std::size_t next_real_pole = 0;
  while (next_zero_pair < zero_pairs.size() && next_real_pole + 1 < real_poles.size()) {
    const auto z = zero_pairs[next_zero_pair++];
    sections.push_back({{real_poles[next_real_pole], real_poles[next_real_pole + 1]}, {z, std::conj(z)}});
    next_real_pole += 2;
  }
  for (; next_real_pole < real_poles.size(); ++next_real_pole) sections.push_back({{real_poles[next_real_pole]}, {}});
  // Real zeros: first to sections without zeros, then wherever a slot is left.
  std::size_t next_real_zero = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (auto& s : sections)
      while (next_real_zero < real_zeros.size() && s.zeros.size() < s.poles.size() &&
             (pass == 1 || s.zeros.empty()) && (s.zeros.empty() || is_real(s.zeros[0])))
        s.zeros.push_back(real_zeros[next_real_zero++]);

  SisoRealization result;
  result.a.resize(0, 0);
  result.b.resize(0);
  result.c.resize(0);
  result.d = 1.0;
  for (const auto& s : sections) result = cascade(result, realize(s));
  // The gain on the output side of the last section.
  result.c *= gain;
  result.d *= gain;
  return result;
}

SisoZpk channel_zpk(const Eigen::Ref<const Eigen::MatrixXd>& a_in, const Eigen::Ref<const Eigen::VectorXd>& b_in,
                    const Eigen::Ref<const Eigen::RowVectorXd>& c_in, double d) {
  SisoZpk result;
  Eigen::MatrixXd a = a_in;
  Eigen::RowVectorXd c = c_in;
  double beta = 0.0;
  Eigen::Index k = a.rows() == 0 ? 0 : controllable_part(a, b_in, c, beta);
  if (k > 0) {
    // Observability staircase on the dual (a', c', b'): its controllable part is the observable part
    // of the primal, and the dual's transfer function is the same scalar.
    Eigen::MatrixXd dual_a = a.transpose();
    Eigen::RowVectorXd dual_c = Eigen::RowVectorXd::Zero(k);
    dual_c(0) = beta;
    const Eigen::VectorXd dual_b = c.transpose();
    k = controllable_part(dual_a, dual_b, dual_c, beta);
    a = dual_a;
    c = dual_c;
  }
  if (k == 0) {
    result.gain = d;
    return result;
  }
  // Minimal: (a, beta e1, c, d) with a upper Hessenberg.
  result.poles = eigenvalues(a);
  const double tol = static_cast<double>(k) * 10.0 * kEps * c.norm();
  double gain = 1.0;
  double b_head = beta;
  double feedthrough = d;
  Eigen::Index start = 0;
  // Each pass peels one infinite zero: det[sI − A, −b e1; c, d] = b · det of the same pencil for
  // (A(2:, 2:), A(2, 1) e1, c(2:), c(1)) when d = 0.
  while (start < k && (start == 0 ? feedthrough == 0.0 : std::abs(feedthrough) <= tol)) {
    gain *= b_head;
    b_head = a(start + 1 < k ? start + 1 : start, start);
    feedthrough = c(start);
    ++start;
  }
  if (start == k && (k == 0 || std::abs(feedthrough) <= tol)) {
    // Only possible for an identically zero channel, which a minimal realization excludes; kept for safety.
    return SisoZpk{};
  }
  const Eigen::Index m = k - start;
  Eigen::MatrixXd reduced = a.bottomRightCorner(m, m);
  if (m > 0) reduced.row(0) -= (b_head / feedthrough) * c.tail(m);
  result.zeros = eigenvalues(reduced);
  result.gain = gain * feedthrough;
  return result;
}

}  // namespace ctl::detail
