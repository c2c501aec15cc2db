// Structural cases of the state-space analysis functions: invariant zeros in degenerate models,
// the staircase form's defining properties, isstable and isproper. Expected values are analytic
// or Octave's (quoted where used: zero of ss(A, 0, 0, 0) is eig(A); of a G ≡ 0 model, none).
#include <ctl/analysis/controllability.hpp>
#include <ctl/analysis/dcgain.hpp>
#include <ctl/analysis/evalfr.hpp>
#include <ctl/analysis/isproper.hpp>
#include <ctl/analysis/isstable.hpp>
#include <ctl/analysis/pole.hpp>
#include <ctl/analysis/staircase.hpp>
#include <ctl/analysis/zero.hpp>
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <ctl/core/polynomial.hpp>
#include <gtest/gtest.h>

#include "analysis/match.hpp"
#include "analysis/test_models.hpp"

namespace ctl {
namespace {

using test::complex_vector;
using test::mat;
using test::SameSet;

TEST(ZeroStructure, StaticGainHasNoZerosAndItsValueAsGain) {
  const ZeroResult r = zero_and_gain(StateSpace::gain(mat({{3}})));
  EXPECT_EQ(r.zeros.size(), 0);
  EXPECT_EQ(r.gain, 3.0);
}

TEST(ZeroStructure, IdenticallyZeroTransferFunctionHasNoZerosAndGainZero) {
  // Octave: [z, k] = zero(ss([-1 0; 0 -2], [1; 0], [0 1], 0)) gives z = [], k = 0.
  const StateSpace sys(mat({{-1, 0}, {0, -2}}), mat({{1}, {0}}), mat({{0, 1}}), mat({{0}}));
  const ZeroResult r = zero_and_gain(sys);
  EXPECT_EQ(r.zeros.size(), 0);
  EXPECT_EQ(r.gain, 0.0);
}

TEST(ZeroStructure, NoInputsNoOutputsGivesTheEigenvaluesAsOctave) {
  // Octave: zero(ss([-1 0; 0 -2], zeros(2, 1), zeros(1, 2), 0)) gives -2 and -1.
  const StateSpace sys(mat({{-1, 0}, {0, -2}}), Eigen::MatrixXd::Zero(2, 1), Eigen::MatrixXd::Zero(1, 2), mat({{0}}));
  EXPECT_TRUE(SameSet(zero(sys), complex_vector({-1.0, -2.0}), 1e-14));
}

TEST(ZeroStructure, DecouplingZerosCancelUncontrollableModes) {
  // x2 is uncontrollable (mode -3): the invariant zeros are the transmission zero of
  // y = x1 + x2 ... = 1/(s + 1) plus the decoupling zero -3; G = (s + 3)/((s + 1)(s + 3)), k = 1.
  const StateSpace sys(mat({{-1, 0}, {0, -3}}), mat({{1}, {0}}), mat({{1, 1}}), mat({{0}}));
  const ZeroResult r = zero_and_gain(sys);
  EXPECT_TRUE(SameSet(r.zeros, complex_vector({-3.0}), 1e-12));
  EXPECT_NEAR(r.gain, 1.0, 1e-12);
}

TEST(ZeroStructure, InvertibleDGivesEigenvaluesOfTheInverseSystem) {
  // SISO with D = 2: zeros are eig(A - B C / D), computed here by hand for A = [-1 1; 0 -2],
  // B = [0; 1], C = [1 0]: A - B C/2 = [-1 1; -0.5 -2], eigenvalues -1.5 ± 0.5i.
  const StateSpace sys(mat({{-1, 1}, {0, -2}}), mat({{0}, {1}}), mat({{1, 0}}), mat({{2}}));
  const ZeroResult r = zero_and_gain(sys);
  EXPECT_TRUE(SameSet(r.zeros, complex_vector({{-1.5, 0.5}, {-1.5, -0.5}}), 1e-12));
  EXPECT_NEAR(r.gain, 2.0, 1e-12);
}

TEST(ZeroStructure, HighRelativeDegreeLeavesNoSpuriousZeros) {
  // Chain of 6 integrators with poles at -1: 1/(s + 1)^6 has no finite zeros; k = 1.
  const Eigen::Index n = 6;
  Eigen::MatrixXd a = -Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) a(i + 1, i) = 1.0;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 1), c = Eigen::MatrixXd::Zero(1, n);
  b(0, 0) = 1.0;
  c(0, n - 1) = 1.0;
  const ZeroResult r = zero_and_gain(StateSpace(a, b, c, mat({{0}})));
  EXPECT_EQ(r.zeros.size(), 0);
  EXPECT_NEAR(r.gain, 1.0, 1e-10);
}

