// lang/numeric/interpolation.cpp — interp1 (linear, nearest, previous, next, not-a-knot spline,
// pchip), trapz and polyfit.
#include <lang/numeric/interpolation.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <vector>

namespace ctl::lang::numeric {

namespace {

// Piecewise cubic on the breaks x: on [x_k, x_k+1], y_k + b_k t + c_k t² + d_k t³ with t = xi - x_k.
struct PiecewiseCubic {
  Eigen::VectorXd b, c, d;
};

// Cubic Hermite pieces from the values y and the slopes s at the breaks.
PiecewiseCubic hermite(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& s) {
  Eigen::Index n = x.size();
  PiecewiseCubic p{Eigen::VectorXd(n - 1), Eigen::VectorXd(n - 1), Eigen::VectorXd(n - 1)};
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    double h = x(k + 1) - x(k), delta = (y(k + 1) - y(k)) / h;
    p.b(k) = s(k);
    p.c(k) = (3.0 * delta - 2.0 * s(k) - s(k + 1)) / h;
    p.d(k) = (s(k) - 2.0 * delta + s(k + 1)) / (h * h);
  }
  return p;
}

// Slopes of the not-a-knot cubic spline (de Boor, "A Practical Guide to Splines", ch. IV).
Eigen::VectorXd spline_slopes(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  Eigen::Index n = x.size();
  Eigen::VectorXd h = x.tail(n - 1) - x.head(n - 1);
  Eigen::VectorXd delta = (y.tail(n - 1) - y.head(n - 1)).cwiseQuotient(h);
  if (n == 2) return Eigen::VectorXd::Constant(2, delta(0));
  if (n == 3) {  // the interpolating parabola
    double c2 = (delta(1) - delta(0)) / (x(2) - x(0));
    Eigen::VectorXd s(3);
    s(0) = delta(0) - c2 * h(0);
    s(1) = delta(0) + c2 * h(0);
    s(2) = delta(1) + c2 * h(1);
    return s;
  }
  // Tridiagonal system for the slopes with the not-a-knot end conditions.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd r(n);
  a(0, 0) = h(1);
  a(0, 1) = h(0) + h(1);
  r(0) = ((h(0) + 2.0 * (h(0) + h(1))) * h(1) * delta(0) + h(0) * h(0) * delta(1)) / (h(0) + h(1));
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    a(k, k - 1) = h(k);
    a(k, k) = 2.0 * (h(k - 1) + h(k));
    a(k, k + 1) = h(k - 1);
    r(k) = 3.0 * (h(k) * delta(k - 1) + h(k - 1) * delta(k));
  }
  Eigen::Index m = n - 1;
  a(m, m - 1) = h(m - 1) + h(m - 2);
  a(m, m) = h(m - 2);
  r(m) = (h(m - 1) * h(m - 1) * delta(m - 2) + (2.0 * (h(m - 2) + h(m - 1)) + h(m - 1)) * h(m - 2) * delta(m - 1)) /
         (h(m - 2) + h(m - 1));
  return LuFactorization<double>(a).solve(r);
}

int sign_of(double v) { return (v > 0) - (v < 0); }

// Shape-preserving slopes (Fritsch & Carlson 1980; the end rule of Moler, "Numerical Computing with
// MATLAB", sec. 3.4).
Eigen::VectorXd pchip_slopes(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  Eigen::Index n = x.size();
  Eigen::VectorXd h = x.tail(n - 1) - x.head(n - 1);
  Eigen::VectorXd delta = (y.tail(n - 1) - y.head(n - 1)).cwiseQuotient(h);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
  if (n == 2) return Eigen::VectorXd::Constant(2, delta(0));
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    if (sign_of(delta(k - 1)) * sign_of(delta(k)) > 0) {
      double w1 = 2.0 * h(k) + h(k - 1), w2 = h(k) + 2.0 * h(k - 1);
      s(k) = (w1 + w2) / (w1 / delta(k - 1) + w2 / delta(k));
    }
  }
  auto end_slope = [](double h1, double h2, double d1, double d2) {
    double e = ((2.0 * h1 + h2) * d1 - h1 * d2) / (h1 + h2);
    if (sign_of(e) != sign_of(d1)) e = 0.0;
    else if (sign_of(d1) != sign_of(d2) && std::fabs(e) > std::fabs(3.0 * d1)) e = 3.0 * d1;
    return e;
  };
  s(0) = end_slope(h(0), h(1), delta(0), delta(1));
  s(n - 1) = end_slope(h(n - 2), h(n - 3), delta(n - 2), delta(n - 3));
  return s;
}

// Index k of the interval [x_k, x_k+1] holding v (clamped to the end intervals); x increasing.
Eigen::Index interval_of(const Eigen::VectorXd& x, double v) {
  auto it = std::upper_bound(x.data(), x.data() + x.size(), v);
  Eigen::Index k = static_cast<Eigen::Index>(it - x.data()) - 1;
  return std::clamp<Eigen::Index>(k, 0, x.size() - 2);
}

}  // namespace

