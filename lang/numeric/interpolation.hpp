// lang/numeric/interpolation.hpp — 1-D interpolation, trapezoidal integration and polynomial fitting
// for the builtins interp1, trapz and polyfit. Polynomials use descending powers, as MATLAB.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace ctl::lang::numeric {

enum class InterpolationMethod { Linear, Nearest, Previous, Next, Spline, Pchip };

/// Parses "linear", "nearest", "previous", "next", "spline", "pchip" / "cubic" (case-insensitive).
/// @throws ctl::InputError "interp1: unknown method 'NAME'"
InterpolationMethod interpolation_method(const std::string& name);

/// Values at xi of the function sampled as y(k) at x(k), for each column of y (y has x.size() rows).
/// x must be strictly monotonic (increasing or decreasing) with at least two points.
/// Outside [min x, max x] the result is `extrapolation` when given (NaN by default), or the end
/// pieces continued when `extrapolate` is set.
/// @throws ctl::InputError when sizes disagree or x is not strictly monotonic
Eigen::MatrixXd interp1(const Eigen::VectorXd& x, const Eigen::MatrixXd& y, const Eigen::VectorXd& xi,
                        InterpolationMethod method = InterpolationMethod::Linear, bool extrapolate = false,
                        double extrapolation = std::numeric_limits<double>::quiet_NaN());

/// ∫ y dx by the trapezoidal rule over each column of y (rows = samples); x has y.rows() entries.
Eigen::RowVectorXd trapz(const Eigen::VectorXd& x, const Eigen::MatrixXd& y);
/// Unit spacing.
Eigen::RowVectorXd trapz(const Eigen::MatrixXd& y);

/// Least-squares polynomial of degree n through (x, y), by a Householder QR of the Vandermonde
/// matrix (no normal equations). Returns n + 1 coefficients, descending powers.
/// @throws ctl::InputError when x and y differ in length or n < 0
Eigen::VectorXd polyfit(const Eigen::VectorXd& x, const Eigen::VectorXd& y, int n);

}  // namespace ctl::lang::numeric
