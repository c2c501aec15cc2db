// include/ctl/model/pade.hpp — Padé approximation of time delays, as MATLAB's pade. Polynomials are in
// DESCENDING powers.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>

namespace ctl {

/// The (N, N) Padé approximant of exp(−T s):
///   num(s)/den(s),  num(s) = Σ_k c_k (−T s)^k,  den(s) = Σ_k c_k (T s)^k,
///   c_k = (2N − k)! N! / ((2N)! k! (N − k)!),
/// scaled so that den is monic, exactly as MATLAB's [num, den] = pade(T, N). It is all-pass
/// (|num(jω)| = |den(jω)|) and matches exp(−T s) to order 2N at s = 0. T = 0 or N = 0 gives 1/1.
struct PadeApproximant {
  Eigen::VectorXd numerator;    // N + 1 coefficients
  Eigen::VectorXd denominator;  // N + 1 coefficients, leading 1
};

/// @param delay  T >= 0, seconds
/// @param order  N >= 0
/// @throws InputError "pade: delay must be finite and >= 0"
/// @throws InputError "pade: order must be >= 0"
PadeApproximant pade(double delay, int order);

/// The model with every delay (input, output and io) of each channel replaced by the Padé
/// approximant of order N of the channel's total delay. Discrete models need no approximation: a
/// delay of k samples is z^−k, absorbed exactly as poles at z = 0 (MATLAB's absorbDelay), and
/// `order` is not used.
/// @throws InputError as pade(delay, order)
TransferFunction pade(const TransferFunction& sys, int order);
ZeroPoleGain pade(const ZeroPoleGain& sys, int order);

/// The state-space model with its input, output and internal delays replaced by Padé approximants
/// of order N (each delay gets N states; input ones in series before the model, output ones after,
/// internal ones closed through the delay channels of InternalDelay). Discrete models: delays become
/// exact shift registers of k states (absorbDelay), `order` unused.
/// @throws InputError   as pade(delay, order)
/// @throws NumericError "pade: the loop through the internal delays is singular (I - D22*Dd is not
///                      invertible)" when the approximants' feedthrough closes a singular algebraic loop
StateSpace pade(const StateSpace& sys, int order);

}  // namespace ctl
