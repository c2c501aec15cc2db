// tests/analysis/match.hpp — order-independent comparison of eigenvalue sets for the analysis tests.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <complex>
#include <sstream>
#include <vector>

namespace ctl::test {

inline std::string describe(const Eigen::VectorXcd& v) {
  std::ostringstream out;
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v(i);
  out << "]";
  return out.str();
}

/// True when `actual` and `expected` hold the same values with multiplicity, each pair within
/// tol·max(1, |expected|): greedy matching of each expected value to its nearest unused actual one
/// (enough for the well-separated sets of these tests).
inline ::testing::AssertionResult SameSet(const Eigen::VectorXcd& actual, const Eigen::VectorXcd& expected,
                                          double tol) {
  if (actual.size() != expected.size())
    return ::testing::AssertionFailure() << "sizes differ: " << actual.size() << " vs " << expected.size()
                                         << "\n  actual   " << describe(actual) << "\n  expected " << describe(expected);
  std::vector<bool> used(static_cast<size_t>(actual.size()), false);
  for (Eigen::Index i = 0; i < expected.size(); ++i) {
    Eigen::Index best = -1;
    double best_distance = 0.0;
    for (Eigen::Index j = 0; j < actual.size(); ++j) {
      if (used[static_cast<size_t>(j)]) continue;
      const double distance = std::abs(actual(j) - expected(i));
      if (best < 0 || distance < best_distance) {
        best = j;
        best_distance = distance;
      }
    }
    if (best_distance > tol * std::max(1.0, std::abs(expected(i))))
      return ::testing::AssertionFailure() << "no match for " << expected(i) << " (nearest off by " << best_distance
                                           << ")\n  actual   " << describe(actual) << "\n  expected "
                                           << describe(expected);
    used[static_cast<size_t>(best)] = true;
  }
  return ::testing::AssertionSuccess();
}

inline Eigen::VectorXcd complex_vector(std::initializer_list<std::complex<double>> values) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const auto& x : values) v(i++) = x;
  return v;
}

/// Pins an exception's type and exact message.
#define CTL_EXPECT_ERROR(statement, error_type, message)                   \
  do {                                                                      \
    try {                                                                   \
      statement;                                                            \
      ADD_FAILURE() << "expected " #error_type ": " << (message);           \
    } catch (const error_type& e) {                                         \
      EXPECT_EQ(std::string(e.what()), std::string(message));               \
    }                                                                       \
  } while (0)

}  // namespace ctl::test

#include "support/reference.hpp"

namespace ctl::test {

/// A reference value of any shape as a complex column vector (empty for 0 × 0).
inline Eigen::VectorXcd complex_column(const Reference& ref, const std::string& name) {
  const Eigen::MatrixXcd& m = ref.complex(name);
  return Eigen::Map<const Eigen::VectorXcd>(m.data(), m.size());
}

}  // namespace ctl::test
