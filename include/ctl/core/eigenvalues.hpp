// include/ctl/core/eigenvalues.hpp — eigenvalues of a matrix and finite generalized eigenvalues of a
// pencil, through LAPACK (dgeev with balancing, dggev), the way MATLAB's eig computes them.
#pragma once

#include <Eigen/Core>

namespace ctl {

/// Eigenvalues of the square matrix a (n × n), balanced first (LAPACK dgeev, which permutes and scales
/// as dgebal does), as MATLAB's eig(A). Complex eigenvalues come in conjugate pairs.
/// @throws InputError   "eig: matrix must be square, not RxC" or "eig: matrix must be finite (no NaN or Inf)"
/// @throws NumericError "eig: the QR algorithm did not converge"
Eigen::VectorXcd eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& a);

/// Finite generalized eigenvalues λ of the square pencil a - λ b (both n × n): the λ with
/// det(a - λ b) = 0. Computed by the QZ algorithm (LAPACK dggev) on the pencil after scaling a and b to
/// unit norm; an eigenvalue α/β is dropped as infinite when |β| <= tolerance · |α| or β = 0.
/// Meant for system pencils [A - sI, B; C, D] (transmission zeros), where b = diag(I, 0).
/// Caveat: an infinite eigenvalue of high multiplicity (a large relative degree) may be perturbed by
/// eps^(1/k) and survive the test; reduce the pencil structurally first when that matters.
/// @param tolerance relative threshold on |β|/|α|; the default 1e-10 suits scaled system pencils
/// @throws InputError   "eig: pencil matrices must be square and of the same size"
/// @throws NumericError "eig: the QZ algorithm did not converge"
Eigen::VectorXcd finite_generalized_eigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                                const Eigen::Ref<const Eigen::MatrixXd>& b,
                                                double tolerance = 1e-10);

}  // namespace ctl