TEST(ZeroStructure, DiscreteSisoZeroAndGain) {
  // x[k+1] = 0.5 x[k] + u, y = x + u: G = (z - 0.5 + 1)/(z - 0.5) = (z + 0.5)/(z - 0.5).
  const StateSpace sys(mat({{0.5}}), mat({{1}}), mat({{1}}), mat({{1}}), 0.1);
  const ZeroResult r = zero_and_gain(sys);
  EXPECT_TRUE(SameSet(r.zeros, complex_vector({-0.5}), 1e-14));
  EXPECT_NEAR(r.gain, 1.0, 1e-14);
}

TEST(ZeroStructure, GainNeedsSiso) {
  const StateSpace sys(mat({{-1}}), mat({{1, 0}}), mat({{1}, {1}, {0}}), Eigen::MatrixXd::Zero(3, 2));
  CTL_EXPECT_ERROR(zero_and_gain(sys), InputError, "zero: the gain is defined for SISO models only; this one is 3x2");
}

TEST(Staircase, FormIsAnOrthogonalSimilarityWithZeroBlocks) {
  // 4 states, 2 inputs, one uncontrollable mode hidden by a rotation.
  const Eigen::MatrixXd rotation = ctl::HouseholderQr(mat({{1, 2, 0, 1}, {0, 1, 3, 0}, {1, 0, 1, 2}, {2, 1, 0, 1}})).q();
  const Eigen::MatrixXd a0 = mat({{-1, 1, 0, 0}, {0, -2, 1, 0}, {0, 0, -3, 0}, {0, 0, 0, -4}});
  const Eigen::MatrixXd b0 = mat({{0, 1}, {0, 0}, {1, 0}, {0, 0}});
  const Eigen::MatrixXd a = rotation * a0 * rotation.transpose(), b = rotation * b0;
  const Eigen::MatrixXd c = mat({{1, 1, 1, 1}});
  const StaircaseForm f = controllability_staircase(a, b, c);
  ASSERT_EQ(f.controllable_states, 3);
  EXPECT_TRUE((f.q.transpose() * f.q).isApprox(Eigen::MatrixXd::Identity(4, 4), 1e-14));
  EXPECT_TRUE((f.q.transpose() * a * f.q).isApprox(f.a, 1e-13));
  EXPECT_TRUE((f.q.transpose() * b).isApprox(f.b, 1e-13));
  EXPECT_TRUE((c * f.q).isApprox(f.c, 1e-13));
  EXPECT_EQ(f.b.bottomRows(1).norm(), 0.0);
  EXPECT_EQ(f.a.bottomLeftCorner(1, 3).norm(), 0.0);
  EXPECT_NEAR(f.a(3, 3), -4.0, 1e-13);  // the uncontrollable mode
  Eigen::Index total = 0;
  for (Eigen::Index size : f.block_sizes) total += size;
  EXPECT_EQ(total, 3);
  EXPECT_EQ(f.block_sizes.front(), 2);  // rank of B
}

TEST(Staircase, RejectsMismatchedC) {
  CTL_EXPECT_ERROR(controllability_staircase(Eigen::MatrixXd::Ones(2, 2), Eigen::MatrixXd::Ones(2, 1),
                                             Eigen::MatrixXd::Ones(1, 3)),
                   InputError, "ctrbf: C must have 2 columns like A, not 1x3");
  CTL_EXPECT_ERROR(controllability_staircase(Eigen::MatrixXd::Ones(2, 3), Eigen::MatrixXd::Ones(2, 1),
                                             Eigen::MatrixXd::Ones(1, 2)),
                   InputError, "ctrbf: A must be square, not 2x3");
}

