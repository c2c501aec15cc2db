// lang/builtins/numeric_factorizations.cpp — matrix factorizations: svd (LAPACK dgesvd, as Octave,
// so singular-vector signs agree), cond, chol, lu (partial pivoting) and qr (Householder).
#include <cmath>
#include <ctl/core/dense.hpp>
#include <lang/builtins/numeric_support.hpp>
#include <lang/numeric/dense.hpp>
#include <limits>

namespace ctl::lang::numeric_builtins {

namespace {

Eigen::MatrixXd real_matrix(const Value& v, std::string_view function) {
  if (v.is_numeric_like() && v.is_complex()) fail(function, "complex matrices are not supported");
  Eigen::MatrixXd a = to_matrix(v, function, "A");
  if (!a.allFinite()) fail(function, "A must not contain Inf or NaN");
  return a;
}

Values singular_values(std::span<const Value> args, int nargout) {
  require_args("svd", args, 1, 2);
  Eigen::MatrixXd a = real_matrix(args[0], "svd");
  bool economy = args.size() > 1;
  numeric::SingularValueDecomposition d = numeric::svd(a);
  if (nargout <= 1) return {Value::column(d.s)};
  Eigen::Index m = a.rows(), n = a.cols(), k = std::min(m, n);
  Eigen::MatrixXd u = economy ? Eigen::MatrixXd(d.u.leftCols(k)) : d.u;
  Eigen::MatrixXd v = economy ? Eigen::MatrixXd(d.v.leftCols(k)) : d.v;
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(economy ? k : m, economy ? k : n);
  for (Eigen::Index i = 0; i < k; ++i) s(i, i) = d.s(i);
  Value diagonal = Value::matrix(s);
  diagonal.mark_diagonal();
  return {Value::matrix(u), diagonal, Value::matrix(v)};
}

Value condition_number(std::span<const Value> args) {
  require_args("cond", args, 1, 2);
  if (args.size() > 1 && to_scalar(args[1], "cond", "P") != 2) fail("cond", "only the 2-norm condition number is supported");
  Eigen::MatrixXd a = real_matrix(args[0], "cond");
  if (a.size() == 0) return Value::number(0.0);
  Eigen::VectorXd s = numeric::svd(a).s;
  double smallest = s(s.size() - 1);
  return Value::number(smallest == 0.0 ? std::numeric_limits<double>::infinity() : s(0) / smallest);
}

Values cholesky(std::span<const Value> args, int nargout) {
  require_args("chol", args, 1, 2);
  Eigen::MatrixXd a = real_matrix(args[0], "chol");
  if (a.rows() != a.cols()) fail("chol", "A must be a square matrix");
  bool lower = args.size() > 1 && to_string(args[1], "chol", "the option") == "lower";
  // Column by column from the upper triangle, as LAPACK's dpotrf: R'R = A. A non-positive pivot at
  // column k stops with p = k and R the factor of the leading (k-1) × (k-1) block, as MATLAB.
  Eigen::Index n = a.rows(), failed = 0;
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n && !failed; ++j) {
    for (Eigen::Index i = 0; i < j; ++i)
      r(i, j) = (a(i, j) - r.col(i).head(i).dot(r.col(j).head(i))) / r(i, i);
    double pivot = a(j, j) - r.col(j).head(j).squaredNorm();
    if (!(pivot > 0)) failed = j + 1;
    else r(j, j) = std::sqrt(pivot);
  }
  if (failed && nargout < 2) fail("chol", "input matrix must be positive definite");
  if (failed) r = Eigen::MatrixXd(r.topLeftCorner(failed - 1, failed - 1));
  Values out{Value::matrix(lower ? Eigen::MatrixXd(r.transpose()) : r)};
  if (nargout > 1) out.push_back(Value::number(static_cast<double>(failed)));
  return out;
}

Values lower_upper(std::span<const Value> args, int nargout) {
  require_args("lu", args, 1, 1);
  Eigen::MatrixXd a = real_matrix(args[0], "lu");
  if (a.rows() != a.cols()) fail("lu", "only square matrices are supported");
  const ctl::LuFactorization<double> f(a);
  Eigen::Index n = a.rows();
  const Eigen::MatrixXd& lu = f.packed();
  Eigen::MatrixXd l = Eigen::MatrixXd::Identity(n, n);
  l.triangularView<Eigen::StrictlyLower>() = lu.triangularView<Eigen::StrictlyLower>();
  Eigen::MatrixXd u = lu.triangularView<Eigen::Upper>();
  // P A = L U: row k of P is the unit row of A's row row_permutation(k).
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) p(k, f.row_permutation()(k)) = 1.0;
  if (nargout <= 1) return {Value::matrix(lu)};  // Y = lu(A): L and U in one matrix, as LAPACK's dgetrf
  if (nargout == 2) return {Value::matrix(Eigen::MatrixXd(p.transpose() * l)), Value::matrix(u)};
  return {Value::matrix(l), Value::matrix(u), Value::matrix(p)};
}

Values orthogonal_triangular(std::span<const Value> args, int nargout) {
  require_args("qr", args, 1, 2);
  Eigen::MatrixXd a = real_matrix(args[0], "qr");
  bool economy = args.size() > 1;
  const ctl::HouseholderQr f(a);
  Eigen::Index m = a.rows(), n = a.cols(), k = std::min(m, n);
  Eigen::MatrixXd r = f.r();
  if (economy) r = Eigen::MatrixXd(r.topRows(k));
  if (nargout <= 1) return {Value::matrix(r)};
  Eigen::MatrixXd q = f.q();
  if (economy) q = Eigen::MatrixXd(q.leftCols(k));
  return {Value::matrix(q), Value::matrix(r)};
}

}  // namespace

void register_factorizations(Registry& r) {
  r.add("svd", "Singular values (descending), or the decomposition A = U*S*V' (LAPACK dgesvd).\n"
        "s = svd(A), [U, S, V] = svd(A), [U, S, V] = svd(A, 'econ')\nExample: svd([3 0; 4 5])",
        [](Context&, std::span<const Value> args, int nargout) -> Values { return singular_values(args, nargout); });
  r.add("cond", "2-norm condition number: the ratio of the largest to the smallest singular value.\n"
        "c = cond(A)\nExample: cond([1 2; 3 4])",
        [](Context&, std::span<const Value> args, int) -> Values { return {condition_number(args)}; });
  r.add("chol", "Cholesky factor R (upper) with R'*R = A of a symmetric positive definite matrix; p > 0 instead of an error when it is not.\n"
        "R = chol(A), [R, p] = chol(A), L = chol(A, 'lower')\nExample: chol([4 2; 2 3])",
        [](Context&, std::span<const Value> args, int nargout) -> Values { return cholesky(args, nargout); });
  r.add("lu", "LU factorization with partial pivoting: P*A = L*U (square matrices).\n"
        "[L, U, P] = lu(A), [L, U] = lu(A) (L permuted), Y = lu(A)\nExample: [L, U, P] = lu([1 2; 3 4])",
        [](Context&, std::span<const Value> args, int nargout) -> Values { return lower_upper(args, nargout); });
  r.add("qr", "QR factorization A = Q*R by Householder reflections; qr(A, 0) is the economy size.\n"
        "[Q, R] = qr(A), [Q, R] = qr(A, 0), R = qr(A)\nExample: [Q, R] = qr([1 2; 3 4])",
        [](Context&, std::span<const Value> args, int nargout) -> Values { return orthogonal_triangular(args, nargout); });
}

}  // namespace ctl::lang::numeric_builtins
