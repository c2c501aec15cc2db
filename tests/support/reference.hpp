// tests/support/reference.hpp — reads reference data written by GNU Octave (tests/reference/*.m,
// through tests/reference/write_reference.m) so that CI never needs Octave.
//
// File format, one block per named value:
//   name rows cols real|complex
//   then rows lines of cols numbers (complex: re im pairs), printed with %.17g.
// Inf, -Inf and NaN are written as Inf, -Inf, NaN.
#pragma once

#include <Eigen/Core>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

namespace ctl::test {

/// CTL_REFERENCE_DIR/<relative_path>: the committed file, e.g. "lang/format_display.txt".
std::string reference_path(const std::string& relative_path);

class Reference {
 public:
  /// Loads CTL_REFERENCE_DIR/<relative_path>, e.g. "model/conversions.txt".
  explicit Reference(const std::string& relative_path);
  const Eigen::MatrixXd& real(const std::string& name) const;
  const Eigen::MatrixXcd& complex(const std::string& name) const;
  double scalar(const std::string& name) const;
  Eigen::VectorXd vector(const std::string& name) const;  // any shape, flattened column-major
  bool has(const std::string& name) const { return real_.count(name) || complex_.count(name); }

 private:
  std::map<std::string, Eigen::MatrixXd> real_;
  std::map<std::string, Eigen::MatrixXcd> complex_;
};

}  // namespace ctl::test
