#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <ctl/freq/decibel.hpp>
#include <ctl/freq/freqresp.hpp>
#include <ctl/freq/frequency_evaluator.hpp>
#include <ctl/freq/frequency_grid.hpp>
#include <ctl/freq/hessenberg_solver.hpp>
#include <numbers>

#include "freq/models.hpp"

namespace {

using ctl::test::Reference;
using ctl::test::stored_model;
using ctl::test::tf_model;
using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

const Reference& ref() {
  static const Reference r("freq/freq.txt");
  return r;
}

Eigen::VectorXd w() { return ref().vector("w"); }

// Relative closeness, with an absolute floor for values near zero.
void expect_close(double actual, double expected, double tol) {
  EXPECT_NEAR(actual, expected, tol * std::max(1.0, std::abs(expected)));
}

TEST(Freqresp, FirstOrderAnalytic) {
  const auto g = tf_model({1}, {1, 1});
  Eigen::VectorXd freqs(3);
  freqs << 0.0, 1.0, 10.0;
  const auto h = ctl::freqresp(g, freqs);
  for (int k = 0; k < 3; ++k) {
    const Complex expected = 1.0 / Complex(1.0, freqs(k));
    EXPECT_NEAR(std::abs(h[k](0, 0) - expected), 0.0, 1e-15);
  }
}

TEST(Bode, ThirdOrderMatchesOctave) {
  const auto r = ctl::bode(stored_model(ref(), "A"), w());
  const Eigen::VectorXd mag = ref().vector("A_mag"), pha = ref().vector("A_pha");
  for (Eigen::Index k = 0; k < mag.size(); ++k) {
    expect_close(r.magnitude[k](0, 0), mag(k), 1e-12);
    EXPECT_NEAR(r.phase[k](0, 0), pha(k), 1e-9);
  }
}

TEST(Bode, LightlyDampedBiproperMatchesOctave) {
  const auto r = ctl::bode(stored_model(ref(), "B"), w());
  const Eigen::VectorXd mag = ref().vector("B_mag"), pha = ref().vector("B_pha");
  for (Eigen::Index k = 0; k < mag.size(); ++k) {
    expect_close(r.magnitude[k](0, 0), mag(k), 1e-11);
    EXPECT_NEAR(r.phase[k](0, 0), pha(k), 1e-8);
  }
}

TEST(Bode, DoubleIntegratorPhaseMatchesOctave) {
  const auto r = ctl::bode(stored_model(ref(), "I"), w());
  const Eigen::VectorXd mag = ref().vector("I_mag"), pha = ref().vector("I_pha");
  for (Eigen::Index k = 0; k < mag.size(); ++k) {
    expect_close(r.magnitude[k](0, 0), mag(k), 1e-11);
    EXPECT_NEAR(r.phase[k](0, 0), pha(k), 1e-8);
  }
}

TEST(Bode, DiscreteMatchesOctave) {
  const auto r = ctl::bode(stored_model(ref(), "D", 0.3), ref().vector("wd"));
  const Eigen::VectorXd mag = ref().vector("D_mag"), pha = ref().vector("D_pha");
  for (Eigen::Index k = 0; k < mag.size(); ++k) {
    expect_close(r.magnitude[k](0, 0), mag(k), 1e-11);
    EXPECT_NEAR(r.phase[k](0, 0), pha(k), 1e-8);
  }
}

TEST(Nyquist, MatchesOctave) {
  const auto r = ctl::nyquist(stored_model(ref(), "A"), w());
  const Eigen::VectorXd re = ref().vector("A_re"), im = ref().vector("A_im");
  for (Eigen::Index k = 0; k < re.size(); ++k) {
    EXPECT_NEAR(r.real[k](0, 0), re(k), 1e-12 * std::max(1.0, std::abs(re(k))));
    EXPECT_NEAR(r.imag[k](0, 0), im(k), 1e-12 * std::max(1.0, std::abs(im(k))));
  }
}

TEST(Nichols, MatchesOctave) {
  const auto r = ctl::nichols(stored_model(ref(), "B"), w());
  const Eigen::VectorXd mag = ref().vector("B_nichols_mag"), pha = ref().vector("B_nichols_pha");
  for (Eigen::Index k = 0; k < mag.size(); ++k) {
    expect_close(r.magnitude[k](0, 0), mag(k), 1e-11);
    EXPECT_NEAR(r.phase[k](0, 0), pha(k), 1e-8);
  }
}

TEST(Freqresp, MimoMatchesOctave) {
  const auto h = ctl::freqresp(stored_model(ref(), "M"), w());
  for (int k = 0; k < w().size(); ++k) {
    const Eigen::MatrixXcd expected = ref().complex("M_resp" + std::to_string(k + 1));
    EXPECT_LT((h[k] - expected).norm(), 1e-12 * std::max(1.0, expected.norm())) << "at w = " << w()(k);
  }
}

TEST(Freqresp, DiscreteMimoMatchesOctave) {
  const auto h = ctl::freqresp(stored_model(ref(), "MD", 0.1), ref().vector("wd"));
  const Eigen::MatrixXcd expected = ref().complex("MD_resp3");
  EXPECT_LT((h[2] - expected).norm(), 1e-11 * expected.norm());
}

TEST(Sigma, MimoMatchesOctave) {
  const auto s = ctl::sigma(stored_model(ref(), "M"), w());
  const Eigen::MatrixXd expected = ref().real("M_sigma");
  ASSERT_EQ(s.sv.rows(), 2);
  EXPECT_LT((s.sv - expected).norm(), 1e-11 * expected.norm());
}

TEST(Sigma, DiscreteMimoMatchesOctave) {
  const auto s = ctl::sigma(stored_model(ref(), "MD", 0.1), ref().vector("wd"));
  const Eigen::MatrixXd expected = ref().real("MD_sigma");
  EXPECT_LT((s.sv - expected).norm(), 1e-10 * expected.norm());
}

TEST(Freqresp, DiscreteAnalytic) {
  // 1/(z - 0.5) at z = e^{jωTs}
  const auto g = tf_model({1}, {1, -0.5}, 0.2);
  Eigen::VectorXd freqs(3);
  freqs << 0.0, 3.0, kPi / 0.2;
  const auto h = ctl::freqresp(g, freqs);
  for (int k = 0; k < 3; ++k) {
    const Complex expected = 1.0 / (std::polar(1.0, freqs(k) * 0.2) - 0.5);
    EXPECT_NEAR(std::abs(h[k](0, 0) - expected), 0.0, 1e-14);
  }
}

TEST(Freqresp, UnspecifiedSampleTimeIsOneSecond) {
  const auto g = tf_model({1}, {1, -0.5}, -1.0);
  Eigen::VectorXd freqs(1);
  freqs << 2.0;
  const Complex expected = 1.0 / (std::polar(1.0, 2.0) - 0.5);
  EXPECT_NEAR(std::abs(ctl::freqresp(g, freqs)[0](0, 0) - expected), 0.0, 1e-14);
}

TEST(Freqresp, InputAndOutputDelays) {
  // 2x1: [1/(s+1); 2/(s+2)] with input delay 0.3 and output delays 0.1, 0.5.
  Eigen::MatrixXd a(2, 2), b(2, 1), c(2, 2), d = Eigen::MatrixXd::Zero(2, 1);
  a << -1, 0, 0, -2;
  b << 1, 1;
  c << 1, 0, 0, 2;
  ctl::StateSpace g(a, b, c, d);
  g.set_input_delay(Eigen::VectorXd::Constant(1, 0.3));
  Eigen::VectorXd od(2);
  od << 0.1, 0.5;
  g.set_output_delay(od);
  Eigen::VectorXd freqs(2);
  freqs << 0.7, 12.0;
  const auto h = ctl::freqresp(g, freqs);
  for (int k = 0; k < 2; ++k) {
    const Complex s(0, freqs(k));
    EXPECT_NEAR(std::abs(h[k](0, 0) - std::exp(-0.4 * s) / (s + 1.0)), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(h[k](1, 0) - 2.0 * std::exp(-0.8 * s) / (s + 2.0)), 0.0, 1e-14);
  }
}

TEST(Freqresp, InternalDelayFeedbackLoop) {
  // x' = -x + w, y = x, z = r - x, w(t) = z(t - τ): the unity feedback of e^{-sτ}/(s + 1).
  ctl::StateSpace g(Eigen::MatrixXd::Constant(1, 1, -1), Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 1),
                    Eigen::MatrixXd::Zero(1, 1));
  ctl::InternalDelay delay;
  delay.b2 = Eigen::MatrixXd::Ones(1, 1);
  delay.c2 = -Eigen::MatrixXd::Ones(1, 1);
  delay.d12 = Eigen::MatrixXd::Zero(1, 1);
  delay.d21 = Eigen::MatrixXd::Ones(1, 1);
  delay.d22 = Eigen::MatrixXd::Zero(1, 1);
  delay.tau = Eigen::VectorXd::Constant(1, 0.5);
  g.set_internal_delay(delay);
  Eigen::VectorXd freqs(3);
  freqs << 0.0, 1.3, 9.0;
  const auto h = ctl::freqresp(g, freqs);
  for (int k = 0; k < 3; ++k) {
    const Complex s(0, freqs(k)), e = std::exp(-0.5 * s);
    EXPECT_NEAR(std::abs(h[k](0, 0) - e / (s + 1.0 + e)), 0.0, 1e-14);
  }
}

