// include/ctl/core/lyapunov.hpp — Lyapunov equations, the building block of Gramians and H2 norms.
#pragma once

#include <Eigen/Core>

namespace ctl {

/// X solving the continuous Lyapunov equation A X + X A' + Q = 0, as MATLAB's lyap(A, Q).
/// Bartels–Stewart (1972): real Schur form A = U T U' (LAPACK dgees), the quasi-triangular Sylvester
/// equation T Y + Y T' = -U' Q U (LAPACK dtrsyl), X = U Y U'. Symmetric Q gives a symmetric X.
/// @param a n × n;  @param q n × n
/// @throws InputError   "lyap: A must be square, not RxC", "lyap: Q must be NxN like A, not RxC",
///                      "lyap: A and Q must be finite (no NaN or Inf)"
/// @throws NumericError "lyap: the equation is singular (A has eigenvalues λi + λj = 0)" and
///                      "lyap: residual too large (…)" when the computed X fails the residual check
///                      ‖AX + XA' + Q‖ <= 1e-8 (2‖A‖‖X‖ + ‖Q‖)
Eigen::MatrixXd lyap(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& q);

/// X solving the discrete Lyapunov (Stein) equation A X A' - X + Q = 0, as MATLAB's dlyap(A, Q).
/// Complex Schur form A = U T U* (Kitagawa 1977; Barraud 1977), then Y of T Y T* - Y + U* Q U = 0 column
/// by column from the last: (conj(t_jj) T - I) y_j = -q̃_j - T Σ_{l>j} y_l conj(t_jl); X = Re(U Y U*).
/// @throws InputError   "dlyap: ..." as lyap
/// @throws NumericError "dlyap: the equation is singular (A has eigenvalues λi λj = 1)" and
///                      "dlyap: residual too large (…)" (‖AXA' - X + Q‖ <= 1e-8 (‖A‖²‖X‖ + ‖X‖ + ‖Q‖))
Eigen::MatrixXd dlyap(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& q);

}  // namespace ctl