InterpolationMethod interpolation_method(const std::string& name) {
  std::string m;
  for (char c : name) m += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!m.empty() && m[0] == '*') m.erase(0, 1);
  if (m == "linear") return InterpolationMethod::Linear;
  if (m == "nearest") return InterpolationMethod::Nearest;
  if (m == "previous") return InterpolationMethod::Previous;
  if (m == "next") return InterpolationMethod::Next;
  if (m == "spline") return InterpolationMethod::Spline;
  if (m == "pchip" || m == "cubic") return InterpolationMethod::Pchip;
  throw InputError("interp1: unknown method '" + name + "'");
}

Eigen::MatrixXd interp1(const Eigen::VectorXd& x_in, const Eigen::MatrixXd& y_in, const Eigen::VectorXd& xi,
                        InterpolationMethod method, bool extrapolate, double extrapolation) {
  Eigen::Index n = x_in.size();
  if (y_in.rows() != n) throw InputError("interp1: X and Y must be vectors of the same length");
  if (n < 2) throw InputError("interp1: minimum of 2 points required in each dimension");
  Eigen::VectorXd x = x_in;
  Eigen::MatrixXd y = y_in;
  if (x(n - 1) < x(0)) {  // decreasing: flip to increasing
    x.reverseInPlace();
    y = y.colwise().reverse().eval();
  }
  for (Eigen::Index k = 0; k + 1 < n; ++k)
    if (!(x(k + 1) > x(k))) throw InputError("interp1: X must be strictly monotonic");
  Eigen::MatrixXd result(xi.size(), y.cols());
  for (Eigen::Index col = 0; col < y.cols(); ++col) {
    Eigen::VectorXd yc = y.col(col);
    PiecewiseCubic cubic;
    if (method == InterpolationMethod::Spline) cubic = hermite(x, yc, spline_slopes(x, yc));
    if (method == InterpolationMethod::Pchip) cubic = hermite(x, yc, pchip_slopes(x, yc));
    for (Eigen::Index i = 0; i < xi.size(); ++i) {
      double v = xi(i);
      if (std::isnan(v)) {
        result(i, col) = v;
        continue;
      }
      bool outside = v < x(0) || v > x(n - 1);
      if (outside && !extrapolate) {
        result(i, col) = extrapolation;
        continue;
      }
      Eigen::Index k = interval_of(x, v);
      double t = v - x(k), h = x(k + 1) - x(k);
      switch (method) {
        case InterpolationMethod::Linear:
          result(i, col) = v == x(k + 1) ? yc(k + 1) : yc(k) + (yc(k + 1) - yc(k)) * (t / h);
          break;
        case InterpolationMethod::Nearest:  // halfway points go up, as MATLAB
          result(i, col) = t >= 0.5 * h ? yc(k + 1) : yc(k);
          if (outside) result(i, col) = v < x(0) ? yc(0) : yc(n - 1);
          break;
        case InterpolationMethod::Previous:
          result(i, col) = v >= x(k + 1) ? yc(k + 1) : yc(k);
          if (outside) result(i, col) = v < x(0) ? extrapolation : yc(n - 1);
          break;
        case InterpolationMethod::Next:
          result(i, col) = v <= x(k) ? yc(k) : yc(k + 1);
          if (outside) result(i, col) = v > x(n - 1) ? extrapolation : yc(0);
          break;
        case InterpolationMethod::Spline:
        case InterpolationMethod::Pchip:
          result(i, col) = yc(k) + t * (cubic.b(k) + t * (cubic.c(k) + t * cubic.d(k)));
          break;
      }
    }
  }
  return result;
}

Eigen::RowVectorXd trapz(const Eigen::VectorXd& x, const Eigen::MatrixXd& y) {
  if (x.size() != y.rows()) throw InputError("trapz: length of X and length of Y along DIM must match");
  Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(y.cols());
  for (Eigen::Index k = 0; k + 1 < y.rows(); ++k) sum += 0.5 * (x(k + 1) - x(k)) * (y.row(k) + y.row(k + 1));
  return sum;
}

Eigen::RowVectorXd trapz(const Eigen::MatrixXd& y) {
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(y.rows(), 1.0, static_cast<double>(y.rows()));
  return trapz(x, y);
}

Eigen::VectorXd polyfit(const Eigen::VectorXd& x, const Eigen::VectorXd& y, int n) {
  if (x.size() != y.size()) throw InputError("polyfit: X and Y must be vectors of the same size");
  if (n < 0) throw InputError("polyfit: N must be a non-negative integer");
  Eigen::MatrixXd vandermonde(x.size(), n + 1);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double power = 1.0;
    for (int j = n; j >= 0; --j) {
      vandermonde(i, j) = power;
      power *= x(i);
    }
  }
  // Economy QR with Q formed explicitly, then R p = Qᵀ y, the way Octave's polyfit does it: exact
  // data then gives the same (often exact) coefficients.
  const HouseholderQr qr(vandermonde);
  Eigen::Index k = std::min<Eigen::Index>(x.size(), n + 1);
  Eigen::MatrixXd q = qr.q().leftCols(k);
  Eigen::MatrixXd r = qr.r().topRows(k);
  Eigen::VectorXd qty = q.transpose() * y;
  if (k < n + 1) return minimum_norm_solve(vandermonde, y);  // underdetermined
  return r.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(qty);
}

}  // namespace ctl::lang::numeric
