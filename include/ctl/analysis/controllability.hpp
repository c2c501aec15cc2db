// include/ctl/analysis/controllability.hpp — controllability and observability matrices and ranks.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>

namespace ctl {

/// Controllability matrix [B  AB  A²B  …  Aⁿ⁻¹B], as MATLAB's ctrb. Meant for display and teaching:
/// its numerical rank is unreliable (powers of A); use controllability_rank to decide.
/// @param a  n × n
/// @param b  n × m
/// @return   n × (n·m)
/// @throws ctl::InputError "ctrb: A must be square, not 2x3", "ctrb: B must have 2 rows like A, not 3x1",
///                         "ctrb: A and B must be finite (no NaN or Inf)"
Eigen::MatrixXd ctrb(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b);
/// ctrb(sys.a(), sys.b()).
Eigen::MatrixXd ctrb(const StateSpace& sys);

/// Observability matrix [C; CA; CA²; …; CAⁿ⁻¹], as MATLAB's obsv.
/// @param a  n × n
/// @param c  p × n
/// @return   (n·p) × n
/// @throws ctl::InputError "obsv: A must be square, not 2x3", "obsv: C must have 2 columns like A, not 1x3",
///                         "obsv: A and C must be finite (no NaN or Inf)"
Eigen::MatrixXd obsv(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& c);
/// obsv(sys.a(), sys.c()).
Eigen::MatrixXd obsv(const StateSpace& sys);

/// Dimension of the controllable subspace of (A, B), from the controllability staircase form
/// (orthogonal, no powers of A; see staircase.hpp). Equals rank(ctrb(A, B)) in exact arithmetic.
/// @param tol  threshold on singular values; negative means n·eps·max(‖A‖₁, ‖B‖₁), as MATLAB's ctrbf
/// @throws ctl::InputError as ctrb, naming "ctrb"
Eigen::Index controllability_rank(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                  const Eigen::Ref<const Eigen::MatrixXd>& b, double tol = -1.0);

/// Dimension of the observable subspace of (A, C): controllability_rank(Aᵀ, Cᵀ, tol), the default
/// tolerance being n·eps·max(‖A‖∞, ‖C‖∞).
/// @throws ctl::InputError as obsv, naming "obsv"
Eigen::Index observability_rank(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                const Eigen::Ref<const Eigen::MatrixXd>& c, double tol = -1.0);

/// controllability_rank(A, B) == n and observability_rank(A, C) == n respectively.
bool is_controllable(const StateSpace& sys);
bool is_observable(const StateSpace& sys);

}  // namespace ctl
