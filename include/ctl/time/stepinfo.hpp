// include/ctl/time/stepinfo.hpp — step-response characteristics, as MATLAB's stepinfo defines them,
// relative to y_init (0: the value before the step) and y_final (the steady state). With the
// normalized response ȳ = (y - y_init)/(y_final - y_init):
//   RiseTime      time from ȳ first reaching RiseTimeLimits(1) to ȳ first reaching RiseTimeLimits(2)
//   SettlingTime  first time T with |y(t) - y_final| <= SettlingTimeThreshold · |y_final - y_init| for all t >= T
//   SettlingMin/Max  min/max of y once the response has risen (t >= the time ȳ reaches RiseTimeLimits(2))
//   Overshoot     100 · max(0, max ȳ - 1)  (percent)
//   Undershoot    100 · max(0, -min ȳ)     (percent)
//   Peak, PeakTime   max |y(t)| and where it occurs
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <limits>
#include <vector>

namespace ctl {

struct StepInfo {
  double rise_time = std::numeric_limits<double>::quiet_NaN();
  double settling_time = std::numeric_limits<double>::quiet_NaN();
  double settling_min = std::numeric_limits<double>::quiet_NaN();
  double settling_max = std::numeric_limits<double>::quiet_NaN();
  double overshoot = std::numeric_limits<double>::quiet_NaN();
  double undershoot = std::numeric_limits<double>::quiet_NaN();
  double peak = std::numeric_limits<double>::quiet_NaN();
  double peak_time = std::numeric_limits<double>::quiet_NaN();
};

struct StepInfoOptions {
  double settling_time_threshold = 0.02;  // in (0, 1)
  double rise_time_lower = 0.1;           // RiseTimeLimits, 0 <= lower < upper <= 1
  double rise_time_upper = 0.9;
};

/// Characteristics of each channel's step response: result[i][j] for output i and input j.
/// Continuous models: computed from the exact response, not a grid. y(t) is evaluated anywhere through
/// x(t_k + s) = e^{As} x(t_k) + Γ(s) (core/matrix_exponential.hpp); the crossings of the rise and
/// settling levels are located by bisection/secant root finding on y, and the extrema by root finding on
/// the exact derivative y'(t) = C (A x(t) + B e_j), bracketed on a grid of ≥ 2000 intervals resolving
/// the fastest mode. A monotone approach to y_final never attains its supremum: then Peak = |y_final|
/// and PeakTime = Inf (and SettlingMax = y_final). Input/output delays shift the times exactly.
/// Discrete models and models with internal delays: from the sampled response, as stepinfo(y, t).
/// Unstable or integrating models (a pole with Re p >= 0, discrete |z| >= 1, other than the step's
/// own) give NaN for every field except Peak = Inf and PeakTime = Inf, as MATLAB. A channel with
/// y_final = y_init gives NaN for the fields relative to y_final.
/// @throws InputError "stepinfo: SettlingTimeThreshold must be in (0, 1)",
///         "stepinfo: RiseTimeLimits must satisfy 0 <= lower < upper <= 1"
std::vector<std::vector<StepInfo>> stepinfo(const StateSpace& sys, const StepInfoOptions& options = {});

/// Characteristics of sampled step-response data y(t_k), crossings by linear interpolation between
/// samples, Peak and SettlingMin/Max from the samples.
/// @param y  N samples;  t  N increasing times
/// @param y_final  steady-state value; NaN means the last sample
/// @param y_init   value before the step
/// @throws InputError "stepinfo: y and t must have the same length (N and M)", "stepinfo: t must be increasing"
StepInfo stepinfo(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& t,
                  double y_final = std::numeric_limits<double>::quiet_NaN(), double y_init = 0.0,
                  const StepInfoOptions& options = {});

}  // namespace ctl
