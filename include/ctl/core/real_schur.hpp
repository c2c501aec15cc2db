// include/ctl/core/real_schur.hpp — the real Schur form through LAPACK dgees, shared by the Lyapunov
// solvers and the block diagonalization.
#pragma once

#include <Eigen/Core>

namespace ctl {

/// A = U T Uᵀ with U orthogonal and T quasi-upper-triangular (1 × 1 and 2 × 2 diagonal blocks, exact
/// zeros below them), unordered.
struct RealSchurForm {
  Eigen::MatrixXd t;
  Eigen::MatrixXd u;
  bool converged = true;  // false when the QR algorithm did not converge (callers name the failure)
};

/// @param a square and finite (callers check); n = 0 gives empty factors
RealSchurForm real_schur(const Eigen::Ref<const Eigen::MatrixXd>& a);

}  // namespace ctl
