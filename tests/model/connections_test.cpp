// Connections of state-space models, against Octave's control package (tests/reference/model/
// connections.m) and, for delays (which Octave does not model), against the analytic algebra of the
// blocks' frequency responses.
#include <ctl/model/arithmetic.hpp>
#include <ctl/core/eigenvalues.hpp>
#include <ctl/model/connections.hpp>

#include <algorithm>

#include "model/connection_helpers.hpp"

namespace ctl {
namespace {

using test::Complex;
using test::expect_error;
using test::expect_response;
using test::mat;
using test::vec;

const test::Reference& ref() {
  static const test::Reference reference("model/connections.txt");
  return reference;
}

StateSpace g1() { return StateSpace(mat({{-1, 2}, {0, -3}}), mat({{1, 0}, {0, 1}}), mat({{1, 1}, {0, 2}}), mat({{0.5, 0}, {0, 0}})); }
StateSpace g2() { return StateSpace(mat({{-2}}), mat({{1, 1}}), mat({{1}, {-1}}), mat({{0, 0}, {0, 0}})); }
StateSpace k1() { return StateSpace(mat({{-4}}), mat({{1}}), mat({{2}}), mat({{0.5}})); }
StateSpace plant() { return StateSpace(mat({{0, 1}, {-2, -3}}), mat({{0}, {1}}), mat({{3, 1}}), mat({{0}})); }
StateSpace lag() { return StateSpace(mat({{-1}}), mat({{1}}), mat({{1}}), mat({{0}})); }  // 1/(s+1)

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& a) {
  Eigen::VectorXcd e = ctl::eigenvalues(a);
  std::sort(e.data(), e.data() + e.size(), [](Complex x, Complex y) {
    return x.real() < y.real() || (x.real() == y.real() && x.imag() < y.imag());
  });
  return e;
}

TEST(Connections, SeriesMimoMatchesOctave) { expect_response(series(g1(), g2()), ref(), "series_G1_G2", "s_points"); }

TEST(Connections, SeriesStateOrderIsMatlabs) {
  // series(sys1, sys2) = sys2 * sys1 keeps sys2's states first, as MATLAB and Octave.
  const StateSpace s = series(lag(), StateSpace(mat({{-2}}), mat({{3}}), mat({{1}}), mat({{0}})));
  EXPECT_EQ(s.a(), mat({{-2, 3}, {0, -1}}));
}

TEST(Connections, SeriesOnSelectedChannelsMatchesOctave) {
  // Octave's series(G1, G2, [2 1], [1 2]) and series(G1, G2, 2, 1) (1-based there).
  expect_response(series(g1(), g2(), {1, 0}, {0, 1}), ref(), "series_G1_G2_sel", "s_points");
  expect_response(series(g1(), g2(), {1}, {0}), ref(), "series_G1_G2_one", "s_points");
  expect_error<InputError>([&] { series(g1(), g2(), {1, 0}, {0}); },
                           "series: outputs1 and inputs2 must have the same length (2 and 1)");
  expect_error<InputError>([&] { series(g1(), g2(), {2}, {0}); },
                           "series: outputs1 index 2 is out of range (sys1 has 2 outputs)");
  expect_error<InputError>([&] { series(g1(), g2(), {0}, {4}); },
                           "series: inputs2 index 4 is out of range (sys2 has 2 inputs)");
}

TEST(Connections, ParallelMimoMatchesOctave) {
  expect_response(parallel(g1(), g2()), ref(), "parallel_G1_G2", "s_points");
}

TEST(Connections, FeedbackMimoMatchesOctave) {
  expect_response(feedback(g1(), g2()), ref(), "feedback_G1_G2", "s_points");
  const Eigen::VectorXcd poles = sorted_eigenvalues(feedback(g1(), g2()).a());
  test::expect_matrix_near(poles, ref().complex("feedback_G1_G2_poles"), 1e-10, "poles");
}

TEST(Connections, PositiveFeedbackMatchesOctave) {
  expect_response(feedback(g1(), g2(), +1), ref(), "feedback_G1_G2_pos", "s_points");
}

TEST(Connections, FeedbackOnSelectedChannels) {
  // Octave's feedback(G1, K, 2, 1): K from output 1 to input 2 (1-based there, 0-based here).
  expect_response(feedback(g1(), k1(), {1}, {0}), ref(), "feedback_G1_K_2_1", "s_points");
}

TEST(Connections, AppendMatchesOctave) { expect_response(append(g1(), k1()), ref(), "append_G1_K", "s_points"); }

TEST(Connections, UnityFeedbackLoopMatchesOctave) {
  const StateSpace controller(mat({{-10}}), mat({{1}}), mat({{8}}), mat({{1}}));
  const StateSpace loop = feedback(series(controller, plant()), StateSpace::gain(mat({{1}})));
  expect_response(loop, ref(), "loop_PC", "s_points");
  test::expect_matrix_near(sorted_eigenvalues(loop.a()), ref().complex("loop_PC_poles"), 1e-10, "poles");
}

TEST(Connections, DiscreteMatchOctave) {
  const StateSpace d1(mat({{0.5, 0.1}, {0, 0.8}}), mat({{1}, {0.5}}), mat({{1, 0}}), mat({{0}}), 0.1);
  const StateSpace d2(mat({{0.2}}), mat({{1}}), mat({{-0.3}}), mat({{0.4}}), 0.1);
  const StateSpace loop = feedback(d1, d2);
  EXPECT_EQ(loop.ts(), 0.1);
  expect_response(loop, ref(), "d_feedback", "z_points");
  test::expect_matrix_near(sorted_eigenvalues(loop.a()), ref().complex("d_feedback_poles"), 1e-10, "poles");
  expect_response(series(d1, d2), ref(), "d_series", "z_points");
  expect_response(parallel(d1, d2), ref(), "d_parallel", "z_points");
}

TEST(Connections, StaticGainAdoptsSampleTime) {
  const StateSpace d(mat({{0.5}}), mat({{1}}), mat({{1}}), mat({{0}}), 0.2);
  EXPECT_EQ(feedback(d, StateSpace::gain(mat({{2}}))).ts(), 0.2);
  EXPECT_EQ(series(StateSpace::gain(mat({{2}})), d).ts(), 0.2);
}

TEST(Connections, MixedSampleTimesAreAnError) {
  const StateSpace a(mat({{0.5}}), mat({{1}}), mat({{1}}), mat({{0}}), 0.1);
  const StateSpace b(mat({{0.5}}), mat({{1}}), mat({{1}}), mat({{0}}), 0.2);
  expect_error<InputError>([&] { series(a, b); }, "series: models have different sample times (0.1 and 0.2)");
  expect_error<InputError>([&] { feedback(a, lag()); }, "feedback: models have different sample times (0.1 and 0)");
  expect_error<InputError>([&] { parallel(a, b); }, "parallel: models have different sample times (0.1 and 0.2)");
}

TEST(Connections, SingularAlgebraicLoopIsAnError) {
  const StateSpace g(mat({{1}}), mat({{1}}), mat({{1}}), mat({{-1}}));
  expect_error<NumericError>([&] { feedback(g, StateSpace::gain(mat({{1}}))); },
                             "feedback: algebraic loop is singular (I + D1*D2 is not invertible)");
  const StateSpace h(mat({{1}}), mat({{1}}), mat({{1}}), mat({{1}}));
  expect_error<NumericError>([&] { feedback(h, StateSpace::gain(mat({{1}})), +1); },
                             "feedback: algebraic loop is singular (I - D1*D2 is not invertible)");
}

TEST(Connections, SizeErrors) {
  expect_error<InputError>([&] { series(g1(), k1()); }, "series: sys1 has 2 outputs but sys2 has 1 inputs");
  expect_error<InputError>([&] { parallel(g1(), k1()); }, "parallel: models must have the same size (2x2 and 1x1)");
  expect_error<InputError>([&] { feedback(g1(), k1()); },
                           "feedback: sys2 must be 2x2 to close the loop around sys1 (2x2), not 1x1");
  expect_error<InputError>([&] { feedback(g1(), k1(), {2}, {0}); },
                           "feedback: feedin index 2 is out of range (sys1 has 2 inputs)");
  expect_error<InputError>([&] { feedback(g1(), k1(), {0}, {5}); },
                           "feedback: feedout index 5 is out of range (sys1 has 2 outputs)");
  expect_error<InputError>([&] { feedback(lag(), lag(), 2); }, "feedback: sign must be +1 or -1");
}

// ---- delays ----------------------------------------------------------------------------------------

StateSpace delayed_lag(double input_delay, double output_delay = 0.0) {
  StateSpace g = lag();
  g.set_input_delay(vec({input_delay}));
  g.set_output_delay(vec({output_delay}));
  return g;
}

TEST(ConnectionsWithDelay, FeedbackOfDelayedLagHasInternalDelay) {
  // MATLAB: feedback(ss(tf(1,[1 1]))*exp(-s), 1) has one state and internal delay 1.
  const StateSpace loop = feedback(delayed_lag(1.0), StateSpace::gain(mat({{1}})));
  EXPECT_EQ(loop.states(), 1);
  ASSERT_EQ(loop.internal_delay().size(), 1);
  EXPECT_EQ(loop.internal_delay().tau(0), 1.0);
  EXPECT_EQ(loop.input_delay()(0), 0.0);
  EXPECT_EQ(loop.output_delay()(0), 0.0);
  for (const double w : {0.05, 0.7, 1.0, 3.0, 20.0}) {
    const Complex s(0, w), g = std::exp(-s) / (s + 1.0);
    test::expect_matrix_near(evaluate(loop, s), Eigen::MatrixXcd::Constant(1, 1, g / (1.0 + g)), 1e-12, "T(jw)");
  }
}

TEST(ConnectionsWithDelay, FeedbackWithDelayInTheReturnPath) {
  // T = G / (1 + G H e^{-0.3 s}) with the delay as an output delay of H.
  StateSpace h = StateSpace::gain(mat({{2}}));
  h.set_output_delay(vec({0.3}));
  const StateSpace loop = feedback(lag(), h);
  for (const double w : {0.1, 2.0, 9.0}) {
    const Complex s(0, w), g = 1.0 / (s + 1.0);
    test::expect_matrix_near(evaluate(loop, s), Eigen::MatrixXcd::Constant(1, 1, g / (1.0 + 2.0 * g * std::exp(-0.3 * s))),
                             1e-12, "T(jw)");
  }
}

TEST(ConnectionsWithDelay, SeriesKeepsInputDelayAsInputDelay) {
  const StateSpace s = series(delayed_lag(0.5), plant());
  EXPECT_FALSE(s.has_internal_delay());
  EXPECT_EQ(s.input_delay()(0), 0.5);
  EXPECT_EQ(s.output_delay()(0), 0.0);
}

TEST(ConnectionsWithDelay, SeriesDelaysBetweenBlocksMoveOut) {
  // Output delay of the first block and input delay of the second add up on the input.
  StateSpace second = plant();
  second.set_input_delay(vec({0.25}));
  second.set_output_delay(vec({0.1}));
  const StateSpace s = series(delayed_lag(0.5, 0.2), second);
  EXPECT_FALSE(s.has_internal_delay());
  EXPECT_DOUBLE_EQ(s.input_delay()(0), 0.95);
  EXPECT_DOUBLE_EQ(s.output_delay()(0), 0.1);
  const Complex w(0, 1.3);
  const Complex expected = std::exp(-1.05 * w) / (w + 1.0) * (w + 3.0) / (w * w + 3.0 * w + 2.0);
  EXPECT_LT(std::abs(evaluate(s, w)(0, 0) - expected), 1e-12);
}

TEST(ConnectionsWithDelay, MimoSeriesWithUnequalInnerDelaysIsInternal) {
  // Different delays on the two signals between the blocks cannot leave: two internal delays.
  StateSpace first = g1();
  first.set_output_delay(vec({0.2, 0.7}));
  const StateSpace s = series(first, g2());
  EXPECT_EQ(s.internal_delay().size(), 1);  // 0.2 moves to the inputs, 0.5 stays on the second signal
  EXPECT_DOUBLE_EQ(s.input_delay()(0), 0.2);
  for (const double w : {0.3, 4.0}) {
    const Complex p(0, w);
    Eigen::MatrixXcd delays = Eigen::MatrixXcd::Zero(2, 2);
    delays(0, 0) = std::exp(-0.2 * p);
    delays(1, 1) = std::exp(-0.7 * p);
    const Eigen::MatrixXcd expected = evaluate(g2(), p) * delays * evaluate(g1(), p);
    test::expect_matrix_near(evaluate(s, p), expected, 1e-12, "series");
  }
}

TEST(ConnectionsWithDelay, ParallelWithDifferentDelays) {
  // e^{-0.5 s}/(s+1) + e^{-1.5 s} P(s): 0.5 stays an input delay, the extra 1.0 becomes internal.
  StateSpace p = plant();
  p.set_input_delay(vec({1.5}));
  const StateSpace sum = parallel(delayed_lag(0.5), p);
  EXPECT_EQ(sum.input_delay()(0), 0.5);
  ASSERT_EQ(sum.internal_delay().size(), 1);
  EXPECT_EQ(sum.internal_delay().tau(0), 1.0);
  for (const double w : {0.2, 1.0, 6.0}) {
    const Complex s(0, w);
    const Complex expected = std::exp(-0.5 * s) / (s + 1.0) + std::exp(-1.5 * s) * (s + 3.0) / (s * s + 3.0 * s + 2.0);
    EXPECT_LT(std::abs(evaluate(sum, s)(0, 0) - expected), 1e-12);
  }
}

TEST(ConnectionsWithDelay, NestedLoopsWithInternalDelays) {
  // An inner delayed loop inside an outer loop: T2 = T1 C / (1 + T1 C), T1 = G/(1+G), G = e^{-s}/(s+1).
  const StateSpace inner = feedback(delayed_lag(1.0), StateSpace::gain(mat({{1}})));
  const StateSpace controller(mat({{0}}), mat({{1}}), mat({{0.5}}), mat({{2}}));  // 2 + 0.5/s
  const StateSpace outer = feedback(series(controller, inner), StateSpace::gain(mat({{1}})));
  EXPECT_EQ(outer.internal_delay().size(), 1);
  for (const double w : {0.1, 1.0, 5.0}) {
    const Complex s(0, w), g = std::exp(-s) / (s + 1.0), t1 = g / (1.0 + g), c = 2.0 + 0.5 / s;
    EXPECT_LT(std::abs(evaluate(outer, s)(0, 0) - t1 * c / (1.0 + t1 * c)), 1e-12);
  }
}

TEST(ConnectionsWithDelay, DiscreteFeedbackDelayInSamples) {
  // G(z) = z^-2 / (z - 0.5): T = G / (1 + G).
  StateSpace g(mat({{0.5}}), mat({{1}}), mat({{1}}), mat({{0}}), 0.1);
  g.set_input_delay(vec({2}));
  const StateSpace loop = feedback(g, StateSpace::gain(mat({{1}})));
  EXPECT_EQ(loop.internal_delay().tau(0), 2.0);
  for (const double w : {0.5, 3.0, 20.0}) {
    const Complex z = frequency_point(0.1, w), gz = std::pow(z, -2) / (z - 0.5);
    EXPECT_LT(std::abs(evaluate(loop, z)(0, 0) - gz / (1.0 + gz)), 1e-12);
  }
}

TEST(ConnectionsWithDelay, AppendKeepsDelays) {
  const StateSpace a = append(delayed_lag(0.5, 0.1), delayed_lag(0.0, 2.0));
  EXPECT_EQ(a.input_delay(), vec({0.5, 0.0}));
  EXPECT_EQ(a.output_delay(), vec({0.1, 2.0}));
  EXPECT_FALSE(a.has_internal_delay());
}

}  // namespace
}  // namespace ctl
