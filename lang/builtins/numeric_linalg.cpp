// lang/builtins/numeric_linalg.cpp — linear algebra: norm det inv trace rank eig expm pinv null kron.
// norm of an LTI model is the frequency area's: norm(sys) calls h2norm(sys), norm(sys, Inf) hinfnorm.
#include <cmath>
#include <ctl/core/dense.hpp>
#include <ctl/core/matrix_exponential.hpp>
#include <lang/builtins/numeric_support.hpp>
#include <lang/numeric/dense.hpp>
#include <limits>

namespace ctl::lang::numeric_builtins {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

void require_square(const Value& v, const std::string& function, const std::string& message) {
  if (v.dims().ndims() != 2 || v.rows() != v.cols()) fail(function, message);
}

bool is_symmetric(const Eigen::MatrixXd& a) { return a.isApprox(a.transpose(), 0.0) || a == a.transpose(); }

double vector_norm(const Eigen::VectorXcd& x, double p) {
  if (x.size() == 0) return 0.0;
  Eigen::VectorXd a = x.cwiseAbs();
  if (std::isinf(p)) return p > 0 ? a.maxCoeff() : a.minCoeff();
  if (p == 2) return a.norm();
  if (p == 1) return a.sum();
  if (p == 0) return static_cast<double>((a.array() != 0).count());
  double s = 0;
  for (double v : a) s += std::pow(v, p);
  return std::pow(s, 1.0 / p);
}

double matrix_norm(const Value& v, double p, bool frobenius) {
  Eigen::MatrixXcd a = v.to_eigen_complex();
  if (a.size() == 0) return 0.0;
  if (frobenius) return a.norm();
  if (p == 1) return a.cwiseAbs().colwise().sum().maxCoeff();
  if (std::isinf(p) && p > 0) return a.cwiseAbs().rowwise().sum().maxCoeff();
  if (p == 2) {
    if (!v.is_complex()) return numeric::svd(v.to_eigen()).s.maxCoeff();
    return ctl::singular_values(a).maxCoeff();
  }
  fail("norm", "only p = 1, 2, Inf or 'fro' are supported for matrices");
}

Values norm(Context& context, std::span<const Value> args, int nargout) {
  require_args("norm", args, 1, 3);
  const Value& x = args[0];
  if (x.is_model()) {
    bool infinity = args.size() > 1 && ((args[1].is_string() && (args[1].to_std_string() == "inf" || args[1].to_std_string() == "Inf")) ||
                                        (args[1].is_numeric_like() && std::isinf(args[1].scalar())));
    std::vector<Value> forwarded{x};
    return context.call(Value::string(infinity ? "hinfnorm" : "h2norm"), forwarded, std::max(nargout, 1));
  }
  require_numeric(x, "norm");
  double p = 2;
  bool frobenius = false;
  if (args.size() > 1) {
    if (args[1].is_string()) {
      std::string option = args[1].to_std_string();
      if (option == "fro") frobenius = true;
      else if (option == "inf" || option == "Inf") p = std::numeric_limits<double>::infinity();
      else if (option == "-inf" || option == "-Inf") p = -std::numeric_limits<double>::infinity();
      else fail("norm", "unknown option '" + option + "'");
    } else {
      p = to_scalar(args[1], "norm", "P");
    }
  }
  if (x.dims().ndims() > 2) fail("norm", "only valid for 2-D objects");
  if (x.dims().is_vector() || x.is_empty()) {
    Eigen::MatrixXcd a = x.to_eigen_complex();
    Eigen::VectorXcd column = Eigen::Map<Eigen::VectorXcd>(a.data(), a.size());
    return {Value::number(frobenius ? column.norm() : vector_norm(column, p))};
  }
  return {Value::number(matrix_norm(x, p, frobenius))};
}

Value determinant(const Value& v) {
  require_numeric(v, "det");
  require_square(v, "det", "A must be a square matrix");
  if (v.is_complex())
    return from_matrix(Eigen::MatrixXcd::Constant(1, 1, ctl::LuFactorization<std::complex<double>>(v.to_eigen_complex()).determinant()));
  if (v.rows() == 0) return Value::number(1.0);
  return Value::number(ctl::LuFactorization<double>(v.to_eigen()).determinant());
}

Value inverse(Context& context, const Value& v) {
  require_numeric(v, "inverse");
  require_square(v, "inverse", "argument must be a square matrix");
  Index n = v.rows();
  if (v.is_complex()) {
    const ctl::LuFactorization<std::complex<double>> lu(v.to_eigen_complex());
    if (lu.has_zero_pivot()) {
      context.warning("matrix singular to machine precision");
      return from_matrix(Eigen::MatrixXcd::Constant(n, n, std::numeric_limits<double>::infinity()));
    }
    if (!(lu.rcond() > kEps)) context.warning("matrix singular to machine precision");
    return from_matrix(lu.inverse());
  }
  Eigen::MatrixXd a = v.to_eigen();
  const ctl::LuFactorization<double> lu(a);
  if (lu.has_zero_pivot()) {
    context.warning("matrix singular to machine precision");
    return Value::matrix(Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity()));
  }
  Eigen::MatrixXd inv = lu.inverse();
  double rcond = 1.0 / (a.cwiseAbs().colwise().sum().maxCoeff() * inv.cwiseAbs().colwise().sum().maxCoeff());
  if (rcond < kEps) context.warning("matrix singular to machine precision");
  return Value::matrix(inv);
}

