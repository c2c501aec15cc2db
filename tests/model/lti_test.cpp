// LtiModel: MATLAB's form precedence, static gains, the fall back to state space for delays, MIMO
// feedback and inverses of rational models. Expected values are the algebra of the operands'
// responses at test points (an independent reference for any connection) and analytic results.
#include <ctl/core/dense.hpp>
#include <ctl/model/conversions.hpp>
#include <ctl/model/lti.hpp>

#include "model/connection_helpers.hpp"

namespace ctl {
namespace {

using test::Complex;
using test::expect_error;
using test::expect_matrix_near;
using test::mat;
using test::vec;
using Form = LtiModel::Form;

Eigen::MatrixXcd inverse_of(const Eigen::MatrixXcd& m) { return LuFactorization<Complex>(m).inverse(); }

TransferFunction tf_g() { return TransferFunction(Polynomial({1, 3}), Polynomial({1, 3, 2})); }
TransferFunction tf_lag() { return TransferFunction(Polynomial({1}), Polynomial({1, 1})); }
ZeroPoleGain zpk_h() {
  Eigen::VectorXcd poles(1);
  poles << -5.0;
  return ZeroPoleGain(Eigen::VectorXcd(0), poles, 2.0);
}
StateSpace ss_k() { return StateSpace(mat({{-4}}), mat({{1}}), mat({{2}}), mat({{0.5}})); }

// A 2 × 2 transfer matrix with distinct dynamics per channel.
TransferFunction tf_mimo() {
  return TransferFunction({{Polynomial({1}), Polynomial({2})}, {Polynomial({1, 0}), Polynomial({3})}},
                          {{Polynomial({1, 1}), Polynomial({1, 4})}, {Polynomial({1, 2, 5}), Polynomial({1, 3})}});
}

const std::vector<Complex> kPoints = {Complex(0, 0.1), Complex(0, 1.0), Complex(0.5, 2.0), Complex(0, 12.0)};

TEST(LtiModel, ResultFormFollowsMatlabPrecedence) {
  const LtiModel g = tf_g(), h = zpk_h(), k = ss_k();
  EXPECT_EQ((g + g).form(), Form::TransferFunction);
  EXPECT_EQ((g * h).form(), Form::ZeroPoleGain);
  EXPECT_EQ((h - g).form(), Form::ZeroPoleGain);
  EXPECT_EQ((g * k).form(), Form::StateSpace);
  EXPECT_EQ((h + k).form(), Form::StateSpace);
  EXPECT_EQ(feedback(h, g).form(), Form::ZeroPoleGain);
  EXPECT_EQ(series(g, k).form(), Form::StateSpace);
  EXPECT_EQ(append(g, h).form(), Form::ZeroPoleGain);
}

TEST(LtiModel, MixedFormsAgreeWithTheAlgebraOfResponses) {
  const LtiModel g = tf_g(), h = zpk_h(), k = ss_k();
  for (const Complex s : kPoints) {
    const Complex gs = evaluate(g, s)(0, 0), hs = evaluate(h, s)(0, 0), ks = evaluate(k, s)(0, 0);
    EXPECT_LT(std::abs(evaluate(g * h + k, s)(0, 0) - (gs * hs + ks)), 1e-10 * std::abs(gs * hs + ks) + 1e-12);
    EXPECT_LT(std::abs(evaluate(feedback(g, k), s)(0, 0) - gs / (1.0 + gs * ks)), 1e-10);
    EXPECT_LT(std::abs(evaluate(feedback(h, g, +1), s)(0, 0) - hs / (1.0 - hs * gs)), 1e-10);
    EXPECT_LT(std::abs(evaluate(g / k, s)(0, 0) - gs / ks), 1e-10 * std::abs(gs / ks));
    EXPECT_LT(std::abs(evaluate(series(h, k), s)(0, 0) - ks * hs), 1e-10);
    EXPECT_LT(std::abs(evaluate(parallel(h, g), s)(0, 0) - (hs + gs)), 1e-10);
  }
}

TEST(LtiModel, StaticGainsMix) {
  const LtiModel g = tf_g();
  const LtiModel sum = g + 1.0, scaled = 2.0 * LtiModel(zpk_h()), loop = feedback(g, 4.0);
  EXPECT_EQ(sum.form(), Form::TransferFunction);
  EXPECT_EQ(scaled.form(), Form::ZeroPoleGain);
  EXPECT_EQ(scaled.zpk().gain(0, 0), 4.0);
  // 1 + (s+3)/(s^2+3s+2) = (s^2 + 4 s + 5)/(s^2 + 3 s + 2)
  EXPECT_EQ(sum.tf().numerator(0, 0), Polynomial({1, 4, 5}));
  EXPECT_EQ(sum.tf().denominator(0, 0), Polynomial({1, 3, 2}));
  // (s+3)/(s^2 + 3 s + 2 + 4 (s + 3)) = (s + 3)/(s^2 + 7 s + 14)
  EXPECT_EQ(loop.tf().numerator(0, 0), Polynomial({1, 3}));
  EXPECT_EQ(loop.tf().denominator(0, 0), Polynomial({1, 7, 14}));
  // A matrix gain with a MIMO state-space model.
  const LtiModel mixed = LtiModel(Eigen::MatrixXd(mat({{1, 2}, {0, 1}}))) * LtiModel(to_state_space(tf_mimo()));
  EXPECT_EQ(mixed.form(), Form::StateSpace);
  const Complex s(0, 0.7);
  expect_matrix_near(evaluate(mixed, s), mat({{1, 2}, {0, 1}}).cast<Complex>() * evaluate(LtiModel(tf_mimo()), s),
                     1e-12, "K * G");
}

TEST(LtiModel, StaticGainAdoptsSampleTime) {
  const LtiModel gd = TransferFunction(Polynomial({1}), Polynomial({1, -0.5}), 0.1);
  EXPECT_EQ((gd + 1.0).ts(), 0.1);
  EXPECT_EQ(feedback(gd, 2.0).ts(), 0.1);
  EXPECT_EQ((3.0 * gd).ts(), 0.1);
}

TEST(LtiModel, MixedSampleTimesAreAnError) {
  const LtiModel a = TransferFunction(Polynomial({1}), Polynomial({1, -0.5}), 0.1);
  const LtiModel b = StateSpace(mat({{0.5}}), mat({{1}}), mat({{1}}), mat({{0}}), 0.2);
  expect_error<InputError>([&] { a + b; }, "plus: models have different sample times (0.1 and 0.2)");
  expect_error<InputError>([&] { a * LtiModel(tf_g()); }, "mtimes: models have different sample times (0.1 and 0)");
  expect_error<InputError>([&] { feedback(a, b); }, "feedback: models have different sample times (0.1 and 0.2)");
}

TEST(LtiModel, FeedbackOfDelayedTransferFunctionIsStateSpaceWithInternalDelay) {
  // MATLAB: feedback(tf(1,[1 1])*exp(-s), 1) is an ss model with one internal delay of 1 s.
  TransferFunction g = tf_lag();
  g.set_io_delay(mat({{1.0}}));
  const LtiModel loop = feedback(LtiModel(g), 1.0);
  ASSERT_TRUE(loop.is_ss());
  ASSERT_EQ(loop.ss().internal_delay().size(), 1);
  EXPECT_EQ(loop.ss().internal_delay().tau(0), 1.0);
  for (const double w : {0.1, 0.5, 1.0, 2.0, 10.0}) {
    const Complex s(0, w), gs = std::exp(-s) / (s + 1.0);
    EXPECT_LT(std::abs(evaluate(loop, s)(0, 0) - gs / (1.0 + gs)), 1e-12);
  }
}

TEST(LtiModel, SumOfDifferentlyDelayedTransferFunctionsIsStateSpace) {
  TransferFunction a = tf_lag(), b = tf_g();
  a.set_input_delay(vec({0.2}));
  b.set_input_delay(vec({0.9}));
  const LtiModel sum = LtiModel(a) + LtiModel(b);
  ASSERT_TRUE(sum.is_ss());
  EXPECT_TRUE(sum.ss().has_internal_delay());
  for (const Complex s : kPoints) {
    const Complex expected = std::exp(-0.2 * s) / (s + 1.0) + std::exp(-0.9 * s) * (s + 3.0) / (s * s + 3.0 * s + 2.0);
    EXPECT_LT(std::abs(evaluate(sum, s)(0, 0) - expected), 1e-12);
  }
  // Equal delays stay a transfer function.
  TransferFunction c = tf_g();
  c.set_input_delay(vec({0.2}));
  EXPECT_TRUE((LtiModel(a) + LtiModel(c)).is_tf());
}

TEST(LtiModel, DiscreteDelayedFeedback) {
  TransferFunction g(Polynomial({0.5}), Polynomial({1, -0.9}), 0.05);
  g.set_input_delay(vec({3}));
  const LtiModel loop = feedback(LtiModel(g), 1.0);
  ASSERT_TRUE(loop.is_ss());
  EXPECT_EQ(loop.ts(), 0.05);
  for (const double w : {0.5, 5.0, 40.0}) {
    const Complex z = frequency_point(0.05, w), gz = 0.5 * std::pow(z, -3) / (z - 0.9);
    EXPECT_LT(std::abs(evaluate(loop, z)(0, 0) - gz / (1.0 + gz)), 1e-12);
  }
}

TEST(LtiModel, MimoTransferFunctionFeedbackStaysTransferFunction) {
  const LtiModel g = tf_mimo();
  const LtiModel k = Eigen::MatrixXd(mat({{2, 0}, {0.5, 1}}));
  const LtiModel loop = feedback(g, k);
  ASSERT_TRUE(loop.is_tf());
  for (const Complex s : kPoints) {
    const Eigen::MatrixXcd gs = evaluate(g, s), ks = evaluate(k, s);
    const Eigen::MatrixXcd expected = inverse_of(Eigen::MatrixXcd::Identity(2, 2) + gs * ks) * gs;
    expect_matrix_near(evaluate(loop, s), expected, 1e-9, "(I + G K)^-1 G");
  }
}

TEST(LtiModel, MimoFeedbackOnSelectedChannels) {
  // Close only output 2 -> input 1 of the 2 x 2 tf through a lag; result is still a tf.
  const LtiModel g = tf_mimo(), h = tf_lag();
  const LtiModel loop = feedback(g, h, {0}, {1});
  ASSERT_TRUE(loop.is_tf());
  for (const Complex s : kPoints) {
    const Eigen::MatrixXcd gs = evaluate(g, s);
    Eigen::MatrixXcd hs = Eigen::MatrixXcd::Zero(2, 2);
    hs(0, 1) = evaluate(h, s)(0, 0);  // u1 -= h y2
    const Eigen::MatrixXcd expected = inverse_of(Eigen::MatrixXcd::Identity(2, 2) + gs * hs) * gs;
    expect_matrix_near(evaluate(loop, s), expected, 1e-9, "selected feedback");
  }
}

TEST(LtiModel, SeriesOnSelectedChannels) {
  // Output 2 of the 2 x 2 tf drives a lag: y = lag * G(2, :) u.
  const LtiModel g = tf_mimo(), h = tf_lag();
  const LtiModel s = series(g, h, {1}, {0});
  ASSERT_TRUE(s.is_tf());
  ASSERT_EQ(s.outputs(), 1);
  ASSERT_EQ(s.inputs(), 2);
  for (const Complex p : kPoints)
    expect_matrix_near(evaluate(s, p), evaluate(h, p)(0, 0) * evaluate(g, p).row(1), 1e-12, "series selected");
}

TEST(LtiModel, ParallelOnSelectedChannels) {
  // Input 2 of the 2 x 2 tf and the input of the lag are shared; output 1 of both is summed. MATLAB's
  // order puts the unshared channels of sys1 first: inputs [u1; u], outputs [y2; y1 + lag u].
  const LtiModel g = tf_mimo(), h = tf_lag();
  const LtiModel p = parallel(g, h, {1}, {0}, {0}, {0});
  ASSERT_EQ(p.outputs(), 2);
  ASSERT_EQ(p.inputs(), 2);
  for (const Complex s : kPoints) {
    const Eigen::MatrixXcd gs = evaluate(g, s);
    Eigen::MatrixXcd expected(2, 2);
    expected << gs.row(1), gs.row(0);
    expected(1, 1) += evaluate(h, s)(0, 0);
    expect_matrix_near(evaluate(p, s), expected, 1e-12, "parallel selected");
  }
  // Nothing shared: the block-diagonal append.
  const LtiModel apart = parallel(g, h, {}, {}, {}, {});
  for (const Complex s : kPoints) expect_matrix_near(evaluate(apart, s), evaluate(append(g, h), s), 1e-12, "parallel apart");
  expect_error<InputError>([&] { parallel(g, h, {1, 0}, {0}, {0}, {0}); },
                           "parallel: in1 and in2 must have the same length (2 and 1)");
  expect_error<InputError>([&] { parallel(g, h, {2}, {0}, {0}, {0}); }, "parallel: in1 index 2 is out of range (0 to 1)");
  expect_error<InputError>([&] { parallel(g, g, {0, 0}, {0, 1}, {0}, {0}); }, "parallel: in1 index 0 appears twice");
}

TEST(LtiModel, StateSpaceOverStrictlyProperTransferFunction) {
  // ss(1/(s+1)) / (1/(s+2)) = (s+2)/(s+1): the tf's inverse is improper, the quotient is not.
  const LtiModel q = LtiModel(to_state_space(tf_lag())) / LtiModel(TransferFunction(Polynomial({1}), Polynomial({1, 2})));
  ASSERT_TRUE(q.is_ss());
  for (const Complex s : kPoints) EXPECT_LT(std::abs(evaluate(q, s)(0, 0) - (s + 2.0) / (s + 1.0)), 1e-12);
  expect_error<InputError>(
      [&] { LtiModel(to_state_space(tf_lag())) / LtiModel(TransferFunction(Polynomial({1}), Polynomial({1, 0, 0}))); },
      "mrdivide: ss: the transfer function is improper (numerator degree exceeds denominator degree in channel (1,1)); "
      "state space cannot represent it");
}

TEST(LtiModel, MimoInverseOfTransferFunction) {
  // A biproper 2 × 2 transfer matrix: [1 + 1/(s+1), 1/(s+2); 0, 2 + 1/(s+3)].
  const TransferFunction g({{Polynomial({1, 2}), Polynomial({1})}, {Polynomial(), Polynomial({2, 7})}},
                           {{Polynomial({1, 1}), Polynomial({1, 2})}, {Polynomial({1}), Polynomial({1, 3})}});
  const LtiModel inverse = inv(LtiModel(g));
  ASSERT_TRUE(inverse.is_tf());
  for (const Complex s : kPoints)
    expect_matrix_near(evaluate(inverse, s), inverse_of(evaluate(LtiModel(g), s)), 1e-9, "inv(G)");
}

TEST(LtiModel, PowersOfS) {
  const LtiModel s = TransferFunction::s();
  const LtiModel s2 = pow(s, 2);
  ASSERT_TRUE(s2.is_tf());
  EXPECT_EQ(s2.tf().numerator(0, 0), Polynomial({1, 0, 0}));
  EXPECT_EQ(s2.tf().denominator(0, 0), Polynomial({1}));
  // G^-1 of a tf swaps numerator and denominator.
  const LtiModel g_inverse = pow(LtiModel(tf_g()), -1);
  EXPECT_EQ(g_inverse.tf().numerator(0, 0), Polynomial({1, 3, 2}));
  EXPECT_EQ(g_inverse.tf().denominator(0, 0), Polynomial({1, 3}));
  // (s^2 + 2 s + 5) / (s + 1)^2 built as an expression.
  const LtiModel expr = (pow(s, 2) + 2.0 * s + 5.0) / pow(s + 1.0, 2);
  const Complex p(0.2, 1.5);
  EXPECT_LT(std::abs(evaluate(expr, p)(0, 0) - (p * p + 2.0 * p + 5.0) / ((p + 1.0) * (p + 1.0))), 1e-12);
  const LtiModel identity = pow(LtiModel(zpk_h()), 0);
  EXPECT_TRUE(identity.is_zpk());
  EXPECT_EQ(identity.zpk().gain(0, 0), 1.0);
}

TEST(LtiModel, EvaluateAgreesAcrossForms) {
  const LtiModel g = tf_g();
  for (const Complex s : kPoints) {
    const Complex expected = (s + 3.0) / (s * s + 3.0 * s + 2.0);
    EXPECT_LT(std::abs(evaluate(g, s)(0, 0) - expected), 1e-14);
    EXPECT_LT(std::abs(evaluate(LtiModel(to_zero_pole_gain(tf_g())), s)(0, 0) - expected), 1e-12);
    EXPECT_LT(std::abs(evaluate(LtiModel(to_state_space(tf_g())), s)(0, 0) - expected), 1e-12);
  }
  EXPECT_TRUE(std::isinf(std::abs(evaluate(g, Complex(-1, 0))(0, 0))));
}

TEST(LtiModel, MimoProductWithConflictingDelaysFallsBackToStateSpace) {
  // [e^{-0.1 s}/(s+1), e^{-0.6 s} 2/(s+4)] * [1; 1]: the two terms of the channel carry different delays.
  TransferFunction row({{Polynomial({1}), Polynomial({2})}}, {{Polynomial({1, 1}), Polynomial({1, 4})}});
  row.set_input_delay(vec({0.1, 0.6}));
  const LtiModel product = LtiModel(row) * LtiModel(Eigen::MatrixXd(mat({{1}, {1}})));
  ASSERT_TRUE(product.is_ss());
  for (const Complex s : kPoints) {
    const Complex expected = std::exp(-0.1 * s) / (s + 1.0) + 2.0 * std::exp(-0.6 * s) / (s + 4.0);
    EXPECT_LT(std::abs(evaluate(product, s)(0, 0) - expected), 1e-12);
  }
}

TEST(LtiModel, DelayedZeroPoleGainFeedbackIsStateSpace) {
  ZeroPoleGain h = zpk_h();  // 2/(s+5)
  h.set_output_delay(vec({0.4}));
  const LtiModel loop = feedback(LtiModel(h), LtiModel(tf_lag()));
  ASSERT_TRUE(loop.is_ss());
  for (const Complex s : kPoints) {
    const Complex hs = 2.0 * std::exp(-0.4 * s) / (s + 5.0), ls = 1.0 / (s + 1.0);
    EXPECT_LT(std::abs(evaluate(loop, s)(0, 0) - hs / (1.0 + hs * ls)), 1e-12);
  }
}

TEST(LtiModel, DiscreteMimoFeedback) {
  const TransferFunction g({{Polynomial({0.5}), Polynomial({0.1})}, {Polynomial({0.2, 0}), Polynomial({1})}},
                           {{Polynomial({1, -0.5}), Polynomial({1, -0.9})}, {Polynomial({1, 0.3, 0.1}), Polynomial({1, -0.2})}},
                           0.1);
  const LtiModel loop = feedback(LtiModel(g), LtiModel(Eigen::MatrixXd(mat({{0.5, 0}, {0, 0.25}}))));
  ASSERT_TRUE(loop.is_tf());
  EXPECT_EQ(loop.ts(), 0.1);
  for (const double w : {0.3, 3.0, 25.0}) {
    const Complex z = frequency_point(0.1, w);
    const Eigen::MatrixXcd gz = evaluate(LtiModel(g), z);
    const Eigen::MatrixXcd k = mat({{0.5, 0}, {0, 0.25}}).cast<Complex>();
    expect_matrix_near(evaluate(loop, z), inverse_of(Eigen::MatrixXcd::Identity(2, 2) + gz * k) * gz, 1e-9,
                       "discrete MIMO loop");
  }
}

TEST(LtiModel, Errors) {
  expect_error<InputError>([&] { LtiModel(TransferFunction(Polynomial({1, 0, 0}), Polynomial({1, 1}))) * LtiModel(ss_k()); },
                           "mtimes: ss: the transfer function is improper (numerator degree exceeds denominator degree "
                           "in channel (1,1)); state space cannot represent it");
  expect_error<InputError>([&] { LtiModel(tf_g()) / LtiModel(TransferFunction()); },
                           "mrdivide: transfer function is zero, so it has no inverse");
  expect_error<NumericError>([&] { LtiModel(tf_g()) / LtiModel(to_state_space(tf_g())); },
                             "mrdivide: D is singular, so the inverse is not proper");
  expect_error<NumericError>([&] { feedback(LtiModel(StateSpace(mat({{1}}), mat({{1}}), mat({{1}}), mat({{-1}}))), 1.0); },
                             "feedback: algebraic loop is singular (I + D1*D2 is not invertible)");
  expect_error<InputError>([&] { pow(LtiModel(Eigen::MatrixXd(mat({{1, 2}}))), 2); },
                           "mpower: model must be square, not 1x2");
  expect_error<InputError>([&] { series(LtiModel(tf_mimo()), LtiModel(tf_g())); },
                           "series: sys1 has 2 outputs but sys2 has 1 inputs");
  expect_error<InputError>([&] { LtiModel(tf_g()).ss(); },
                           "ss: the model is not a state-space model; convert it with to_state_space");
}

}  // namespace
}  // namespace ctl
