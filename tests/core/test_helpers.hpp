// tests/core/test_helpers.hpp — comparisons shared by the core and model tests: root sets compared
// independently of their order, and error messages pinned exactly.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <complex>
#include <string>
#include <vector>

namespace ctl::test {

/// Sorts by real part, then imaginary part, with a tolerance so that conjugate pairs sort stably.
inline std::vector<std::complex<double>> sorted(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(), [](auto a, auto b) {
    if (std::abs(a.real() - b.real()) > 1e-6 * std::max(1.0, std::abs(a.real()))) return a.real() < b.real();
    return a.imag() < b.imag();
  });
  return s;
}

/// Each value of `actual` matches one of `expected` within tol · max(1, |expected|), as multisets.
inline ::testing::AssertionResult same_roots(const Eigen::VectorXcd& actual, const Eigen::VectorXcd& expected,
                                             double tol = 1e-9) {
  if (actual.size() != expected.size())
    return ::testing::AssertionFailure() << "sizes differ: " << actual.size() << " vs " << expected.size();
  std::vector<bool> used(expected.size(), false);
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    Eigen::Index best = -1;
    double best_d = 1e300;
    for (Eigen::Index j = 0; j < expected.size(); ++j) {
      if (used[j]) continue;
      const double d = std::abs(actual(i) - expected(j));
      if (d < best_d) best_d = d, best = j;
    }
    if (best_d > tol * std::max(1.0, std::abs(expected(best))))
      return ::testing::AssertionFailure() << "value " << actual(i) << " has no match (nearest " << expected(best)
                                           << ")";
    used[best] = true;
  }
  return ::testing::AssertionSuccess();
}

inline Eigen::VectorXcd complex_of(const Eigen::VectorXd& v) { return v.cast<std::complex<double>>(); }

/// Elementwise closeness relative to max(1, |expected|).
template <typename A, typename B>
::testing::AssertionResult near(const A& actual, const B& expected, double tol = 1e-10) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "sizes differ: " << actual.rows() << "x" << actual.cols() << " vs "
                                         << expected.rows() << "x" << expected.cols();
  for (Eigen::Index i = 0; i < actual.rows(); ++i)
    for (Eigen::Index j = 0; j < actual.cols(); ++j) {
      const double scale = std::max(1.0, static_cast<double>(std::abs(expected(i, j))));
      if (std::abs(actual(i, j) - expected(i, j)) > tol * scale)
        return ::testing::AssertionFailure() << "entry (" << i << "," << j << "): " << actual(i, j) << " vs "
                                             << expected(i, j);
    }
  return ::testing::AssertionSuccess();
}

}  // namespace ctl::test

/// Expects `statement` to throw `type` with exactly `message`.
#define CTL_EXPECT_ERROR(statement, type, message)                                  \
  do {                                                                              \
    try {                                                                           \
      statement;                                                                    \
      ADD_FAILURE() << "expected " #type " with message: " << (message);            \
    } catch (const type& error) {                                                   \
      EXPECT_STREQ(error.what(), message);                                          \
    } catch (const std::exception& other) {                                         \
      ADD_FAILURE() << "wrong exception type, message: " << other.what();           \
    }                                                                               \
  } while (false)
