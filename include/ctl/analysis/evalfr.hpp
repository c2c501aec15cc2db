// include/ctl/analysis/evalfr.hpp — the transfer matrix at one complex point, as MATLAB's evalfr.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>

namespace ctl {

/// G(x) = D + C (xI − A)⁻¹ B with the model's delays applied exactly (exp(−x·τ) for continuous models,
/// x^(−k) for discrete ones), at x = s (continuous) or x = z (discrete). At a pole the entries are Inf,
/// as MATLAB's evalfr. Delegates to ctl::evaluate (model/evaluate.hpp: Hessenberg form, internal
/// delays as an LFT).
/// @param sys  model with p outputs and m inputs
/// @param x    the point; finite
/// @return     p × m
/// @throws ctl::InputError "evalfr: the point must be finite"
Eigen::MatrixXcd evalfr(const StateSpace& sys, std::complex<double> x);

/// num(x)/den(x) per channel (Horner), times the channel's total delay factor. At a root of the
/// denominator the entry is Inf, or NaN when the numerator vanishes there too.
/// @throws ctl::InputError "evalfr: the point must be finite"
Eigen::MatrixXcd evalfr(const TransferFunction& sys, std::complex<double> x);

/// k·∏(x − z)/∏(x − p) per channel, times the delay factor; Inf at a pole (NaN at a pole that is
/// also a zero).
/// @throws ctl::InputError "evalfr: the point must be finite"
Eigen::MatrixXcd evalfr(const ZeroPoleGain& sys, std::complex<double> x);

}  // namespace ctl
