// include/ctl/analysis/zero.hpp — zeros of LTI models, as MATLAB's zero (tzero).
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>

namespace ctl {

/// Zeros and gain of a SISO model, MATLAB's [z, k] = zero(sys): G(s) = k·∏(s − zᵢ)/∏(s − pᵢ) with
/// pᵢ the poles (eigenvalues of A for state space).
struct ZeroResult {
  Eigen::VectorXcd zeros;  // invariant zeros, in s (continuous) or z (discrete)
  double gain = 0.0;       // k; 0 when G ≡ 0
};

/// Invariant (transmission plus decoupling) zeros of a state-space model: the finite λ at which the
/// system pencil
///     P(λ) = [A − λI  B]
///            [  C     D]      ((n + p) × (n + m))
/// loses rank below its normal rank. Works for square and non-square (p ≠ m) models alike.
///
/// Algorithm: the states are first scaled by powers of 2 to balance the row and column norms of
/// [A B; C 0] (the idea of SLICOT TB01ID; zeros are invariant and nothing is rounded). Then
/// (Emami-Naeini & Van Dooren, "Computation of zeros of linear multivariable systems",
/// Automatica 18, 1982; the idea behind SLICOT AB08ND) orthogonal (SVD) row compressions of D and
/// column compressions of C reduce the pencil, keeping its finite zeros, to one whose D has full row
/// rank; the same reduction of the dual (transposed) system makes D square and invertible. Then an
/// orthogonal W with [C D]·W = [0 D_f] turns the zeros into the generalized eigenvalues of
/// ([A B]·W₁, [I 0]·W₁), W₁ the first n columns of W (LAPACK dggev). No inverse is formed. Rank
/// decisions use tol = 10·max(n + p, n + m)·eps·‖[A B; C D]‖_F (of the balanced model).
/// Input and output delays are ignored; internal delays are set to zero (continuous) or absorbed
/// (discrete) first, as for pole. A static gain has no zeros.
/// @param sys  model with n states, m inputs, p outputs
/// @return     the zeros, any order (compare as sets); at most n of them
/// @throws ctl::NumericError from eig when LAPACK's QZ iteration fails
Eigen::VectorXcd zero(const StateSpace& sys);

/// Zeros and the gain k of a SISO state-space model, as MATLAB's [z, k] = zero(sys). k is the
/// ratio of G(s₀) to ∏(s₀ − zᵢ)/∏(s₀ − pᵢ) at a point s₀ chosen away from the poles and zeros; the
/// invariant zeros include the decoupling zeros, which cancel the uncontrollable or unobservable
/// poles, so the ratio is exact for any s₀. k = 0 (and no zeros) when G ≡ 0.
/// @throws ctl::InputError "zero: the gain is defined for SISO models only; this one is 2x3"
ZeroResult zero_and_gain(const StateSpace& sys);

/// Zeros of a transfer function. SISO: the roots of the numerator (none for a zero numerator), with
/// no cancellation against the denominator. MIMO: the transmission zeros of a minimal state-space
/// realization (see zero(StateSpace)).
Eigen::VectorXcd zero(const TransferFunction& sys);
/// SISO: roots of the numerator and k = leading(num)/leading(den).
/// @throws ctl::InputError "zero: the gain is defined for SISO models only; this one is 2x3"
ZeroResult zero_and_gain(const TransferFunction& sys);

/// Zeros of a zero-pole-gain model: the stored zeros (SISO; none when k = 0), or the transmission
/// zeros of a minimal state-space realization (MIMO).
Eigen::VectorXcd zero(const ZeroPoleGain& sys);
/// SISO: the stored zeros and gain.
/// @throws ctl::InputError "zero: the gain is defined for SISO models only; this one is 2x3"
ZeroResult zero_and_gain(const ZeroPoleGain& sys);

}  // namespace ctl
