// tests/model/model_test_helpers.hpp — transfer matrices of tf and zpk models evaluated directly from
// their definitions (independent of the conversions under test), and small constructors.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>
#include <initializer_list>

namespace ctl::test {

inline std::complex<double> delay_factor(double ts, double delay, std::complex<double> s) {
  if (delay == 0.0) return 1.0;
  return ts == 0.0 ? std::exp(-s * delay) : std::pow(s, -delay);
}

/// num(s)/den(s) · exp(−T s) (discrete: z^−T) per channel.
inline Eigen::MatrixXcd evaluate_tf(const TransferFunction& g, std::complex<double> s) {
  Eigen::MatrixXcd h(g.outputs(), g.inputs());
  const Eigen::MatrixXd total = g.total_delay();
  for (Eigen::Index i = 0; i < g.outputs(); ++i)
    for (Eigen::Index j = 0; j < g.inputs(); ++j)
      h(i, j) = g.numerator(i, j).evaluate(s) / g.denominator(i, j).evaluate(s) * delay_factor(g.ts(), total(i, j), s);
  return h;
}

/// k ∏(s − z)/∏(s − p) · exp(−T s) per channel.
inline Eigen::MatrixXcd evaluate_zpk(const ZeroPoleGain& g, std::complex<double> s) {
  Eigen::MatrixXcd h(g.outputs(), g.inputs());
  const Eigen::MatrixXd total = g.total_delay();
  for (Eigen::Index i = 0; i < g.outputs(); ++i)
    for (Eigen::Index j = 0; j < g.inputs(); ++j) {
      std::complex<double> v = g.gain(i, j);
      for (Eigen::Index k = 0; k < g.zeros(i, j).size(); ++k) v *= s - g.zeros(i, j)(k);
      for (Eigen::Index k = 0; k < g.poles(i, j).size(); ++k) v /= s - g.poles(i, j)(k);
      h(i, j) = v * delay_factor(g.ts(), total(i, j), s);
    }
  return h;
}

inline Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v;
}

inline Eigen::VectorXcd cvec(std::initializer_list<std::complex<double>> values) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (auto x : values) v(i++) = x;
  return v;
}

inline Eigen::MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> row_major) {
  Eigen::MatrixXd m(rows, cols);
  auto it = row_major.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

/// Test points away from typical poles: a few on the imaginary axis and in the right half plane
/// (continuous) or on and off the unit circle (discrete).
inline std::vector<std::complex<double>> test_points(double ts) {
  if (ts == 0.0) return {{0, 0.3}, {0, 1.7}, {0, 12.0}, {0.4, 2.2}, {-0.3, 0.9}};
  return {std::polar(1.0, 0.3), std::polar(1.0, 1.9), std::polar(1.3, 0.7), std::polar(0.95, 2.8)};
}

}  // namespace ctl::test
