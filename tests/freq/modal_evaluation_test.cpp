// The modal (block-diagonal) way of FrequencyEvaluator against the Hessenberg way and against a
// direct evaluation C (sI - A)⁻¹ B + D by complex LU at every point, on models of the kinds that
// stress it: lightly damped modes, dense random MIMO models, discrete ones, Jordan chains, nearly
// repeated poles, badly scaled A, poles on the axis, delays.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <ctl/core/dense.hpp>
#include <ctl/freq/frequency_evaluator.hpp>
#include <ctl/freq/freqresp.hpp>
#include <vector>

namespace {

using Complex = std::complex<double>;
using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Method = ctl::FrequencyEvaluator::Method;

// D + C (sI - A)⁻¹ B (or zI - A), dense complex LU, no balancing or reduction: independent of both ways.
MatrixXcd direct(const ctl::StateSpace& g, Complex s) {
  const Index n = g.states();
  const MatrixXcd m = s * MatrixXcd::Identity(n, n) - g.a().cast<Complex>();
  return g.d().cast<Complex>() + g.c().cast<Complex>() * ctl::LuFactorization<Complex>(m).solve(g.b().cast<Complex>());
}

Complex point(const ctl::StateSpace& g, double w) {
  return g.is_discrete() ? std::polar(1.0, w * g.ts()) : Complex(0.0, w);
}

std::vector<double> log_grid(double from, double to, int count) {
  std::vector<double> w;
  for (int k = 0; k < count; ++k) w.push_back(from * std::pow(to / from, k / (count - 1.0)));
  return w;
}

double relative(const MatrixXcd& actual, const MatrixXcd& expected) {
  return (actual - expected).norm() / expected.norm();
}

// The largest relative difference over the grid of the modal way from the Hessenberg way and from
// the direct evaluation.
struct Differences {
  double from_hessenberg = 0.0, from_direct = 0.0;
};
Differences compare(const ctl::StateSpace& g, const std::vector<double>& w) {
  const ctl::FrequencyEvaluator modal(g, Method::modal), hessenberg(g, Method::hessenberg);
  EXPECT_EQ(modal.method(), Method::modal);
  EXPECT_EQ(hessenberg.method(), Method::hessenberg);
  Differences d;
  for (double wk : w) {
    const MatrixXcd m = modal.at_frequency(wk);
    d.from_hessenberg = std::max(d.from_hessenberg, relative(m, hessenberg.at_frequency(wk)));
    d.from_direct = std::max(d.from_direct, relative(m, direct(g, point(g, wk))));
  }
  return d;
}

Index largest_block(const ctl::FrequencyEvaluator& e) {
  Index largest = 0;
  for (Index size : e.block_sizes()) largest = std::max(largest, size);
  return largest;
}

// The model of bench/freq.cpp: lightly damped modes (ζ = 0.05, ω from 0.1 to 10) mixed by an
// orthogonal similarity.
ctl::StateSpace bench_model(int n) {
  MatrixXd blocks = MatrixXd::Zero(n, n);
  for (int k = 0; k < n / 2; ++k) {
    const double w = std::pow(10.0, -1.0 + 2.0 * k / std::max(1, n / 2 - 1)), zeta = 0.05;
    blocks(2 * k, 2 * k + 1) = 1.0;
    blocks(2 * k + 1, 2 * k) = -w * w;
    blocks(2 * k + 1, 2 * k + 1) = -2.0 * zeta * w;
  }
  MatrixXd m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = std::sin((i + 1.0) * (j + 1.0) + 1.0);
  const MatrixXd q = ctl::HouseholderQr(m).q();
  MatrixXd b = MatrixXd::Ones(n, 1), c(1, n);
  for (int j = 0; j < n; ++j) c(0, j) = std::cos(j + 1.0);
  return ctl::StateSpace(q * blocks * q.transpose(), q * b, c * q.transpose(), MatrixXd::Zero(1, 1));
}

TEST(ModalEvaluation, BenchModelSplitsIntoItsModes) {
  const ctl::StateSpace g = bench_model(120);
  const ctl::FrequencyEvaluator automatic(g);
  EXPECT_EQ(automatic.method(), Method::modal);
  EXPECT_EQ(automatic.block_sizes(), std::vector<Index>(60, 2));
  // Sixty resonances with 5 % damping: the response itself is sensitive to about 1e-11 (the
  // Hessenberg way and the direct LU differ from each other by as much), no more with the modal way.
  const Differences d = compare(g, log_grid(1e-2, 1e3, 90));
  EXPECT_LT(d.from_hessenberg, 3e-11);
  EXPECT_LT(d.from_direct, 3e-11);
}

TEST(ModalEvaluation, DenseRandomMimoModels) {
  std::srand(21);
  for (Index n : {16, 40, 90}) {
    MatrixXd a = MatrixXd::Random(n, n);
    a.diagonal().array() -= std::sqrt(static_cast<double>(n));
    const ctl::StateSpace g(a, MatrixXd::Random(n, 3), MatrixXd::Random(2, n), MatrixXd::Random(2, 3));
    SCOPED_TRACE(n);
    const Differences d = compare(g, log_grid(1e-3, 1e3, 60));
    EXPECT_LT(d.from_hessenberg, 1e-13);
    EXPECT_LT(d.from_direct, 1e-13);
    EXPECT_LE(largest_block(ctl::FrequencyEvaluator(g, Method::modal)), 2);
  }
}

TEST(ModalEvaluation, DiscreteModel) {
  std::srand(22);
  const Index n = 40;
  const MatrixXd a = 0.2 * MatrixXd::Random(n, n);
  const ctl::StateSpace g(a, MatrixXd::Random(n, 2), MatrixXd::Random(3, n), MatrixXd::Random(3, 2), 0.1);
  const Differences d = compare(g, log_grid(1e-3, 31.4, 120));
  EXPECT_LT(d.from_hessenberg, 2e-13);
  EXPECT_LT(d.from_direct, 2e-13);
  // Also on the automatic grid of bode, through the public API.
  const ctl::BodeResponse r = ctl::bode(g);
  for (Index k = 0; k < r.w.size(); k += 7) {
    const MatrixXcd h = direct(g, point(g, r.w(k)));
    EXPECT_LT((r.magnitude[static_cast<std::size_t>(k)] - h.cwiseAbs()).norm(), 1e-12 * h.norm());
  }
}

// A Jordan chain cannot be split: one block of order 20, solved as a triangular system, exact
// against 1/(s + 1)^20 (no cancellation in this realization, so the comparison is sharp).
TEST(ModalEvaluation, JordanChainAgainstAnalytic) {
  const Index n = 20;
  MatrixXd a = -MatrixXd::Identity(n, n);
  for (Index i = 0; i + 1 < n; ++i) a(i, i + 1) = 1.0;
  MatrixXd b = MatrixXd::Zero(n, 1), c = MatrixXd::Zero(1, n);
  b(n - 1, 0) = 1.0;
  c(0, 0) = 1.0;
  const ctl::StateSpace g(a, b, c, MatrixXd::Zero(1, 1));
  const ctl::FrequencyEvaluator modal(g, Method::modal);
  EXPECT_EQ(modal.block_sizes(), std::vector<Index>{n});
  for (double w : log_grid(1e-3, 1e3, 60)) {
    const Complex expected = std::pow(Complex(1.0, w), -static_cast<int>(n));
    EXPECT_LT(std::abs(modal.siso_at_frequency(w) - expected), 1e-12 * std::abs(expected)) << w;
  }
}

// The same chain hidden by a rotation (its computed eigenvalues spread by eps^(1/6)): still one
// block, in agreement with both references where the response is not lost to cancellation (above
// ω ~ 10 every method loses digits to C x summing terms of size 1/ω to 1/ω⁶).
TEST(ModalEvaluation, RotatedJordanChain) {
  std::srand(23);
  const Index n = 6;
  MatrixXd j = -MatrixXd::Identity(n, n);
  for (Index i = 0; i + 1 < n; ++i) j(i, i + 1) = 1.0;
  const MatrixXd q = ctl::HouseholderQr(MatrixXd::Random(n, n)).q();
  const ctl::StateSpace g(q * j * q.transpose(), q * MatrixXd::Random(n, 1), MatrixXd::Random(1, n) * q.transpose(),
                          MatrixXd::Zero(1, 1));
  EXPECT_EQ(ctl::FrequencyEvaluator(g, Method::modal).block_sizes(), std::vector<Index>{n});
  const Differences d = compare(g, log_grid(1e-3, 10.0, 60));
  EXPECT_LT(d.from_hessenberg, 1e-12);
  EXPECT_LT(d.from_direct, 1e-12);
}

// Two clusters of nearly repeated, strongly coupled poles (-1 - 1e-7 k and -3 - 1e-7 k) under a
// non-orthogonal similarity: each cluster one block, the two apart.
TEST(ModalEvaluation, NearlyRepeatedPoles) {
  std::srand(24);
  const Index n = 24;
  MatrixXd a = MatrixXd::Zero(n, n);
  for (Index i = 0; i < n; ++i) a(i, i) = -1.0 - 1e-7 * static_cast<double>(i) - (i >= 12 ? 2.0 : 0.0);
  for (Index i = 0; i + 1 < n; ++i) a(i, i + 1) = 0.5;
  const MatrixXd v = MatrixXd::Random(n, n) + 3.0 * MatrixXd::Identity(n, n);
  const ctl::StateSpace g(v * a * ctl::LuFactorization<double>(v).inverse(), MatrixXd::Random(n, 2),
                          MatrixXd::Random(2, n), MatrixXd::Zero(2, 2));
  EXPECT_EQ(ctl::FrequencyEvaluator(g, Method::modal).block_sizes(), (std::vector<Index>{12, 12}));
  const Differences d = compare(g, log_grid(1e-3, 1e3, 120));
  EXPECT_LT(d.from_hessenberg, 3e-13);
  EXPECT_LT(d.from_direct, 3e-13);
}

// 300 states, A scaled over six decades (balancing matters), dense: blocks of order 1 and 2.
TEST(ModalEvaluation, LargeBadlyScaledModel) {
  const int n = 300;
  std::srand(3);
  MatrixXd a = MatrixXd::Random(n, n);
  a.diagonal().array() -= 12.0;
  const Eigen::VectorXd scale = Eigen::VectorXd::LinSpaced(n, -3, 3).array().exp();
  a = scale.asDiagonal() * a * scale.cwiseInverse().asDiagonal();
  const ctl::StateSpace g(a, MatrixXd::Random(n, 2), MatrixXd::Random(1, n), MatrixXd::Zero(1, 2));
  const ctl::FrequencyEvaluator automatic(g);
  EXPECT_EQ(automatic.method(), Method::modal);
  EXPECT_LE(largest_block(automatic), 2);
  const Differences d = compare(g, {0.0, 7.0, 300.0, 1e4});
  EXPECT_LT(d.from_hessenberg, 2e-12);
  EXPECT_LT(d.from_direct, 2e-12);
}

// Poles exactly on the axis (an integrator, an undamped pair ±2j) coupled to a random stable part:
// Inf there in both ways, as MATLAB's evalfr; finite and in agreement next to them.
TEST(ModalEvaluation, PolesOnTheAxisGiveInf) {
  std::srand(25);
  const Index n = 20;
  MatrixXd a = MatrixXd::Random(n, n);
  a.diagonal().array() -= 5.0;
  a.bottomLeftCorner(n - 3, 3).setZero();
  a.topLeftCorner(3, 3) << 0, 0, 0, 0, 0, 2, 0, -2, 0;
  const ctl::StateSpace g(a, MatrixXd::Random(n, 2), MatrixXd::Random(2, n), MatrixXd::Zero(2, 2));
  for (Method method : {Method::modal, Method::hessenberg}) {
    const ctl::FrequencyEvaluator e(g, method);
    EXPECT_TRUE(std::isinf(e.at_frequency(0.0)(0, 0).real()));
    EXPECT_TRUE(std::isinf(e.at_frequency(2.0)(1, 1).real()));
    EXPECT_TRUE(e.at_frequency(2.001).allFinite());
  }
  const Differences d = compare(g, {1e-3, 0.5, 1.999, 2.001, 10.0});
  EXPECT_LT(d.from_hessenberg, 1e-12);
  EXPECT_LT(d.from_direct, 1e-12);
  // Discrete: a pole at z = 1 gives Inf at ω = 0.
  MatrixXd ad = 0.3 * MatrixXd::Random(n, n);
  ad.bottomLeftCorner(n - 1, 1).setZero();
  ad(0, 0) = 1.0;
  const ctl::StateSpace gd(ad, MatrixXd::Random(n, 1), MatrixXd::Random(1, n), MatrixXd::Zero(1, 1), 0.5);
  EXPECT_TRUE(std::isinf(ctl::FrequencyEvaluator(gd, Method::modal).siso_at_frequency(0.0).real()));
  EXPECT_TRUE(std::isfinite(ctl::FrequencyEvaluator(gd, Method::modal).siso_at_frequency(0.1).real()));
}

// Input, output and internal delays are applied around the delay-free part the same way for both.
TEST(ModalEvaluation, DelaysAroundTheModalPart) {
  std::srand(26);
  const Index n = 18;
  MatrixXd a = MatrixXd::Random(n, n);
  a.diagonal().array() -= 4.0;
  ctl::StateSpace g(a, MatrixXd::Random(n, 2), MatrixXd::Random(2, n), MatrixXd::Random(2, 2));
  g.set_input_delay(Eigen::Vector2d(0.3, 0.0));
  g.set_output_delay(Eigen::Vector2d(0.0, 0.1));
  ctl::InternalDelay internal{MatrixXd::Random(n, 1), MatrixXd::Random(1, n), MatrixXd::Random(2, 1),
                              MatrixXd::Random(1, 2), MatrixXd::Constant(1, 1, 0.2), Eigen::VectorXd::Constant(1, 0.7)};
  g.set_internal_delay(internal);
  const ctl::FrequencyEvaluator modal(g, Method::modal), hessenberg(g, Method::hessenberg);
  for (double w : log_grid(1e-2, 1e2, 50)) {
    const Complex s(0.0, w);
    // The LFT written out: P11 + P12 Δ (I - P22 Δ)⁻¹ P21 with P from direct evaluations.
    const ctl::StateSpace p(a, (MatrixXd(n, 3) << g.b(), internal.b2).finished(),
                            (MatrixXd(3, n) << g.c(), internal.c2).finished(),
                            (MatrixXd(3, 3) << g.d(), internal.d12, internal.d21, internal.d22).finished());
    const MatrixXcd full = direct(p, s);
    const Complex delta = std::exp(-s * 0.7);
    MatrixXcd h = full.topLeftCorner(2, 2) +
                  full.topRightCorner(2, 1) * (delta / (1.0 - full(2, 2) * delta)) * full.bottomLeftCorner(1, 2);
    h.col(0) *= std::exp(-s * 0.3);
    h.row(1) *= std::exp(-s * 0.1);
    EXPECT_LT(relative(modal.at_frequency(w), h), 1e-12) << w;
    EXPECT_LT(relative(modal.at_frequency(w), hessenberg.at_frequency(w)), 1e-12) << w;
  }
}

TEST(ModalEvaluation, AutomaticChoice) {
  std::srand(27);
  for (Index n : {0, 1, 15, 16, 17}) {
    MatrixXd a = MatrixXd::Random(n, n);
    a.diagonal().array() -= 3.0;
    const ctl::StateSpace g(a, MatrixXd::Random(n, 1), MatrixXd::Random(1, n), MatrixXd::Ones(1, 1));
    const ctl::FrequencyEvaluator e(g);
    SCOPED_TRACE(n);
    EXPECT_EQ(e.method(), n >= 16 ? Method::modal : Method::hessenberg);
    EXPECT_EQ(e.block_sizes().empty(), n < 16);
    if (n > 0) {
      EXPECT_LT(relative(e.at_frequency(0.7), direct(g, Complex(0.0, 0.7))), 1e-13);
    }
  }
  // A model without states asked for the modal way has nothing to diagonalize.
  const ctl::StateSpace gain = ctl::StateSpace::gain(MatrixXd::Constant(1, 1, 2.0));
  const ctl::FrequencyEvaluator e(gain, Method::modal);
  EXPECT_EQ(e.at_frequency(1.0)(0, 0), Complex(2.0, 0.0));
}

}  // namespace
