// evaluate(): transfer matrices of state-space models at complex points, checked against the
// analytic rational functions and delay factors.
#include <ctl/core/dense.hpp>
#include <ctl/model/evaluate.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace ctl {
namespace {

using Complex = std::complex<double>;
using Eigen::MatrixXd;

MatrixXd mat(std::initializer_list<std::initializer_list<double>> rows) {
  MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    Eigen::Index j = 0;
    for (double v : row) m(i, j++) = v;
    ++i;
  }
  return m;
}

void expect_complex_near(Complex actual, Complex expected, double tol = 1e-12) {
  EXPECT_NEAR(actual.real(), expected.real(), tol * std::max(1.0, std::abs(expected)));
  EXPECT_NEAR(actual.imag(), expected.imag(), tol * std::max(1.0, std::abs(expected)));
}

TEST(Evaluate, SecondOrderSisoMatchesRational) {
  // Controllable canonical form of (s + 3) / (s^2 + 3 s + 2).
  const StateSpace g(mat({{0, 1}, {-2, -3}}), mat({{0}, {1}}), mat({{3, 1}}), mat({{0}}));
  for (const Complex s : {Complex(0, 0.5), Complex(0, 10), Complex(-0.5, 2), Complex(3, -1)}) {
    const Complex expected = (s + 3.0) / (s * s + 3.0 * s + 2.0);
    expect_complex_near(evaluate(g, s)(0, 0), expected);
  }
}

TEST(Evaluate, MimoMatchesResolvent) {
  const MatrixXd a = mat({{-1, 2, 0}, {0, -3, 1}, {1, 0, -4}});
  const MatrixXd b = mat({{1, 0}, {0, 1}, {1, 1}});
  const MatrixXd c = mat({{1, 1, 0}, {0, 2, -1}});
  const MatrixXd d = mat({{0.5, 0}, {0, -1}});
  const StateSpace g(a, b, c, d);
  const Complex s(0.3, 1.7);
  const Eigen::MatrixXcd resolvent = ctl::LuFactorization<Complex>(s * Eigen::MatrixXcd::Identity(3, 3) - a.cast<Complex>()).inverse();
  const Eigen::MatrixXcd expected = d.cast<Complex>() + c.cast<Complex>() * resolvent * b.cast<Complex>();
  const Eigen::MatrixXcd actual = evaluate(g, s);
  ASSERT_EQ(actual.rows(), 2);
  ASSERT_EQ(actual.cols(), 2);
  for (Eigen::Index i = 0; i < 2; ++i)
    for (Eigen::Index j = 0; j < 2; ++j) expect_complex_near(actual(i, j), expected(i, j));
}

TEST(Evaluate, PoleGivesInf) {
  const StateSpace integrator(mat({{0}}), mat({{1}}), mat({{1}}), mat({{0}}));
  EXPECT_TRUE(std::isinf(std::abs(evaluate(integrator, Complex(0, 0))(0, 0))));
}

TEST(Evaluate, InputAndOutputDelays) {
  StateSpace g(mat({{-1}}), mat({{1}}), mat({{1}}), mat({{0}}));
  g.set_input_delay(Eigen::VectorXd::Constant(1, 0.5));
  g.set_output_delay(Eigen::VectorXd::Constant(1, 0.25));
  const double w = 2.0;
  const Complex s(0, w);
  expect_complex_near(evaluate(g, s)(0, 0), std::exp(-0.75 * s) / (s + 1.0));
}

TEST(Evaluate, InternalDelayFeedbackLoop) {
  // T = G e^{-s} / (1 + G e^{-s}) with G = 1/(s+1), in the LFT form: w = z(t - 1), z = u - y_G ... here
  // x' = -x + w, y = x, z = u - x, so y = G Δ (u - y).
  StateSpace t(mat({{-1}}), mat({{0}}), mat({{1}}), mat({{0}}));
  InternalDelay delay;
  delay.b2 = mat({{1}});
  delay.c2 = mat({{-1}});
  delay.d12 = mat({{0}});
  delay.d21 = mat({{1}});
  delay.d22 = mat({{0}});
  delay.tau = Eigen::VectorXd::Constant(1, 1.0);
  t.set_internal_delay(delay);
  for (const double w : {0.1, 1.0, 5.0}) {
    const Complex s(0, w);
    const Complex gd = std::exp(-s) / (s + 1.0);
    expect_complex_near(evaluate(t, s)(0, 0), gd / (1.0 + gd));
  }
}

TEST(Evaluate, DiscreteDelayIsPowerOfZ) {
  StateSpace g(mat({{0.5}}), mat({{1}}), mat({{1}}), mat({{0}}), 0.1);
  g.set_input_delay(Eigen::VectorXd::Constant(1, 2.0));
  const Complex z = frequency_point(0.1, 3.0);
  expect_complex_near(z, std::polar(1.0, 0.3));
  expect_complex_near(evaluate(g, z)(0, 0), std::pow(z, -2) / (z - 0.5));
}

TEST(Evaluate, ManyPointsAgreeWithOne) {
  const StateSpace g(mat({{0, 1}, {-4, -0.4}}), mat({{0}, {4}}), mat({{1, 0}}), mat({{0}}));
  Eigen::VectorXcd points(3);
  points << Complex(0, 0.1), Complex(0, 2), Complex(0, 30);
  const auto values = evaluate(g, points);
  ASSERT_EQ(values.size(), 3u);
  for (Eigen::Index k = 0; k < 3; ++k) {
    const Complex s = points(k);
    expect_complex_near(values[static_cast<std::size_t>(k)](0, 0), 4.0 / (s * s + 0.4 * s + 4.0));
  }
}

TEST(Evaluate, StaticGain) {
  const StateSpace k = StateSpace::gain(mat({{2, -1}}));
  const Eigen::MatrixXcd value = evaluate(k, Complex(0, 1));
  expect_complex_near(value(0, 0), 2.0);
  expect_complex_near(value(0, 1), -1.0);
}

}  // namespace
}  // namespace ctl
