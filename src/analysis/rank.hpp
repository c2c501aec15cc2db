// src/analysis/rank.hpp — private to ctl_analysis: numerical rank by singular values.
#pragma once

#include <Eigen/Core>
#include <ctl/core/dense.hpp>

namespace ctl::analysis_detail {

/// Number of singular values of m above tol (0 for an empty matrix).
inline Eigen::Index numerical_rank(const Eigen::Ref<const Eigen::MatrixXd>& m, double tol) {
  if (m.size() == 0) return 0;
  return (singular_values(m).array() > tol).count();
}

}  // namespace ctl::analysis_detail
