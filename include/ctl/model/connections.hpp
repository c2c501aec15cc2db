// include/ctl/model/connections.hpp — block-diagram connections of models, with MATLAB's semantics:
// series, parallel, feedback and append. Delays stay exact: an input delay of the first block stays
// an input delay, an output delay of the last block stays an output delay, and delays caught inside
// a loop (or between blocks where they cannot be moved out) become internal delays of a state-space
// result (see InternalDelay in state_space.hpp). Sample times combine as common_sample_time says.
// Polynomials are in descending powers, as everywhere in ctl.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>
#include <vector>

namespace ctl {

// ---- state space -------------------------------------------------------------------------------

/// sys2 * sys1: u -> sys1 -> sys2 -> y. States [x2; x1], as MATLAB's sys2*sys1.
/// A common delay between the blocks moves to the input of the result; the rest becomes internal.
/// @param sys1  p1 × m1;  sys2  p2 × p1
/// @throws InputError "series: sys1 has 2 outputs but sys2 has 1 inputs" and mixed sample times.
StateSpace series(const StateSpace& sys1, const StateSpace& sys2);

/// Series through selected channels, as MATLAB's series(sys1, sys2, outputs1, inputs2): the outputs
/// outputs1 of sys1 drive the inputs inputs2 of sys2 (other inputs of sys2 get zero); the result has
/// sys1's inputs and sys2's outputs. Indices are 0-based.
/// @throws InputError "series: outputs1 and inputs2 must have the same length (2 and 1)"
/// @throws InputError "series: outputs1 index 3 is out of range (sys1 has 2 outputs)" (inputs2 likewise)
StateSpace series(const StateSpace& sys1, const StateSpace& sys2, const std::vector<Eigen::Index>& outputs1,
                  const std::vector<Eigen::Index>& inputs2);

/// sys1 + sys2 (same input, outputs summed). States [x1; x2]. Delays common to both branches stay on
/// the inputs/outputs; the differences become internal delays.
/// @throws InputError "parallel: models must have the same size (2x1 and 1x1)" and mixed sample times.
StateSpace parallel(const StateSpace& sys1, const StateSpace& sys2);

/// Closed loop y = sys1 e, e = u + sign · sys2 y (sign = -1: negative feedback):
///   T = (I - sign · sys1 sys2)⁻¹ sys1.  States [x1; x2].
/// Every input/output delay of either block lies inside the loop and becomes an internal delay.
/// @param sys1  p × m;  sys2  m × p;  sign  -1 or +1
/// @throws InputError   "feedback: sys2 must be 1x2 to close the loop around sys1 (2x1), not 1x1"
/// @throws InputError   "feedback: sign must be +1 or -1"
/// @throws NumericError "feedback: algebraic loop is singular (I + D1*D2 is not invertible)" (sign -1;
///                      "I - D1*D2" for sign +1) when the feedthroughs close a singular algebraic loop.
StateSpace feedback(const StateSpace& sys1, const StateSpace& sys2, int sign = -1);

/// Feedback around selected channels, as MATLAB's feedback(sys1, sys2, feedin, feedout, sign): sys2
/// takes the outputs feedout of sys1 and feeds the inputs feedin of sys1. Indices are 0-based here.
/// @param feedin   distinct input indices of sys1, size = outputs of sys2
/// @param feedout  distinct output indices of sys1, size = inputs of sys2
/// @throws InputError "feedback: feedin index 3 is out of range (sys1 has 2 inputs)" and the above.
StateSpace feedback(const StateSpace& sys1, const StateSpace& sys2, const std::vector<Eigen::Index>& feedin,
                    const std::vector<Eigen::Index>& feedout, int sign = -1);

/// Block diagonal [sys1 0; 0 sys2]: inputs [u1; u2], outputs [y1; y2], states [x1; x2].
/// @throws InputError for mixed sample times.
StateSpace append(const StateSpace& sys1, const StateSpace& sys2);

// ---- transfer functions --------------------------------------------------------------------------

/// sys2 * sys1 by polynomial arithmetic (see arithmetic.hpp for the delay rules).
TransferFunction series(const TransferFunction& sys1, const TransferFunction& sys2);
TransferFunction parallel(const TransferFunction& sys1, const TransferFunction& sys2);
/// SISO: G / (1 - sign G H) = nG dH / (dG dH - sign nG nH), without cancelling common factors.
/// @throws InputError "feedback: transfer functions must be SISO here; convert to ss for MIMO feedback"
/// @throws InputError "feedback: a delay inside the loop needs an internal delay; convert to ss"
/// @throws NumericError "feedback: algebraic loop is singular (1 + G*H is identically zero)"
TransferFunction feedback(const TransferFunction& sys1, const TransferFunction& sys2, int sign = -1);
TransferFunction append(const TransferFunction& sys1, const TransferFunction& sys2);

// ---- zero-pole-gain --------------------------------------------------------------------------------

ZeroPoleGain series(const ZeroPoleGain& sys1, const ZeroPoleGain& sys2);
ZeroPoleGain parallel(const ZeroPoleGain& sys1, const ZeroPoleGain& sys2);
/// SISO: zeros of G and poles of H as zeros; poles the roots of dG dH - sign kG kH nG nH.
/// @throws as the transfer-function version.
ZeroPoleGain feedback(const ZeroPoleGain& sys1, const ZeroPoleGain& sys2, int sign = -1);
ZeroPoleGain append(const ZeroPoleGain& sys1, const ZeroPoleGain& sys2);

}  // namespace ctl