double rank_tolerance(const Eigen::VectorXd& s, Index rows, Index cols) {
  return s.size() == 0 ? 0.0 : static_cast<double>(std::max(rows, cols)) * s.maxCoeff() * kEps;
}

Values eig(std::span<const Value> args, int nargout) {
  require_args("eig", args, 1, 2);
  const Value& v = args[0];
  require_numeric(v, "eig");
  if (v.dims().ndims() != 2 || v.rows() != v.cols())
    fail("eig", "argument must be a square matrix");
  if (v.is_complex()) {
    const ctl::ComplexEigenDecomposition e = ctl::complex_eigen_decomposition(v.to_eigen_complex(), nargout > 1);
    if (!e.converged) fail("eig", "the QR algorithm did not converge");
    if (nargout < 2) return {from_column(e.values)};
    Value d = from_matrix(Eigen::MatrixXcd(e.values.asDiagonal()));
    d.mark_diagonal();
    return {from_matrix(e.vectors), d};
  }
  Eigen::MatrixXd a = v.to_eigen();
  if (!a.allFinite()) fail("eig", "matrix must not contain Inf or NaN values");
  numeric::EigenDecomposition e = is_symmetric(a) ? numeric::symmetric_eig(a, nargout > 1) : numeric::general_eig(a, nargout > 1);
  if (nargout < 2) return {from_column(e.values)};
  Eigen::MatrixXcd d = e.values.asDiagonal();
  Value diagonal = from_matrix(d);
  diagonal.mark_diagonal();
  return {from_matrix(e.vectors), diagonal};
}

Value pseudo_inverse(std::span<const Value> args) {
  const Value& v = args[0];
  require_numeric(v, "pinv");
  if (v.is_complex()) fail("pinv", "complex matrices are not supported");
  Eigen::MatrixXd a = v.to_eigen();
  numeric::SingularValueDecomposition d = numeric::svd(a);
  double tol = args.size() > 1 ? to_scalar(args[1], "pinv", "TOL") : rank_tolerance(d.s, a.rows(), a.cols());
  Eigen::MatrixXd result = Eigen::MatrixXd::Zero(a.cols(), a.rows());
  for (Index k = 0; k < d.s.size(); ++k)
    if (d.s(k) > tol) result += d.v.col(k) * (1.0 / d.s(k)) * d.u.col(k).transpose();
  return Value::matrix(result);
}

Value null_space(const Value& v) {
  require_numeric(v, "null");
  if (v.is_complex()) fail("null", "complex matrices are not supported");
  Eigen::MatrixXd a = v.to_eigen();
  if (a.size() == 0) return Value::matrix(Eigen::MatrixXd::Identity(a.cols(), a.cols()));
  numeric::SingularValueDecomposition d = numeric::svd(a);
  double tol = rank_tolerance(d.s, a.rows(), a.cols());
  Index rank = 0;
  for (Index k = 0; k < d.s.size(); ++k) rank += d.s(k) > tol;
  Eigen::MatrixXd basis = d.v.rightCols(a.cols() - rank);
  // Entries at rounding level are set to zero, as Octave does, so that exact null vectors print cleanly.
  for (Index k = 0; k < basis.size(); ++k)
    if (std::fabs(basis.data()[k]) < kEps) basis.data()[k] = 0.0;
  return Value::matrix(basis);
}

