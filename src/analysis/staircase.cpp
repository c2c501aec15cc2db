#include <ctl/analysis/staircase.hpp>

#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <limits>
#include <string>

namespace ctl {
namespace {

std::string size_text(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

}  // namespace

double default_staircase_tolerance(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                   const Eigen::Ref<const Eigen::MatrixXd>& b) {
  const double norm_a = a.size() ? a.cwiseAbs().colwise().sum().maxCoeff() : 0.0;
  const double norm_b = b.size() ? b.cwiseAbs().colwise().sum().maxCoeff() : 0.0;
  return static_cast<double>(a.rows()) * std::numeric_limits<double>::epsilon() * std::max(norm_a, norm_b);
}

StaircaseForm controllability_staircase(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                        const Eigen::Ref<const Eigen::MatrixXd>& b,
                                        const Eigen::Ref<const Eigen::MatrixXd>& c, double tol) {
  const Eigen::Index n = a.rows();
  require(a.cols() == n, "ctrbf", "A must be square, not " + size_text(a));
  require(b.rows() == n, "ctrbf", "B must have " + std::to_string(n) + " rows like A, not " + size_text(b));
  require(c.cols() == n || (c.rows() == 0), "ctrbf",
          "C must have " + std::to_string(n) + " columns like A, not " + size_text(c));
  require(a.allFinite() && b.allFinite() && c.allFinite(), "ctrbf", "matrices must be finite (no NaN or Inf)");
  if (tol < 0.0) tol = default_staircase_tolerance(a, b);

  StaircaseForm form;
  form.a = a;
  form.b = b;
  form.c = c.cols() == n ? Eigen::MatrixXd(c) : Eigen::MatrixXd(0, n);
  form.q = Eigen::MatrixXd::Identity(n, n);
  Eigen::Index done = 0;  // states already shown controllable
  Eigen::Index previous_start = 0, previous_size = 0;
  while (done < n) {
    const Eigen::Index rest = n - done;
    // The block that drives the remaining states: B itself first, then the part of A coupling the
    // newest controllable block into the rest.
    const Eigen::MatrixXd drive =
        done == 0 ? Eigen::MatrixXd(form.b) : Eigen::MatrixXd(form.a.block(done, previous_start, rest, previous_size));
    if (drive.cols() == 0) break;
    // The rank from the singular values; the basis change from a Householder QR of the leading left
    // singular vectors, applied as reflections (O(n²·rank) per step instead of O(n³) for a full U).
    const SingularValueFactors svd = singular_value_decomposition(drive, SvdVectors::Thin);
    const Eigen::Index rank = (svd.s.array() > tol).count();
    if (rank > 0) {
      const HouseholderQr h(svd.u.leftCols(rank));
      h.apply_transpose_on_the_left(form.a.bottomRows(rest));
      h.apply_on_the_right(form.a.rightCols(rest));
      h.apply_transpose_on_the_left(form.b.bottomRows(rest));
      h.apply_on_the_right(form.c.rightCols(rest));
      h.apply_on_the_right(form.q.rightCols(rest));
    }
    // Below the rank the compressed block is zero up to tol; make it exactly zero so the form is exact.
    if (done == 0)
      form.b.bottomRows(rest - rank).setZero();
    else
      form.a.block(done + rank, previous_start, rest - rank, previous_size).setZero();
    if (rank == 0) break;
    form.block_sizes.push_back(rank);
    previous_start = done;
    previous_size = rank;
    done += rank;
  }
  form.controllable_states = done;
  return form;
}

StaircaseDecomposition ctrbf(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                             const Eigen::Ref<const Eigen::MatrixXd>& c, double tol) {
  const StaircaseForm form = controllability_staircase(a, b, c, tol);
  const Eigen::Index n = a.rows(), nc = form.controllable_states, nu = n - nc;
  // Columns of the new basis: the uncontrollable directions, then the controllable ones.
  Eigen::MatrixXd basis(n, n);
  basis << form.q.rightCols(nu), form.q.leftCols(nc);
  StaircaseDecomposition result;
  result.t = basis.transpose();
  result.a.resize(n, n);
  result.a << form.a.bottomRightCorner(nu, nu), Eigen::MatrixXd::Zero(nu, nc), form.a.topRightCorner(nc, nu),
      form.a.topLeftCorner(nc, nc);
  result.b.resize(n, b.cols());
  result.b << Eigen::MatrixXd::Zero(nu, b.cols()), form.b.topRows(nc);
  result.c.resize(form.c.rows(), n);
  result.c << form.c.rightCols(nu), form.c.leftCols(nc);
  result.k = Eigen::VectorXi::Zero(n);
  for (size_t i = 0; i < form.block_sizes.size(); ++i)
    result.k(static_cast<Eigen::Index>(i)) = static_cast<int>(form.block_sizes[i]);
  return result;
}

StaircaseDecomposition obsvf(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
                             const Eigen::Ref<const Eigen::MatrixXd>& c, double tol) {
  const Eigen::Index n = a.rows();
  require(a.cols() == n, "obsvf", "A must be square, not " + size_text(a));
  require(c.cols() == n, "obsvf", "C must have " + std::to_string(n) + " columns like A, not " + size_text(c));
  require(b.rows() == n || b.cols() == 0, "obsvf",
          "B must have " + std::to_string(n) + " rows like A, not " + size_text(b));
  require(a.allFinite() && b.allFinite() && c.allFinite(), "obsvf", "matrices must be finite (no NaN or Inf)");
  const Eigen::MatrixXd at = a.transpose(), ct = c.transpose();
  const Eigen::MatrixXd bt = b.rows() == n ? Eigen::MatrixXd(b.transpose()) : Eigen::MatrixXd(0, n);
  const StaircaseDecomposition dual = ctrbf(at, ct, bt, tol);
  StaircaseDecomposition result;
  result.a = dual.a.transpose();
  result.b = dual.c.transpose();
  result.c = dual.b.transpose();
  result.t = dual.t;
  result.k = dual.k;
  return result;
}

}  // namespace ctl
