// bench/freq.cpp — Bode of dense state-space models at 4000 frequencies. The twin bench/octave/freq.m
// builds the same models (lightly damped modes ωk = logspace(-1, 1), ζ = 0.05, mixed by an orthogonal
// similarity from the QR of sin(i·j + 1)) and times Octave's bode on them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/freq/freqresp.hpp>

namespace {

ctl::StateSpace dense_model(int n) {
  Eigen::MatrixXd blocks = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n / 2; ++k) {
    const double w = std::pow(10.0, -1.0 + 2.0 * k / std::max(1, n / 2 - 1)), zeta = 0.05;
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

Eigen::VectorXd frequencies() {
  Eigen::VectorXd w(4000);
  for (int k = 0; k < 4000; ++k) w(k) = std::pow(10.0, -2.0 + 5.0 * k / 3999.0);
  return w;
}

void run_bode(benchmark::State& state, int n) {
  const ctl::StateSpace sys = dense_model(n);
  const Eigen::VectorXd w = frequencies();
  for (auto _ : state) benchmark::DoNotOptimize(ctl::bode(sys, w));
}

void bode_120_states(benchmark::State& state) { run_bode(state, 120); }
void bode_300_states(benchmark::State& state) { run_bode(state, 300); }

}  // namespace

BENCHMARK(bode_120_states)->Unit(benchmark::kMillisecond);
BENCHMARK(bode_300_states)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
