// include/ctl/freq/frequency_grid.hpp — the automatic frequency vector of bode, nyquist, sigma, ...
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>

namespace ctl {

/// Frequencies (rad/s, increasing, > 0) that resolve the response of sys: logarithmically spaced from
/// two decades below the smallest to two decades above the largest natural frequency |λ| of the poles
/// and of the SISO channels' zeros (decade-aligned, as Octave's 0.01 to 100 rad/s for 1/(s + 1)) (discrete models: λ = ln(z)/Ts, and the grid ends exactly at the Nyquist
/// frequency π/Ts), refined around every lightly damped pole or zero (points spaced by a fraction of
/// ζ ωn across the peak, plus ωn√(1-2ζ²) and ωn themselves), and dense enough that a transport delay
/// turns the phase by less than 20° between points. Models without dynamics get 0.1 to 10 rad/s.
/// @param points_per_decade density of the logarithmic part (>= 2)
/// @throws InputError "frequency grid: points_per_decade must be at least 2"
Eigen::VectorXd frequency_grid(const StateSpace& sys, int points_per_decade = 60);

/// The natural frequencies used by frequency_grid: |λ| of the poles and SISO-channel zeros (continuous
/// equivalents for discrete models), each paired with its damping ratio, as columns [ωn, ζ].
Eigen::MatrixXd natural_frequencies(const StateSpace& sys);

}  // namespace ctl
