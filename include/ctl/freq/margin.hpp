// include/ctl/freq/margin.hpp — gain, phase and delay margins of a SISO loop L (negative unity feedback).
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>

namespace ctl {

/// MATLAB's [Gm, Pm, Wcg, Wcp] = margin(L).
struct Margins {
  double gain_margin;   // Gm, a ratio (not dB): 1/|L| at gm_frequency; Inf when the phase never crosses -180°
  double phase_margin;  // Pm, degrees in [-180, 180]: 180° + ∠L at pm_frequency; Inf when |L| never crosses 1
  double gm_frequency;  // Wcg, rad/s: the phase crossover where Gm is measured (NaN when none)
  double pm_frequency;  // Wcp, rad/s: the gain crossover where Pm is measured (NaN when none)
};

/// MATLAB's allmargin(L): every crossing, in increasing frequency.
struct AllMargins {
  Eigen::VectorXd gain_margin;   // GainMargin: 1/|L| at each -180° (mod 360°) phase crossover
  Eigen::VectorXd gm_frequency;  // GMFrequency, rad/s
  Eigen::VectorXd phase_margin;  // PhaseMargin, degrees in [-180, 180], at each gain crossover |L| = 1
  Eigen::VectorXd pm_frequency;  // PMFrequency, rad/s
  Eigen::VectorXd delay_margin;  // DelayMargin: the smallest extra delay that brings that crossover's
                                 // phase to -180°, mod(Pm, 360°)·π/180 / ω, in seconds (continuous) or
                                 // sample periods (discrete); Inf at ω = 0
  Eigen::VectorXd dm_frequency;  // DMFrequency, rad/s (the same as pm_frequency)
  double stable;                 // 1 when the closed loop L/(1 + L) is stable, 0 when not, NaN when
                                 // it cannot be decided (continuous delays, internal delays, 1 + D = 0)
};

/// All margins of the SISO loop L. Crossings are exact roots, not grid readings:
/// - continuous loops without delay: gain crossovers are the imaginary-axis eigenvalues of the
///   Hamiltonian of L at γ = 1 (Bruinsma & Steinbuch 1990) and phase crossovers the imaginary-axis zeros
///   of L(s) - L(-s) (a generalized eigenvalue problem); discrete loops go through the bilinear map
///   z = (1 + s)/(1 - s) to the same problems; input/output delays leave |L| and so the gain crossovers
///   unchanged;
/// - in every case, sign changes of log|L| and of the unwrapped phase + 180° (mod 360°) on a fine grid
///   (frequency_grid at 100 points per decade) are bracketed as well, so delays are covered;
/// - every candidate is then refined by Brent's method on the exact response and kept only if it
///   solves |L| = 1 or ∠L = -180° (mod 360°) to 1e-9.
/// ω = 0 (and π/Ts for discrete loops) counts as a phase crossover when L is real and negative there.
/// @throws InputError "allmargin: the model must be SISO (1 input, 1 output), not PxM"
AllMargins allmargin(const StateSpace& loop);

/// The margins MATLAB's margin reports: of all phase crossovers the one whose Gm is closest to 1
/// (smallest |log Gm|, the least gain change to instability), of all gain crossovers the one with the
/// smallest |Pm|. The ee447 7.8 loop 100·500(s + 1)/((s + 10)(s + 0.1)(s + 25)(s + 20)) gives
/// Gm = 0.896 (-0.95 dB) at 30.09 rad/s and Pm = -3.44° at 31.62 rad/s (its closed loop is unstable).
/// @throws InputError "margin: the model must be SISO (1 input, 1 output), not PxM"
Margins margin(const StateSpace& loop);

/// MATLAB's [Gm, Pm, Wcg, Wcp] = margin(mag, phase, w): the same margins read from response data
/// (e.g. [mag, phase, w] = bode(L), or measurements), crossings interpolated linearly in log10(ω) with
/// the gain in dB and the phase in degrees; only as accurate as the grid resolves the crossings.
/// Pm is wrapped into (-180, 180]; Gm = Inf, Wcg = NaN without a phase crossover, Pm = Inf, Wcp = NaN
/// without a gain crossover.
/// @param magnitude  N absolute gains (not dB), > 0
/// @param phase      N phases in degrees (unwrapped, as bode returns them)
/// @param w          N increasing frequencies >= 0, rad/s
/// @throws InputError "margin: mag, phase and w must have the same number of points (...)",
///         "margin: the data needs at least 2 frequencies", "margin: mag, phase and w must be finite (no NaN or Inf)",
///         "margin: mag must be positive (an absolute gain, not dB)", "margin: w must be increasing"
Margins margin(const Eigen::Ref<const Eigen::VectorXd>& magnitude, const Eigen::Ref<const Eigen::VectorXd>& phase,
               const Eigen::Ref<const Eigen::VectorXd>& w);
/// Whether the negative unity feedback loop around the SISO (or square) loop L is stable:
/// 1, 0, or NaN when it cannot be decided (see AllMargins::stable).
double closed_loop_stable(const StateSpace& loop);

}  // namespace ctl