TEST(Isstable, ContinuousStrictlyInTheLeftHalfPlane) {
  EXPECT_TRUE(isstable(test::homework_plant()));
  const StateSpace oscillator(mat({{0, 1}, {-4, 0}}), mat({{0}, {1}}), mat({{1, 0}}), mat({{0}}));
  EXPECT_FALSE(isstable(oscillator));
  // Seed homework 4, 3(c): A(s) = [-5 + s, -1; 3, -1] stays stable only for s < 6.
  EXPECT_TRUE(isstable(StateSpace(mat({{-5 + 5.9, -1}, {3, -1}}), mat({{1}, {0}}), mat({{1, 0}}), mat({{0}}))));
  EXPECT_FALSE(isstable(StateSpace(mat({{-5 + 6.1, -1}, {3, -1}}), mat({{1}, {0}}), mat({{1, 0}}), mat({{0}}))));
}

TEST(Isstable, DiscreteInsideTheUnitCircle) {
  EXPECT_TRUE(isstable(StateSpace(mat({{0.5, 0.6}, {-0.6, 0.5}}), mat({{1}, {0}}), mat({{1, 0}}), mat({{0}}), 0.1)));
  EXPECT_FALSE(isstable(StateSpace(mat({{0.7, 0.8}, {-0.8, 0.7}}), mat({{1}, {0}}), mat({{1, 0}}), mat({{0}}), 0.1)));
  EXPECT_FALSE(isstable(StateSpace(mat({{-1.2}}), mat({{1}}), mat({{1}}), mat({{0}}), kUnspecifiedSampleTime)));
}

TEST(Isstable, DelaysDoNotChangeTheAnswerAndStaticGainsAreStable) {
  StateSpace sys = test::homework_plant();
  sys.set_output_delay(Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_TRUE(isstable(sys));
  EXPECT_TRUE(isstable(StateSpace::gain(mat({{5}}))));
}

TEST(Isproper, StateSpaceIsAlwaysProper) {
  EXPECT_TRUE(isproper(test::homework_plant()));
  EXPECT_TRUE(isproper(StateSpace::gain(mat({{1, 2}}))));
}

}  // namespace
}  // namespace ctl

namespace ctl {
namespace {

// Unity negative feedback around e^{-0.4 s}/(s + 1), kept exact as an internal delay:
//   x' = -x + w,  y = x,  z = r - x,  w(t) = z(t - 0.4);  T(s) = e^{-0.4 s}/(s + 1 + e^{-0.4 s}).
StateSpace delayed_loop(double ts = kContinuous, double tau = 0.4) {
  StateSpace sys(test::mat({{ts == kContinuous ? -1.0 : 0.5}}), test::mat({{0}}), test::mat({{1}}), test::mat({{0}}),
                 ts);
  InternalDelay delay;
  delay.b2 = test::mat({{1}});
  delay.c2 = test::mat({{-1}});
  delay.d12 = test::mat({{0}});
  delay.d21 = test::mat({{1}});
  delay.d22 = test::mat({{0}});
  delay.tau = Eigen::VectorXd::Constant(1, tau);
  sys.set_internal_delay(delay);
  return sys;
}

TEST(InternalDelays, PolesAndZerosWithTheDelaysSetToZeroAsMatlab) {
  // τ = 0 closes the loop to 1/(s + 2).
  EXPECT_TRUE(SameSet(pole(delayed_loop()), complex_vector({-2.0}), 1e-14));
  EXPECT_EQ(zero(delayed_loop()).size(), 0);
  EXPECT_TRUE(isstable(delayed_loop()));
}

TEST(InternalDelays, DcgainIsTheExactSteadyState) {
  EXPECT_NEAR(dcgain(delayed_loop())(0, 0), 0.5, 1e-15);
}

TEST(InternalDelays, EvalfrKeepsTheDelayExact) {
  const std::complex<double> s(0.3, 1.7);
  const std::complex<double> delay = std::exp(-0.4 * s);
  EXPECT_LT(std::abs(evalfr(delayed_loop(), s)(0, 0) - delay / (s + 1.0 + delay)), 1e-13);
}

TEST(InternalDelays, DiscreteDelaysAreAbsorbedAsPolesAtTheOrigin) {
  // x[k+1] = 0.5 x[k] + w[k], w[k] = z[k - 2] = r[k - 2] - x[k - 2]: characteristic polynomial
  // z²(z - 0.5) + 1 = z³ - 0.5 z² + 1, three poles.
  const Eigen::VectorXcd expected = roots(Eigen::Vector4d(1.0, -0.5, 0.0, 1.0));
  EXPECT_TRUE(SameSet(pole(delayed_loop(0.1, 2.0)), expected, 1e-12));
  EXPECT_FALSE(isstable(delayed_loop(0.1, 2.0)));
}

}  // namespace
}  // namespace ctl