TEST(Freqresp, DiscreteDelayIsAPowerOfZ) {
  auto g = tf_model({1}, {1, -0.5}, 0.1);
  g.set_input_delay(Eigen::VectorXd::Constant(1, 3));
  Eigen::VectorXd freqs(1);
  freqs << 7.0;
  const Complex z = std::polar(1.0, 0.7);
  EXPECT_NEAR(std::abs(ctl::freqresp(g, freqs)[0](0, 0) - std::pow(z, -3) / (z - 0.5)), 0.0, 1e-14);
}

TEST(Freqresp, PoleOnTheAxisGivesHugeOrInf) {
  const auto g = tf_model({1}, {1, 0, 4});  // poles at ±2j
  Eigen::VectorXd freqs(2);
  freqs << 2.0, 0.0;
  const auto h = ctl::freqresp(g, freqs);
  EXPECT_GT(std::abs(h[0](0, 0)), 1e12);
  EXPECT_NEAR(h[1](0, 0).real(), 0.25, 1e-15);
}

TEST(Freqresp, StaticGain) {
  const auto g = ctl::StateSpace::gain(Eigen::MatrixXd::Constant(2, 2, 3.0));
  const auto h = ctl::freqresp(g, Eigen::VectorXd::Constant(1, 5.0));
  EXPECT_EQ(h[0], Eigen::MatrixXcd::Constant(2, 2, 3.0));
}

