// src/analysis/rational_channel.hpp — private to ctl_analysis: one SISO channel of a tf or zpk model
// in zero-pole-gain form, and the delay factor of a channel at a point.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <ctl/core/polynomial.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>

namespace ctl::analysis_detail {

struct ChannelZpk {
  Eigen::VectorXcd zeros, poles;
  double gain = 0.0;
};

/// num/den of channel (i, j) as k·∏(s − z)/∏(s − p): roots of both (balanced companion matrices),
/// k the ratio of leading coefficients. A zero numerator gives no zeros and k = 0.
inline ChannelZpk channel_zpk(const TransferFunction& sys, Eigen::Index i, Eigen::Index j) {
  const Polynomial& num = sys.numerator(i, j);
  const Polynomial& den = sys.denominator(i, j);
  ChannelZpk c;
  c.poles = roots(den.coefficients());
  if (num.is_zero()) {
    c.zeros.resize(0);
    return c;
  }
  c.zeros = roots(num.coefficients());
  c.gain = num.leading() / den.leading();
  return c;
}

inline ChannelZpk channel_zpk(const ZeroPoleGain& sys, Eigen::Index i, Eigen::Index j) {
  ChannelZpk c{sys.zeros(i, j), sys.poles(i, j), sys.gain(i, j)};
  if (c.gain == 0.0) c.zeros.resize(0);
  return c;
}

/// exp(−x·τ) for continuous models, x^(−τ) (τ in samples) for discrete ones; 1 when τ = 0.
inline std::complex<double> delay_factor(double ts, double tau, std::complex<double> x) {
  if (tau == 0.0) return 1.0;
  return is_discrete_sample_time(ts) ? std::pow(x, -tau) : std::exp(-x * tau);
}

}  // namespace ctl::analysis_detail
