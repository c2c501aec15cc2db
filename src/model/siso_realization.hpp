// src/model/siso_realization.hpp — private building blocks of the tf/zpk/ss conversions: realizations
// of one SISO channel and the pole-zero-gain form of one state-space channel.
#pragma once

#include <Eigen/Core>
#include <ctl/core/polynomial.hpp>

namespace ctl::detail {

/// x' = a x + b u, y = c x + d u with n states.
struct SisoRealization {
  Eigen::MatrixXd a;     // n × n
  Eigen::VectorXd b;     // n
  Eigen::RowVectorXd c;  // n
  double d = 0.0;
};

/// Controllable canonical form of num/den (descending powers): a is the companion matrix with first
/// row −den(2:end)/den(1), b = e1, c the remainder of num/den after the feedthrough d, then diagonally
/// balanced (powers of 2, so exact) unless `balanced` is false. Requires deg num <= deg den (checked
/// by the caller).
SisoRealization controllable_canonical(const Polynomial& num, const Polynomial& den, bool balanced = true);

/// Diagonal similarity T = diag(2^k) equalizing the off-diagonal row and column norms of a
/// (Parlett & Reinsch 1969), applied as T⁻¹ a T, T⁻¹ b, c T. Powers of 2 keep it exact.
void balance(Eigen::MatrixXd& a, Eigen::Ref<Eigen::MatrixXd> b, Eigen::Ref<Eigen::MatrixXd> c);

/// k ∏(s − z)/∏(s − p) as a cascade of first- and second-order sections (real modal form for complex
/// pole pairs), which avoids expanding the polynomials. Requires size(z) <= size(p) (checked by the
/// caller); z and p closed under conjugation.
SisoRealization zpk_sections(const Eigen::VectorXcd& zeros, const Eigen::VectorXcd& poles, double gain);

struct SisoZpk {
  Eigen::VectorXcd zeros, poles;
  double gain = 0.0;  // 0 (and no zeros or poles) when the channel is identically zero
};

/// Zeros, poles and gain of c (sI − a)⁻¹ b + d, in the spirit of SLICOT TB04BD: an orthogonal
/// controllability then observability staircase (Householder + Hessenberg) keeps the minimal part of
/// the channel; its poles are the eigenvalues of the reduced a, and its zeros and gain come from
/// deflating the system pencil [sI − a, −b; c, d] one infinite zero at a time (each step is one
/// orthogonal column of the Hessenberg form), ending in the eigenvalues of a − b c / d.
SisoZpk channel_zpk(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                    const Eigen::Ref<const Eigen::RowVectorXd>& c, double d);

/// Series connection u → first → second → y of two SISO realizations.
SisoRealization cascade(const SisoRealization& first, const SisoRealization& second);

}  // namespace ctl::detail