TEST(Freqresp, RejectsNonFiniteFrequencies) {
  Eigen::VectorXd freqs(1);
  freqs << std::nan("");
  try {
    ctl::freqresp(tf_model({1}, {1, 1}), freqs);
    FAIL();
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "freqresp: frequencies must be finite (no NaN or Inf)");
  }
}

TEST(Bode, RejectsNegativeFrequencies) {
  try {
    ctl::bode(tf_model({1}, {1, 1}), Eigen::VectorXd::Constant(1, -1.0));
    FAIL();
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "bode: frequencies must be finite and >= 0");
  }
}

TEST(Bode, TripleIntegratorStartsAtMinus270) {
  const auto r = ctl::bode(tf_model({1}, {1, 0, 0, 0}), Eigen::VectorXd::LinSpaced(3, 0.1, 10.0));
  for (const auto& p : r.phase) EXPECT_NEAR(p(0, 0), -270.0, 1e-9);
}

TEST(Bode, NegativeGainStartsAt180) {
  const auto r = ctl::bode(tf_model({-1}, {1, 1}), Eigen::VectorXd::LinSpaced(2, 0.1, 1.0));
  EXPECT_NEAR(r.phase[0](0, 0), 180.0 - std::atan(0.1) * 180 / kPi, 1e-9);
  EXPECT_NEAR(r.phase[1](0, 0), 135.0, 1e-9);
}

TEST(Bode, DelayPhaseUnwrapsContinuously) {
  auto g = tf_model({1}, {1, 1});
  g.set_input_delay(Eigen::VectorXd::Constant(1, 2.0));
  const Eigen::VectorXd freqs = Eigen::VectorXd::LinSpaced(400, 0.01, 20.0);
  const auto r = ctl::bode(g, freqs);
  for (Eigen::Index k = 0; k < freqs.size(); ++k)
    EXPECT_NEAR(r.phase[k](0, 0), -(std::atan(freqs(k)) + 2.0 * freqs(k)) * 180 / kPi, 1e-8);
}

