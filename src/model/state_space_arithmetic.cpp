// Algebra of state-space models: sums and products are parallel and series connections (see
// state_space_connections.cpp); the inverse works on the delay-free part around internal delays.
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <ctl/model/arithmetic.hpp>
#include <ctl/model/connections.hpp>
#include <limits>
#include <string>

#include "blocks.hpp"
#include "lft.hpp"

namespace ctl {
namespace {

using detail::Lft;
using Eigen::Index;
using Eigen::MatrixXd;

std::string size_text(const StateSpace& a) { return std::to_string(a.outputs()) + "x" + std::to_string(a.inputs()); }

bool is_scalar(const StateSpace& a) { return a.inputs() == 1 && a.outputs() == 1; }

// k · a: scales the outputs (C, D and D12) so states and delays are untouched.
StateSpace scale_outputs(const StateSpace& a, double k) {
  Lft l = detail::to_lft(a);
  l.c.topRows(l.p) *= k;
  l.d.topRows(l.p) *= k;
  return detail::to_state_space(l);
}

// A 1 × 1 model repeated on the diagonal, for MATLAB's scalar expansion in products.
StateSpace diagonal_copies(const StateSpace& a, Index copies) {
  StateSpace result = a;
  for (Index i = 1; i < copies; ++i) result = append(result, a);
  return result;
}

// A 1 × 1 model summed into every channel of a rows × cols model: ones(rows,1) · a · ones(1,cols).
StateSpace broadcast(const StateSpace& a, Index rows, Index cols, const std::string& function) {
  const StateSpace left = StateSpace::gain(MatrixXd::Ones(rows, 1), a.ts());
  const StateSpace right = StateSpace::gain(MatrixXd::Ones(1, cols), a.ts());
  return detail::multiply(detail::multiply(left, a, function), right, function);
}

StateSpace sum(const StateSpace& a, const StateSpace& b, const std::string& function) {
  if (a.outputs() == b.outputs() && a.inputs() == b.inputs()) return detail::add(a, b, function);
  if (is_scalar(a)) return detail::add(broadcast(a, b.outputs(), b.inputs(), function), b, function);
  if (is_scalar(b)) return detail::add(a, broadcast(b, a.outputs(), a.inputs(), function), function);
  throw InputError(function + ": models must have the same size (" + size_text(a) + " and " + size_text(b) + ")");
}

StateSpace product(const StateSpace& a, const StateSpace& b, const std::string& function) {
  if (a.inputs() == b.outputs()) return detail::multiply(a, b, function);
  if (is_scalar(a)) {
    if (a.is_static()) {
      common_sample_time(function, a.ts(), true, b.ts(), b.is_static());
      return scale_outputs(b, a.d()(0, 0));
    }
    return detail::multiply(diagonal_copies(a, b.outputs()), b, function);
  }
  if (is_scalar(b)) {
    if (b.is_static()) {
      common_sample_time(function, a.ts(), a.is_static(), b.ts(), true);
      return scale_outputs(a, b.d()(0, 0));
    }
    return detail::multiply(a, diagonal_copies(b, a.inputs()), function);
  }
  throw InputError(function + ": left operand has " + std::to_string(a.inputs()) + " inputs but right operand has " +
                   std::to_string(b.outputs()) + " outputs");
}

StateSpace inverse(const StateSpace& a, const std::string& function) {
  require(a.inputs() == a.outputs(), function, "model must be square to be inverted, not " + size_text(a));
  const bool io_delay = (a.input_delay().size() > 0 && a.input_delay().maxCoeff() > 0) ||
                        (a.output_delay().size() > 0 && a.output_delay().maxCoeff() > 0);
  require(!io_delay, function,
          "cannot invert a model with input or output delays (the inverse would need a negative delay)");
  const Lft l = detail::to_lft(a);
  const Index m = l.m, k = l.k();
  const LuFactorization<double> lu(l.d.topLeftCorner(m, m));
  if (m > 0 && !(lu.rcond() > 10.0 * std::numeric_limits<double>::epsilon()))
    throw NumericError(function + ": D is singular, so the inverse is not proper");
  // From y = Cy x + Dyu u + Dyw w solve u = Dyu⁻¹ (y - Cy x - Dyw w) and substitute; the internal
  // channels w, z keep their delays.
  const MatrixXd bu = l.b.leftCols(m), bw = l.b.rightCols(k), cy = l.c.topRows(m), cz = l.c.bottomRows(k);
  const MatrixXd dyw = l.d.topRightCorner(m, k), dzu = l.d.bottomLeftCorner(k, m), dzw = l.d.bottomRightCorner(k, k);
  const MatrixXd di_cy = lu.solve(cy), di_dyw = lu.solve(dyw);
  const MatrixXd di = lu.inverse();
  Lft r = l;
  r.a = l.a - bu * di_cy;
  r.b = detail::hcat(bu * di, bw - bu * di_dyw);
  r.c = detail::vcat(-di_cy, cz - dzu * di_cy);
  r.d = detail::block2(di, -di_dyw, dzu * di, dzw - dzu * di_dyw);
  return detail::to_state_space(r);
}

}  // namespace

StateSpace operator+(const StateSpace& a, const StateSpace& b) { return sum(a, b, "plus"); }
StateSpace operator-(const StateSpace& a, const StateSpace& b) { return sum(a, scale_outputs(b, -1.0), "minus"); }
StateSpace operator-(const StateSpace& a) { return scale_outputs(a, -1.0); }
StateSpace operator*(const StateSpace& a, const StateSpace& b) { return product(a, b, "mtimes"); }
StateSpace operator*(double k, const StateSpace& a) { return scale_outputs(a, k); }
StateSpace operator*(const StateSpace& a, double k) { return scale_outputs(a, k); }
StateSpace operator/(const StateSpace& a, const StateSpace& b) {
  return product(a, inverse(b, "mrdivide"), "mrdivide");
}

StateSpace inv(const StateSpace& a) { return inverse(a, "inv"); }

StateSpace pow(const StateSpace& a, int k) {
  require(a.inputs() == a.outputs(), "mpower", "model must be square, not " + size_text(a));
  if (k == 0) return StateSpace::gain(MatrixXd::Identity(a.outputs(), a.outputs()), a.ts());
  const StateSpace base = k > 0 ? a : inverse(a, "mpower");
  StateSpace result = base;
  for (int i = 1; i < (k > 0 ? k : -k); ++i) result = detail::multiply(result, base, "mpower");
  return result;
}

}  // namespace ctl
