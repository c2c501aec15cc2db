#include "support/reference.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace ctl::test {
namespace {

double parse_number(const std::string& token) {
  if (token == "Inf") return std::numeric_limits<double>::infinity();
  if (token == "-Inf") return -std::numeric_limits<double>::infinity();
  if (token == "NaN" || token == "-NaN") return std::numeric_limits<double>::quiet_NaN();
  return std::stod(token);
}

}  // namespace

std::string reference_path(const std::string& relative_path) {
  return std::string(CTL_REFERENCE_DIR) + "/" + relative_path;
}

Reference::Reference(const std::string& relative_path) {
  const std::string path = reference_path(relative_path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("reference file not found: " + path);
  std::string name, kind;
  long rows = 0, cols = 0;
  while (in >> name >> rows >> cols >> kind) {
    std::string token;
    if (kind == "complex") {
      Eigen::MatrixXcd m(rows, cols);
      for (long i = 0; i < rows; ++i)
        for (long j = 0; j < cols; ++j) {
          std::string re, im;
          in >> re >> im;
          m(i, j) = {parse_number(re), parse_number(im)};
        }
      complex_[name] = m;
    } else {
      Eigen::MatrixXd m(rows, cols);
      for (long i = 0; i < rows; ++i)
        for (long j = 0; j < cols; ++j) {
          in >> token;
          m(i, j) = parse_number(token);
        }
      real_[name] = m;
    }
    if (!in) throw std::runtime_error("malformed reference block '" + name + "' in " + path);
  }
}

const Eigen::MatrixXd& Reference::real(const std::string& name) const {
  auto it = real_.find(name);
  if (it == real_.end()) throw std::runtime_error("no real reference value named " + name);
  return it->second;
}

const Eigen::MatrixXcd& Reference::complex(const std::string& name) const {
  auto it = complex_.find(name);
  if (it != complex_.end()) return it->second;
  auto r = real_.find(name);
  if (r == real_.end()) throw std::runtime_error("no reference value named " + name);
  // A complex vector whose imaginary parts are all zero is written by Octave as real.
  auto& slot = const_cast<std::map<std::string, Eigen::MatrixXcd>&>(complex_)[name];
  slot = r->second.cast<std::complex<double>>();
  return slot;
}

double Reference::scalar(const std::string& name) const {
  const auto& m = real(name);
  if (m.size() != 1) throw std::runtime_error("reference value " + name + " is not a scalar");
  return m(0, 0);
}

Eigen::VectorXd Reference::vector(const std::string& name) const {
  const auto& m = real(name);
  return Eigen::Map<const Eigen::VectorXd>(m.data(), m.size());
}

}  // namespace ctl::test
