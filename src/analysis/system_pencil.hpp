// src/analysis/system_pencil.hpp — private to ctl_analysis: invariant zeros of (A, B, C, D) through
// the system pencil, shared by zero, dcgain and minreal.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <string_view>

namespace ctl::analysis_detail {

struct PencilZeros {
  Eigen::VectorXcd zeros;
  Eigen::Index normal_rank_of_d = 0;  // normal rank of the transfer matrix (0 means G ≡ 0)
};

/// See ctl::zero for the algorithm; errors name `function`.
PencilZeros system_zeros(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                         const Eigen::Ref<const Eigen::MatrixXd>& c, const Eigen::Ref<const Eigen::MatrixXd>& d,
                         std::string_view function);

/// k in G(s) = k·∏(s − zᵢ)/∏(s − pᵢ) for a SISO model with all its poles and invariant zeros given.
double siso_gain(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXcd>& poles,
                 const Eigen::Ref<const Eigen::VectorXcd>& zeros);

}  // namespace ctl::analysis_detail
