// include/ctl/analysis/staircase.hpp — controllability and observability staircase forms, the
// orthogonal reductions behind minreal and the controllability/observability ranks.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ctl {

/// Controllability staircase form of (A, B, C) by an orthogonal Q (Qᵀ Q = I), controllable part first:
///     Qᵀ A Q = [A_c  A_12]     Qᵀ B = [B_c]     C Q = [C_c  C_nc]
///              [ 0   A_nc]            [ 0 ]
/// with (A_c, B_c) controllable, A_c of size controllable_states, and A_c itself block upper
/// Hessenberg (block sizes in block_sizes). The eigenvalues of A_nc are the uncontrollable modes.
/// Algorithm: successive SVD row compressions of B and of the sub-diagonal blocks of A (Varga 1981,
/// "Numerically stable algorithm for standard controllability form determination"; the idea of
/// SLICOT TB01UD), backward stable, no powers of A.
struct StaircaseForm {
  Eigen::MatrixXd a;   // Qᵀ A Q, n × n
  Eigen::MatrixXd b;   // Qᵀ B, n × m (rows below controllable_states exactly zero)
  Eigen::MatrixXd c;   // C Q, p × n
  Eigen::MatrixXd q;   // the orthogonal transformation, n × n
  Eigen::Index controllable_states = 0;
  std::vector<Eigen::Index> block_sizes;  // ranks of the successive compressions; they sum to controllable_states
};

/// The tolerance used when none is given: a singular value σ counts as zero when
/// σ ≤ n·eps·max(‖A‖₁, ‖B‖₁), as MATLAB's ctrbf.
double default_staircase_tolerance(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                   const Eigen::Ref<const Eigen::MatrixXd>& b);

/// @param a    n × n
/// @param b    n × m
/// @param c    p × n (may have 0 rows)
/// @param tol  absolute threshold on singular values; negative means default_staircase_tolerance
/// @throws ctl::InputError "ctrbf: A must be square, not 2x3", "ctrbf: B must have 2 rows like A, not 3x1",
///                         "ctrbf: C must have 2 columns like A, not 1x3",
///                         "ctrbf: matrices must be finite (no NaN or Inf)"
StaircaseForm controllability_staircase(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                        const Eigen::Ref<const Eigen::MatrixXd>& b,
                                        const Eigen::Ref<const Eigen::MatrixXd>& c, double tol = -1.0);

/// MATLAB's [Abar, Bbar, Cbar, T, k] = ctrbf(A, B, C) and obsvf(A, B, C).
struct StaircaseDecomposition {
  Eigen::MatrixXd a, b, c;  // Abar = T A Tᵀ, Bbar = T B, Cbar = C Tᵀ
  Eigen::MatrixXd t;        // orthogonal, n × n
  Eigen::VectorXi k;        // n entries: the block sizes of the staircase, then zeros; sum(k) is
                            // the number of controllable (ctrbf) or observable (obsvf) states
};

/// Controllability staircase in MATLAB's layout, uncontrollable part first:
///     Abar = [A_nc  0 ]    Bbar = [ 0 ]    Cbar = [C_nc  C_c]
///            [A_21 A_c]           [B_c]
/// with (A_c, B_c) controllable. The same reduction as controllability_staircase with the blocks
/// swapped; the entries inside A_c may differ from MATLAB's by the choice of orthogonal bases.
/// @param tol  as controllability_staircase (negative: n·eps·max(‖A‖₁, ‖B‖₁))
/// @throws ctl::InputError as controllability_staircase, naming "ctrbf"
StaircaseDecomposition ctrbf(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                             const Eigen::Ref<const Eigen::MatrixXd>& c, double tol = -1.0);

/// Observability staircase in MATLAB's layout, unobservable part first:
///     Abar = [A_no A_12]    Bbar = [B_no]    Cbar = [0  C_o]
///            [ 0   A_o ]           [B_o ]
/// computed as ctrbf of the dual (Aᵀ, Cᵀ, Bᵀ).
/// @param tol  negative means n·eps·max(‖A‖∞, ‖C‖∞)
/// @throws ctl::InputError "obsvf: A must be square, not 2x3", "obsvf: C must have 2 columns like A,
///                         not 1x3", "obsvf: B must have 2 rows like A, not 3x1",
///                         "obsvf: matrices must be finite (no NaN or Inf)"
StaircaseDecomposition obsvf(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                             const Eigen::Ref<const Eigen::MatrixXd>& c, double tol = -1.0);

}  // namespace ctl