namespace ctl {
namespace {

// A 4-state, 2-input, 1-output model: mode -3 uncontrollable, mode -4 unobservable, hidden by an
// orthogonal change of basis.
struct HiddenModes {
  Eigen::MatrixXd a, b, c;
};
HiddenModes hidden_modes() {
  const Eigen::MatrixXd rotation =
      ctl::HouseholderQr(test::mat({{1, 2, 0, 1}, {0, 1, 3, 0}, {1, 0, 1, 2}, {2, 1, 0, 1}})).q();
  const Eigen::MatrixXd a0 = test::mat({{-1, 0, 0, 0}, {0, -2, 0, 0}, {0, 0, -3, 0}, {0, 0, 0, -4}});
  const Eigen::MatrixXd b0 = test::mat({{1, 0}, {0, 1}, {0, 0}, {1, 1}});
  const Eigen::MatrixXd c0 = test::mat({{1, 1, 1, 0}});
  return {rotation * a0 * rotation.transpose(), rotation * b0, c0 * rotation.transpose()};
}

TEST(Ctrbf, MatlabLayoutUncontrollablePartFirst) {
  const HiddenModes m = hidden_modes();
  const StaircaseDecomposition f = ctrbf(m.a, m.b, m.c);
  EXPECT_EQ(f.k.sum(), 3);
  EXPECT_EQ(f.k.size(), 4);
  EXPECT_TRUE((f.t * f.t.transpose()).isApprox(Eigen::MatrixXd::Identity(4, 4), 1e-14));
  EXPECT_TRUE((f.t * m.a * f.t.transpose()).isApprox(f.a, 1e-13));
  EXPECT_TRUE((f.t * m.b).isApprox(f.b, 1e-13));
  EXPECT_TRUE((m.c * f.t.transpose()).isApprox(f.c, 1e-13));
  EXPECT_EQ(f.a.topRightCorner(1, 3).norm(), 0.0);
  EXPECT_EQ(f.b.topRows(1).norm(), 0.0);
  EXPECT_NEAR(f.a(0, 0), -3.0, 1e-13);
}

TEST(Obsvf, MatlabLayoutUnobservablePartFirst) {
  const HiddenModes m = hidden_modes();
  const StaircaseDecomposition f = obsvf(m.a, m.b, m.c);
  EXPECT_EQ(f.k.sum(), 3);
  EXPECT_TRUE((f.t * m.a * f.t.transpose()).isApprox(f.a, 1e-13));
  EXPECT_TRUE((f.t * m.b).isApprox(f.b, 1e-13));
  EXPECT_TRUE((m.c * f.t.transpose()).isApprox(f.c, 1e-13));
  EXPECT_EQ(f.a.bottomLeftCorner(3, 1).norm(), 0.0);
  EXPECT_EQ(f.c.leftCols(1).norm(), 0.0);
  EXPECT_NEAR(f.a(0, 0), -4.0, 1e-13);
}

TEST(Obsvf, RejectsMismatchedSizes) {
  CTL_EXPECT_ERROR(obsvf(Eigen::MatrixXd::Ones(2, 2), Eigen::MatrixXd::Ones(2, 1), Eigen::MatrixXd::Ones(1, 3)),
                   InputError, "obsvf: C must have 2 columns like A, not 1x3");
  CTL_EXPECT_ERROR(obsvf(Eigen::MatrixXd::Ones(2, 2), Eigen::MatrixXd::Ones(3, 1), Eigen::MatrixXd::Ones(1, 2)),
                   InputError, "obsvf: B must have 2 rows like A, not 3x1");
}

}  // namespace
}  // namespace ctl