TEST(Bode, AutomaticGridResolvesResonance) {
  // ζ = 0.001 at ωn = 10: the peak 1/(2ζ) = 500 must be caught within 1 %.
  const auto g = tf_model({100}, {1, 0.02, 100});
  const auto r = ctl::bode(g);
  double peak = 0;
  for (const auto& m : r.magnitude) peak = std::max(peak, m(0, 0));
  EXPECT_NEAR(peak, 1.0 / (2 * 0.001 * std::sqrt(1 - 1e-6)), 5.0);
  EXPECT_LE(r.w(0), 1.0);
  EXPECT_GE(r.w(r.w.size() - 1), 100.0);
}

TEST(FrequencyGrid, DiscreteEndsAtNyquist) {
  const Eigen::VectorXd g = ctl::frequency_grid(tf_model({1}, {1, -0.9}, 0.05));
  EXPECT_DOUBLE_EQ(g(g.size() - 1), kPi / 0.05);
  for (Eigen::Index k = 1; k < g.size(); ++k) EXPECT_GT(g(k), g(k - 1));
}

TEST(FrequencyGrid, RejectsTooFewPoints) {
  try {
    ctl::frequency_grid(tf_model({1}, {1, 1}), 1);
    FAIL();
  } catch (const ctl::InputError& e) {
    EXPECT_STREQ(e.what(), "frequency grid: points_per_decade must be at least 2");
  }
}

TEST(HessenbergSolver, MatchesDenseSolveOnRandomSystems) {
  std::srand(7);
  for (int n : {1, 2, 5, 40}) {
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
    const Eigen::MatrixXd h = ctl::hessenberg(a).h;
    const ctl::ShiftedHessenbergSolver solver(h);
    const Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Random(n, 3);
    for (Complex s : {Complex(0, 0.3), Complex(1.5, -2.0), Complex(-0.2, 10.0)}) {
      Eigen::MatrixXcd x = rhs;
      ASSERT_TRUE(solver.solve(s, x));
      const Eigen::MatrixXcd m = s * Eigen::MatrixXcd::Identity(n, n) - h.cast<Complex>();
      EXPECT_LT((m * x - rhs).norm(), 1e-12 * (m.norm() * x.norm() + rhs.norm()));
    }
  }
}

TEST(HessenbergSolver, ReportsExactlySingularShift) {
  Eigen::MatrixXd h(2, 2);
  h << 1, 2, 0, 3;
  const ctl::ShiftedHessenbergSolver solver(h);
  Eigen::MatrixXcd x = Eigen::MatrixXcd::Ones(2, 1);
  EXPECT_FALSE(solver.solve(3.0, x));
}

TEST(Freqresp, LargeModelMatchesDenseEvaluation) {
  // 300 states, badly scaled (balancing matters): compare with C (sI - A)⁻¹ B by dense LU.
  const int n = 300;
  std::srand(3);
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  a.diagonal().array() -= 12.0;
  Eigen::VectorXd scale = Eigen::VectorXd::LinSpaced(n, -3, 3).array().exp();
  a = scale.asDiagonal() * a * scale.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 2), c = Eigen::MatrixXd::Random(1, n);
  const ctl::StateSpace g(a, b, c, Eigen::MatrixXd::Zero(1, 2));
  const ctl::FrequencyEvaluator eval(g);
  for (double wk : {0.0, 0.5, 7.0, 300.0}) {
    const Eigen::MatrixXcd m = Complex(0, wk) * Eigen::MatrixXcd::Identity(n, n) - a.cast<Complex>();
    const Eigen::MatrixXcd expected = c.cast<Complex>() * ctl::LuFactorization<Complex>(m).solve(b.cast<Complex>());
    EXPECT_LT((eval.at_frequency(wk) - expected).norm(), 1e-10 * expected.norm());
  }
}

TEST(Decibel, Conversions) {
  EXPECT_DOUBLE_EQ(ctl::mag2db(10.0), 20.0);
  EXPECT_DOUBLE_EQ(ctl::mag2db(1.0), 0.0);
  EXPECT_TRUE(std::isinf(ctl::mag2db(0.0)) && ctl::mag2db(0.0) < 0);
  EXPECT_TRUE(std::isnan(ctl::mag2db(-1.0)));
  EXPECT_NEAR(ctl::db2mag(-3.0), 0.70794578438413791, 1e-15);
  EXPECT_NEAR(ctl::db2mag(ctl::mag2db(0.123)), 0.123, 1e-15);
  Eigen::MatrixXd m(1, 2);
  m << 100, 0.01;
  EXPECT_TRUE(ctl::mag2db(m).isApprox(Eigen::RowVector2d(40, -40)));
}

}  // namespace
