// include/ctl/analysis/isstable.hpp — asymptotic stability, as MATLAB's isstable.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <ctl/model/zero_pole_gain.hpp>

namespace ctl {

/// True when every pole is strictly inside the stability region: Re p < 0 (continuous) or |p| < 1
/// (discrete). The test is strict, with no tolerance: a pole on the boundary (an integrator, an
/// undamped oscillator, z = 1) makes the model not stable. Delays do not affect the answer; it is
/// decided on the rational part. A static gain is stable.
bool isstable(const StateSpace& sys);
/// The same on pole(sys): the denominators' roots with no pole-zero cancellation, so
/// (s − 1)/((s − 1)(s + 2)) is not stable (as MATLAB; apply minreal first to cancel).
bool isstable(const TransferFunction& sys);
bool isstable(const ZeroPoleGain& sys);

/// The same test on given poles of a model with sample time ts.
bool isstable(const Eigen::Ref<const Eigen::VectorXcd>& poles, double ts);

}  // namespace ctl
