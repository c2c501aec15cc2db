// src/freq/imaginary_axis.hpp — eigenvalue problems whose imaginary-axis eigenvalues are the
// frequencies where a frequency response meets a level (internal to ctl_freq).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace ctl::detail {

struct Realization {
  Eigen::MatrixXd a, b, c, d;
};

/// Frequencies ω >= 0 where γ is a singular value of G(jω) = C (jωI - A)⁻¹ B + D: the imaginary-axis
/// eigenvalues jω of the Hamiltonian (Boyd, Balakrishnan & Kabamba 1989; Bruinsma & Steinbuch 1990)
///   H(γ) = [A - B R⁻¹ D'C, -γ B R⁻¹ B'; γ C' S⁻¹ C, -A' + C' D R⁻¹ B'],  R = D'D - γ²I, S = DD' - γ²I.
/// An eigenvalue counts as imaginary when |Re λ| <= tolerance · max(1, |λ|).
/// @return nullopt when R or S is singular (γ is a singular value of D)
std::optional<std::vector<double>> singular_value_crossings(const Realization& g, double gamma, double tolerance);

/// Frequencies ω > 0 where the SISO response G(jω) is real: zeros of G(s) - G(-s), the finite
/// eigenvalues of the system pencil of (diag(A, -A), [B; B], [C C], 0) on the positive imaginary axis.
std::vector<double> real_response_frequencies(const Realization& g, double tolerance);

/// The continuous model G̃(s) = G(z) at z = (1 + s)/(1 - s) (bilinear map of the unit circle onto the
/// imaginary axis: e^{jθ} ↔ j tan(θ/2)). @return nullopt when A has an eigenvalue at -1.
std::optional<Realization> bilinear_to_continuous(const Realization& g);

/// θ = 2 atan(ω̃): the discrete angle (rad/sample) that the bilinear map sends to ω̃.
inline double bilinear_angle(double w) { return 2.0 * std::atan(w); }

}  // namespace ctl::detail
