// include/ctl/model/evaluate.hpp — the transfer matrix of a state-space model at a complex point,
// delays included exactly. The building block of evalfr, freqresp, bode, nyquist and margins.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <ctl/model/state_space.hpp>
#include <vector>

namespace ctl {

/// H(s) of sys at the complex point s (the Laplace variable for continuous models, z for discrete ones):
///   H(s) = Δo(s) [P11(s) + P12(s) Δ(s) (I - P22(s) Δ(s))⁻¹ P21(s)] Δi(s)
/// with the blocks of the delay-free part P(s) = [D D12; D21 D22] + [C; C2] (sI - A)⁻¹ [B B2], the
/// internal delays Δ(s) = diag(exp(-s τ)) (discrete: diag(z^-τ)) and the input and output delays Δi, Δo
/// (see InternalDelay in state_space.hpp). At a pole of the model the entries are Inf, as MATLAB's evalfr.
/// Cost: one Hessenberg reduction of A, then O(n²) per point (Laub 1981).
/// @param sys  any model, p outputs × m inputs
/// @param s    the point
/// @return     p × m complex matrix
Eigen::MatrixXcd evaluate(const StateSpace& sys, std::complex<double> s);

/// The same at many points, sharing one Hessenberg reduction: result[k] = evaluate(sys, points(k)).
std::vector<Eigen::MatrixXcd> evaluate(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXcd>& points);

/// The point where freqresp evaluates a model of sample time ts at the angular frequency w (rad/s):
/// s = j w for continuous models, z = exp(j w Ts) for discrete ones (Ts = -1 is taken as 1).
std::complex<double> frequency_point(double ts, double w);

}  // namespace ctl
