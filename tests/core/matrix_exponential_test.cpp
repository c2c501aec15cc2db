#include <gtest/gtest.h>

#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <ctl/core/matrix_exponential.hpp>

#include "support/reference.hpp"

namespace {

using Eigen::MatrixXd;

void expect_matrix_near(const MatrixXd& actual, const MatrixXd& expected, double relative_tolerance) {
  ASSERT_EQ(actual.rows(), expected.rows());
  ASSERT_EQ(actual.cols(), expected.cols());
  const double scale = std::max(1.0, expected.norm());
  EXPECT_LE((actual - expected).norm(), relative_tolerance * scale) << "actual\n" << actual << "\nexpected\n" << expected;
}

// A nilpotent matrix: the series terminates, e^A = I + A exactly.
TEST(Expm, NilpotentIsIdentityPlusA) {
  MatrixXd a(2, 2);
  a << 0, 3, 0, 0;
  MatrixXd expected(2, 2);
  expected << 1, 3, 0, 1;
  expect_matrix_near(ctl::expm(a), expected, 1e-15);
}

// A skew-symmetric matrix generates a rotation; θ = 10 needs scaling and squaring.
TEST(Expm, RotationAnalytic) {
  for (double theta : {0.01, 0.5, 2.0, 10.0, 100.0}) {
    MatrixXd a(2, 2);
    a << 0, -theta, theta, 0;
    MatrixXd expected(2, 2);
    expected << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    expect_matrix_near(ctl::expm(a), expected, 1e-13);
  }
}

TEST(Expm, DiagonalAnalytic) {
  const Eigen::Vector3d d(-30.0, 0.1, 2.5);
  const MatrixXd expected = d.array().exp().matrix().asDiagonal();
  expect_matrix_near(ctl::expm(MatrixXd(d.asDiagonal())), expected, 1e-14);
}

TEST(Expm, MatchesOctave) {
  const ctl::test::Reference ref("core/matrix_exponential.txt");
  for (const char* name : {"a1", "a2", "a3"}) {
    SCOPED_TRACE(name);
    expect_matrix_near(ctl::expm(ref.real(name)), ref.real(std::string("expm_") + name), 1e-12);
  }
}

TEST(Expm, EmptyMatrix) { EXPECT_EQ(ctl::expm(MatrixXd(0, 0)).size(), 0); }

TEST(Expm, Errors) {
  try {
    ctl::expm(MatrixXd::Zero(2, 3));
    FAIL();
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "expm: matrix must be square, not 2x3");
  }
  MatrixXd a = MatrixXd::Zero(2, 2);
  a(1, 0) = std::nan("");
  try {
    ctl::expm(a);
    FAIL();
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "expm: matrix must be finite (no NaN or Inf)");
  }
}

// Γ = A⁻¹(e^{Ah} - I) B when A is invertible.
TEST(ZohIntegrals, ClosedFormForInvertibleA) {
  MatrixXd a(2, 2), b(2, 1);
  a << -5, -1, 3, -1;
  b << 2, 5;
  const double h = 0.3;
  const auto zoh = ctl::zoh_integrals(a, b, h);
  const MatrixXd phi = ctl::expm(a * h);
  expect_matrix_near(zoh.phi, phi, 1e-14);
  expect_matrix_near(zoh.gamma, ctl::LuFactorization<double>(a).solve((phi - MatrixXd::Identity(2, 2)) * b), 1e-14);
}

// A double integrator: Φ = [1 h; 0 1], Γ = [h²/2; h].
TEST(ZohIntegrals, DoubleIntegrator) {
  MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const auto zoh = ctl::zoh_integrals(a, b, 0.5);
  MatrixXd phi(2, 2), gamma(2, 1);
  phi << 1, 0.5, 0, 1;
  gamma << 0.125, 0.5;
  expect_matrix_near(zoh.phi, phi, 1e-15);
  expect_matrix_near(zoh.gamma, gamma, 1e-15);
}

// Scalar x' = a x + u: Γ₀ = (e^{ah} - 1)/a, Γ₁ = (e^{ah} - 1 - a h)/(a² h).
TEST(FohIntegrals, ScalarClosedForm) {
  const double a = -2.0, h = 0.7;
  const auto foh = ctl::foh_integrals(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, 1.0), h);
  EXPECT_NEAR(foh.phi(0, 0), std::exp(a * h), 1e-15);
  EXPECT_NEAR(foh.gamma0(0, 0), (std::exp(a * h) - 1) / a, 1e-15);
  EXPECT_NEAR(foh.gamma1(0, 0), (std::exp(a * h) - 1 - a * h) / (a * a * h), 1e-15);
}

// Integrator with a ramp input u(σ) = σ/h: x(h) = h/2 = Γ₁.
TEST(FohIntegrals, IntegratorRamp) {
  const auto foh = ctl::foh_integrals(MatrixXd::Zero(1, 1), MatrixXd::Constant(1, 1, 1.0), 4.0);
  EXPECT_NEAR(foh.gamma0(0, 0), 4.0, 1e-14);
  EXPECT_NEAR(foh.gamma1(0, 0), 2.0, 1e-14);
}

TEST(HoldIntegrals, Errors) {
  try {
    ctl::zoh_integrals(MatrixXd::Zero(2, 2), MatrixXd::Zero(3, 1), 1.0);
    FAIL();
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "zoh_integrals: B must have 2 rows like A, not 3");
  }
  try {
    ctl::foh_integrals(MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 1), 0.0);
    FAIL();
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "foh_integrals: step length must be finite and > 0");
  }
}

}  // namespace
