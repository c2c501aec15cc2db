// lang/numeric/dense.hpp — the dense factorizations behind eig, svd-based rank/pinv/null and inv, through
// the same LAPACK drivers Octave uses (dsyev, dgeev, dgesvd), so that eigenvector and singular-vector
// signs agree with Octave's output.
#pragma once

#include <Eigen/Core>

namespace ctl::lang::numeric {

struct EigenDecomposition {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;  // columns of unit 2-norm; empty when not requested
};

/// Eigenvalues (ascending) and orthonormal eigenvectors of a symmetric matrix (LAPACK dsyev).
/// @throws NumericError "eig: the symmetric QR algorithm did not converge"
EigenDecomposition symmetric_eig(const Eigen::MatrixXd& a, bool with_vectors);

/// Eigenvalues and right eigenvectors of a general real matrix (LAPACK dgeev, balanced), each vector
/// of unit 2-norm with its largest component real, as LAPACK normalizes them.
/// @throws NumericError "eig: the QR algorithm did not converge"
EigenDecomposition general_eig(const Eigen::MatrixXd& a, bool with_vectors);

struct SingularValueDecomposition {
  Eigen::MatrixXd u;       // m × m
  Eigen::VectorXd s;       // min(m, n), descending
  Eigen::MatrixXd v;       // n × n (not transposed)
};

/// Full SVD a = u · diag(s) · vᵀ (LAPACK dgesvd).
/// @throws NumericError "svd: the QR iteration did not converge"
SingularValueDecomposition svd(const Eigen::MatrixXd& a);

}  // namespace ctl::lang::numeric
