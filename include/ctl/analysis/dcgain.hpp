// include/ctl/analysis/dcgain.hpp — steady-state (DC) gain, as MATLAB's dcgain.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>

namespace ctl {

/// G(0) = D − C A⁻¹ B for continuous models, G(1) = D + C (I − A)⁻¹ B for discrete ones: the
/// limit of each channel as s → 0 (z → 1). Delays do not change it (internal ones included: at s = 0
/// each delay is the identity).
/// When a pole lies within tol = sqrt(eps)·max(1, ‖A‖₁) of x (x = 0 or 1), each channel is taken in
/// zero-pole-gain form G(s) = k·∏(s − zᵢ)/∏(s − pᵢ) (poles = eig A, invariant zeros of the channel,
/// see zero.hpp): poles and zeros within tol of x cancel in pairs; a pole left at x makes the entry
/// ±Inf (the sign of the limit from s → 0⁺, z → 1⁺, so −1/s gives −Inf, as MATLAB), a zero left at
/// x makes it 0, and a channel whose decoupled integrator cancels keeps its finite value.
/// @param sys  model with p outputs and m inputs
/// @return     p × m
Eigen::MatrixXd dcgain(const StateSpace& sys);

/// num(x)/den(x) per channel (x = 0 continuous, 1 discrete). Factors (s − x) common to both are
/// divided out first (a coefficient sum within 100·eps of zero counts as a root at x), so s/s gives 1,
/// 1/s gives Inf, −1/s gives −Inf and s/(s + 1) gives 0.
Eigen::MatrixXd dcgain(const TransferFunction& sys);

/// k·∏(x − z)/∏(x − p) per channel, with the cancellation rule above at tol = sqrt(eps)·max(1, |x|).
Eigen::MatrixXd dcgain(const ZeroPoleGain& sys);

/// The DC value of one channel in zero-pole-gain form at the point x (0 continuous, 1 discrete), with
/// the cancellation rule above at the absolute tolerance tol. Shared with the tf and zpk overloads.
double dc_value(const Eigen::Ref<const Eigen::VectorXcd>& zeros, const Eigen::Ref<const Eigen::VectorXcd>& poles,
                double gain, double x, double tol);

}  // namespace ctl
