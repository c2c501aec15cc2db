// bench/time.cpp — step response of a 60-state model over 50,001 samples. The twin bench/octave/time.m
// builds the same model (30 modes ωk = logspace(-0.5, 1), ζ = 0.3, mixed by an orthogonal similarity
// from the QR of sin(i·j + 1)) and times Octave's step on it over t = linspace(0, 20, 50001).
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/time/time_response.hpp>

namespace {

ctl::StateSpace damped_model(int n) {
  Eigen::MatrixXd blocks = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n / 2; ++k) {
    const double w = std::pow(10.0, -0.5 + 1.5 * k / std::max(1, n / 2 - 1)), zeta = 0.3;
    blocks(2 * k, 2 * k + 1) = 1.0;
    blocks(2 * k + 1, 2 * k) = -w * w;
    blocks(2 * k + 1, 2 * k + 1) = -2.0 * zeta * w;
  }
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = std::sin((i + 1.0) * (j + 1.0) + 1.0);
  const Eigen::MatrixXd q = ctl::HouseholderQr(m).q();
  Eigen::MatrixXd b = Eigen::MatrixXd::Ones(n, 1), c(1, n);
  for (int j = 0; j < n; ++j) c(0, j) = std::cos(j + 1.0);
  return ctl::StateSpace(q * blocks * q.transpose(), q * b, c * q.transpose(), Eigen::MatrixXd::Zero(1, 1));
}

// y = step(sys, t)
void step_60_states(benchmark::State& state) {
  const ctl::StateSpace sys = damped_model(60);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(50001, 0.0, 20.0);
  for (auto _ : state) benchmark::DoNotOptimize(ctl::step(sys, t, false));
}

// [y, t, x] = step(sys, t)
void step_60_states_with_states(benchmark::State& state) {
  const ctl::StateSpace sys = damped_model(60);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(50001, 0.0, 20.0);
  for (auto _ : state) benchmark::DoNotOptimize(ctl::step(sys, t, true));
}

// y = lsim(sys, u, t): the general (sample-by-sample) path, for comparison.
void lsim_60_states(benchmark::State& state) {
  const ctl::StateSpace sys = damped_model(60);
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(50001, 0.0, 20.0);
  const Eigen::VectorXd u = t.array().sin().matrix();
  for (auto _ : state) benchmark::DoNotOptimize(ctl::lsim(sys, u, t, Eigen::VectorXd(), ctl::InputHold::kFirstOrder, false));
}

}  // namespace

BENCHMARK(step_60_states)->Unit(benchmark::kMillisecond);
BENCHMARK(step_60_states_with_states)->Unit(benchmark::kMillisecond);
BENCHMARK(lsim_60_states)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
