// include/ctl/core/matrix_exponential.hpp — the matrix exponential and the sampled-input integrals
// built on it (zero- and first-order hold), the exact discretization used by time responses and c2d.
#pragma once

#include <Eigen/Core>

namespace ctl {

/// e^A = Σ A^k / k! for a square matrix A, by Padé scaling and squaring: choose the lowest Padé degree
/// m ∈ {3, 5, 7, 9, 13} whose backward error bound θ_m holds for ‖A‖₁ (after scaling A by 2^-s for
/// m = 13), evaluate r_m(A) = q_m(A)⁻¹ p_m(A) by one LU solve, then square s times.
/// Backward stable to unit roundoff in exact arithmetic of the Padé approximant.
/// Reference: N. J. Higham, "The scaling and squaring method for the matrix exponential revisited",
/// SIAM J. Matrix Anal. Appl. 26(4), 2005, Algorithm 2.3.
/// @param a  n × n, finite
/// @return   n × n
/// @throws InputError "expm: matrix must be square, not 2x3"
/// @throws InputError "expm: matrix must be finite (no NaN or Inf)"
Eigen::MatrixXd expm(const Eigen::Ref<const Eigen::MatrixXd>& a);

/// Exact discretization of x' = A x + B u over one step of length h with u constant on the step:
///   x(h) = Φ x(0) + Γ u,  Φ = e^{Ah},  Γ = ∫₀ʰ e^{Aσ} dσ B.
struct ZohIntegrals {
  Eigen::MatrixXd phi;    // n × n
  Eigen::MatrixXd gamma;  // n × m
};

/// Φ and Γ from one exponential of the augmented matrix (Van Loan 1978):
///   exp([A B; 0 0] h) = [Φ Γ; 0 I].
/// Works for singular A (integrators), where the closed form A⁻¹(Φ - I)B does not exist.
/// Reference: C. F. Van Loan, "Computing integrals involving the matrix exponential",
/// IEEE Trans. Automat. Control 23(3), 1978.
/// @param a  n × n;  b  n × m;  h  step length, finite and >= 0
/// @throws InputError "zoh_integrals: ..." when sizes disagree or h is negative or not finite
ZohIntegrals zoh_integrals(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                           double h);

/// Exact discretization over one step with u linear on the step (first-order hold), u(σ) = u₀ + (u₁ - u₀) σ/h:
///   x(h) = Φ x(0) + Γ₀ u₀ + Γ₁ (u₁ - u₀),
///   Γ₀ = ∫₀ʰ e^{Aσ} dσ B,  Γ₁ = (1/h) ∫₀ʰ e^{Aσ} (h - σ) dσ B.
struct FohIntegrals {
  Eigen::MatrixXd phi;     // n × n
  Eigen::MatrixXd gamma0;  // n × m
  Eigen::MatrixXd gamma1;  // n × m
};

/// Φ, Γ₀, Γ₁ from one exponential of the augmented matrix (Van Loan 1978):
///   exp([A B 0; 0 0 I; 0 0 0] h) = [Φ Γ₀ hΓ₁; 0 I hI; 0 0 I].
/// @param a  n × n;  b  n × m;  h  step length, finite and > 0
/// @throws InputError "foh_integrals: ..." when sizes disagree or h is not positive and finite
FohIntegrals foh_integrals(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                           double h);

}  // namespace ctl
