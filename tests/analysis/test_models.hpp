// tests/analysis/test_models.hpp — small builders shared by the analysis tests.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <initializer_list>

#include "support/reference.hpp"

namespace ctl::test {

inline Eigen::MatrixXd mat(std::initializer_list<std::initializer_list<double>> rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index i = 0;
  for (const auto& r : rows) {
    Eigen::Index j = 0;
    for (double x : r) m(i, j++) = x;
    ++i;
  }
  return m;
}

/// The model whose matrices the reference file holds as PREFIXa, PREFIXb, PREFIXc, PREFIXd.
inline StateSpace reference_model(const Reference& ref, const std::string& prefix, double ts = kContinuous) {
  return StateSpace(ref.real(prefix + "a"), ref.real(prefix + "b"), ref.real(prefix + "c"), ref.real(prefix + "d"),
                    ts);
}

/// Seed: state-space homework 4, problem 3. G = (12 s + 59)/(s² + 6 s + 8), eigenvalues -2 and -4.
inline StateSpace homework_plant() {
  return StateSpace(mat({{-5, -1}, {3, -1}}), mat({{2}, {5}}), mat({{1, 2}}), mat({{0}}));
}

}  // namespace ctl::test
