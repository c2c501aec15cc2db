// lang/numeric/solvers.hpp — scalar root finding (fzero) and derivative-free minimization
// (fminsearch) for the script language's builtins of the same names.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace ctl::lang::numeric {

struct FzeroOptions {
  double tol_x = 2.220446049250313e-16;  // MATLAB's default TolX is eps
  int max_iterations = 400;
  int max_function_evaluations = 1000;
};

struct FzeroResult {
  double x = 0.0;
  double fval = 0.0;
  int exitflag = 1;       // 1 converged; -5 when the bracket search found no sign change
  int iterations = 0;
  int function_count = 0;
  double bracket_low = 0.0, bracket_high = 0.0;
};

/// Root of f from a scalar start: looks for an interval with a sign change around x0 as MATLAB does
/// (x0 - dx, then x0 + dx, dx growing by sqrt(2) from x0/50, or 1/50 when x0 = 0), then refines it by
/// Brent's method (Brent 1973, "Algorithms for Minimization without Derivatives", ch. 4).
/// @throws ctl::InputError "fzero: the function is not finite at the starting point"
/// @throws ctl::InputError "fzero: unable to find a valid initial bracketing (Inf or NaN met in the search
///         for a sign change)" when the search overflows or meets a non-finite value first
FzeroResult fzero(const std::function<double(double)>& f, double x0, const FzeroOptions& options = {});

/// Root of f in [a, b], where f(a) and f(b) differ in sign (or one is zero).
/// @throws ctl::InputError "fzero: not a valid initial bracketing" when they do not
FzeroResult fzero(const std::function<double(double)>& f, double a, double b, const FzeroOptions& options = {});

struct FminsearchOptions {
  double tol_x = 1e-4;
  double tol_fun = 1e-4;
  int max_iterations = 0;            // 0: 200 × number of variables (MATLAB's default)
  int max_function_evaluations = 0;  // 0: 200 × number of variables
};

struct FminsearchResult {
  Eigen::VectorXd x;
  double fval = 0.0;
  int exitflag = 1;  // 1 converged, 0 the iteration or evaluation limit was reached
  int iterations = 0;
  int function_count = 0;
};

/// Minimum of f near x0 by the Nelder–Mead simplex with MATLAB's parameters (Lagarias et al. 1998):
/// reflection 1, expansion 2, contraction 0.5, shrink 0.5; initial simplex x0 and x0 with each
/// coordinate raised by 5% (0.00025 for a zero coordinate). Stops when both the simplex diameter
/// (∞-norm) ≤ tol_x and the spread of f over the simplex ≤ tol_fun.
FminsearchResult fminsearch(const std::function<double(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x0,
                            const FminsearchOptions& options = {});

}  // namespace ctl::lang::numeric