Value kron(const Value& a, const Value& b) {
  require_numeric(a, "kron");
  require_numeric(b, "kron");
  // The size is checked before any copy: kron of two large matrices must fail at once.
  check_allocation(Dims(a.rows() * b.rows(), a.cols() * b.cols()));
  Eigen::MatrixXcd x = a.to_eigen_complex(), y = b.to_eigen_complex();
  Index rows = x.rows() * y.rows(), cols = x.cols() * y.cols();
  Eigen::MatrixXcd out(rows, cols);
  for (Index i = 0; i < x.rows(); ++i)
    for (Index j = 0; j < x.cols(); ++j) out.block(i * y.rows(), j * y.cols(), y.rows(), y.cols()) = x(i, j) * y;
  return from_matrix(out);
}

}  // namespace

void register_linear_algebra(Registry& r) {
  r.add("norm", "Vector or matrix norm (2-norm by default); of an LTI model, its H2 or H-infinity norm.\nnorm(x), norm(x, p) with p = 1, 2, Inf, -Inf or 'fro', norm(sys), norm(sys, Inf)\nExample: norm([3 4])",
        [](Context& c, std::span<const Value> args, int nargout) -> Values { return norm(c, args, nargout); });
  r.add("det", "Determinant of a square matrix (LU factorization).\ndet(A)\nExample: det([1 2; 3 4])",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("det", args, 1, 1);
          return {determinant(args[0])};
        });
  r.add("inv", "Inverse of a square matrix; warns when it is singular to machine precision.\ninv(A)\nExample: inv([2 0; 0 4])",
        [](Context& c, std::span<const Value> args, int) -> Values {
          require_args("inv", args, 1, 1);
          Value result = inverse(c, args[0]);
          if (args[0].is_diagonal()) result.mark_diagonal();
          return {result};
        });
  r.add("trace", "Sum of the diagonal elements of a square matrix.\ntrace(A)\nExample: trace([1 2; 3 4])",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("trace", args, 1, 1);
          require_numeric(args[0], "trace");
          if (args[0].dims().ndims() != 2 || args[0].rows() != args[0].cols()) fail("trace", "only valid on square matrix");
          Eigen::MatrixXcd a = args[0].to_eigen_complex();
          return {from_matrix(Eigen::MatrixXcd::Constant(1, 1, a.trace()))};
        });
  r.add("rank", "Number of singular values above max(size(A)) * norm(A) * eps.\nrank(A), rank(A, tol)\nExample: rank([1 2; 2 4])",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("rank", args, 1, 2);
          require_numeric(args[0], "rank");
          Eigen::MatrixXd a = args[0].to_eigen();
          Eigen::VectorXd s = numeric::svd(a).s;
          double tol = args.size() > 1 ? to_scalar(args[1], "rank", "TOL") : rank_tolerance(s, a.rows(), a.cols());
          return {Value::number(static_cast<double>((s.array() > tol).count()))};
        });
  r.add("eig", "Eigenvalues, or eigenvectors V and eigenvalues D with A*V = V*D (LAPACK, as Octave).\ne = eig(A), [V, D] = eig(A)\nExample: eig([2 0; 0 3])",
        [](Context&, std::span<const Value> args, int nargout) -> Values { return eig(args, nargout); });
  r.add("expm", "Matrix exponential (Padé approximation with scaling and squaring).\nexpm(A)\nExample: expm([0 1; 0 0])",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("expm", args, 1, 1);
          require_numeric(args[0], "expm");
          if (args[0].dims().ndims() != 2 || args[0].rows() != args[0].cols()) fail("expm", "A must be a square matrix");
          return {Value::matrix(ctl::expm(to_matrix(args[0], "expm", "A")))};
        });
  r.add("pinv", "Moore-Penrose pseudo-inverse (SVD; singular values below tol are dropped).\npinv(A), pinv(A, tol)\nExample: pinv([1 2; 2 4])",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("pinv", args, 1, 2);
          return {pseudo_inverse(args)};
        });
  r.add("null", "Orthonormal basis of the null space (SVD).\nnull(A)\nExample: null([1 1])",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("null", args, 1, 1);
          return {null_space(args[0])};
        });
  r.add("kron", "Kronecker tensor product.\nkron(A, B)\nExample: kron(eye(2), [1 2])",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("kron", args, 2, 2);
          return {kron(args[0], args[1])};
        });
}

}  // namespace ctl::lang::numeric_builtins
