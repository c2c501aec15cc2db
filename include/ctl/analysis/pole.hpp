// include/ctl/analysis/pole.hpp — poles of LTI models, as MATLAB's pole.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>

namespace ctl {

/// Poles of a state-space model: the eigenvalues λ of A, det(λI − A) = 0, in s (continuous) or z
/// (discrete). Computed by LAPACK dgeev, which balances A first (dgebal: permutation and diagonal
/// scaling, Parlett & Reinsch 1969) and then runs the Hessenberg QR iteration, as MATLAB's eig.
/// Input and output delays do not change the poles. Internal delays are treated as MATLAB does:
/// continuous ones are set to zero first (zero-order Padé approximation), discrete ones are absorbed
/// exactly as z^−k (poles at 0). Order as LAPACK returns them (conjugate pairs
/// adjacent, positive imaginary part first); compare as sets.
/// @param sys  model with n states; the result has n entries (empty for a static gain)
/// @throws ctl::NumericError "pole: eigenvalue iteration did not converge" (LAPACK failure)
/// @throws ctl::NumericError "pole: the loop through the internal delays is singular when they are set
///                           to zero (I - D22 is not invertible)"
Eigen::VectorXcd pole(const StateSpace& sys);

/// Poles of a transfer function. SISO: the roots of the denominator (balanced companion matrix), with
/// no cancellation against the numerator (use minreal for that). MIMO, as MATLAB: the union of the
/// poles of every channel, the roots of a denominator shared by several channels (equal coefficient
/// vectors) counted once. Channels are visited column by column.
/// @throws ctl::NumericError when the eigenvalue iteration fails
Eigen::VectorXcd pole(const TransferFunction& sys);

/// Poles of a zero-pole-gain model: the stored poles (SISO), or the union over the channels with a
/// pole set shared by several channels counted once (MIMO), as MATLAB.
Eigen::VectorXcd pole(const ZeroPoleGain& sys);

}  // namespace ctl
