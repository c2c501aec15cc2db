#include <ctl/core/block_diagonal_schur.hpp>

#include <algorithm>
#include <cmath>
#include <ctl/core/error.hpp>
#include <ctl/core/real_schur.hpp>
#include <limits>
#include <string>
#include <vector>

extern "C" {
void dtrexc_(const char* compq, const int* n, double* t, const int* ldt, double* q, const int* ldq, int* ifst,
             int* ilst, double* work, int* info);
}

namespace ctl {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::RowVectorXd;
using Eigen::VectorXd;

// The largest entry of v, 0 when v is empty.
template <class Vector>
double largest(const Vector& v) {
  return v.size() > 0 ? v.maxCoeff() : 0.0;
}

// sqrt(‖W‖₁ ‖W‖∞ ‖W⁻¹‖₁ ‖W⁻¹‖∞), an upper bound on κ₂(W) since ‖M‖₂² <= ‖M‖₁ ‖M‖∞.
double condition_bound(const MatrixXd& w, const MatrixXd& w_inverse) {
  return std::sqrt(w.cwiseAbs().colwise().sum().maxCoeff() * w.cwiseAbs().rowwise().sum().maxCoeff() *
                   w_inverse.cwiseAbs().colwise().sum().maxCoeff() * w_inverse.cwiseAbs().rowwise().sum().maxCoeff());
}

// The reduction of T to block diagonal form, T ← W⁻¹ Uᵀ A U W. Clusters [l11, l22) are finished from
// the top. The swaps that gather a cluster act on the unfinished part only, so they are orthogonal
// changes of U (and of the finished rows of T, W and W⁻¹), and W stays upper triangular: on the
// unfinished part W = c I and W⁻¹ = I / c, and a split [I P; 0 I] adds W[:, cluster] P (rows above
// l22 only) to W and puts -P / c into the cluster's rows of W⁻¹, no product needed. A finished
// cluster's columns of W never change again, so their share of the norms in condition_bound is kept
// as sums (fixed_*), as is the share of the finished rows of W⁻¹ (updated by the swaps).
class Reduction {
 public:
  Reduction(MatrixXd t, MatrixXd u, double max_condition)
      : n_(t.rows()), t_(std::move(t)), u_(std::move(u)), w_(MatrixXd::Identity(n_, n_)),
        wi_(MatrixXd::Identity(n_, n_)), rest_w_(n_, n_), pt_(n_, n_), max_condition_(max_condition),
        fixed_w_rows_(VectorXd::Zero(n_)), fixed_wi_rows_(VectorXd::Zero(n_)), fixed_wi_cols_(RowVectorXd::Zero(n_)) {
    const double n = static_cast<double>(n_);
    wasted_budget_ = 3.0 * n * n * n + 1e3;
    smin_ = std::max(std::numeric_limits<double>::epsilon() * t_.cwiseAbs().maxCoeff(),
                     std::numeric_limits<double>::min());
  }

  void run() {
    Index l11 = 0;
    while (l11 < n_) {
      Index l22 = l11 + block_at(l11);
      while (l22 < n_) {
        if (wasted_ > wasted_budget_) {
          l22 = n_;  // too many refusals: the rest is one block
          break;
        }
        const Index culprit = try_split(l11, l22);
        if (culprit < 0) break;
        const Index j = block_containing(l22, l22 + culprit);
        const Index at = j == l22 ? l22 : move_block(l11, l22, j);
        l22 = at + block_at(at);
      }
      sizes_.push_back(l22 - l11);
      l11 = l22;
    }
  }

  BlockDiagonalSchur result() {
    BlockDiagonalSchur r;
    // T is block diagonal already: every split zeroed its T12, the swaps keep zeros below the
    // diagonal blocks and touch no rows of finished clusters.
    r.t = std::move(t_);
    // Both are bounds on the same κ₂(W); the swaps after the last split change the 1- and ∞-norms
    // but not κ₂.
    r.condition = std::min(committed_condition_, condition_bound(w_, wi_));
    r.u = std::move(u_);
    r.w = std::move(w_);
    r.w_inverse = std::move(wi_);
    r.block_sizes = sizes_;
    return r;
  }

 private:
  // Order (1 or 2) of the diagonal block of T starting at row i.
  Index block_at(Index i) const { return i + 1 < n_ && t_(i + 1, i) != 0.0 ? 2 : 1; }

  // First row of the diagonal block holding row `row`, walking from the block boundary `from`.
  Index block_containing(Index from, Index row) const {
    Index i = from;
    while (i + block_at(i) <= row) i += block_at(i);
    return i;
  }

  // Tries to split the cluster [l11, l22) from the rest. Returns -1 when the split was made, else the
  // column (relative to l22) of the block of T22 to merge into the cluster.
  Index try_split(Index l11, Index l22) {
    const Index k = l22 - l11, r = n_ - l22;
    auto pt = pt_.topLeftCorner(r, k);
    const Index stopped = solve_coupling(l11, l22, pt);
    const double flops = static_cast<double>(k) * static_cast<double>(r) * static_cast<double>(k + r);
    if (stopped >= 0) {
      wasted_ += flops * static_cast<double>(stopped) / static_cast<double>(r);
      return growth_column(pt, stopped);
    }
    const MatrixXd p = pt.transpose();
    if (commit_if_conditioned(l11, l22, p)) return -1;
    wasted_ += flops + 2.0 * static_cast<double>(l22) * static_cast<double>(k) * static_cast<double>(r);
    return growth_column(pt, r);
  }

  // The column among the first `columns` of P (rows of Pᵀ) where P grows the most: the largest ratio
  // of its largest element to the largest before it (or to 1). The solution runs through T22 from
  // the left, so once an eigenvalue too close to (or too strongly coupled with) the cluster has made
  // P large, the columns right of it inherit the growth and may amplify it further; the jump, not
  // the largest element, names that eigenvalue.
  static Index growth_column(const Eigen::Ref<const MatrixXd>& pt, Index columns) {
    double before = 1.0, best_ratio = -1.0;
    Index best = 0;
    for (Index c = 0; c < columns; ++c) {
      const double size = pt.row(c).cwiseAbs().maxCoeff();
      if (!(size / before <= best_ratio)) best = c, best_ratio = size / before;
      before = std::max(before, size);
    }
    return best;
  }

  // Pᵀ (r × k) for T11 P - P T22 = -T12, T11 = T[l11:l22, l11:l22] and T22 = T[l22:, l22:]: the
  // Bartels–Stewart recurrence over T22's diagonal blocks from the left (each needs the columns of P
  // before it) and T11's from the bottom. Stops after the first column block with an element above
  // max_condition, such a split being refused anyway, and returns the number of columns solved; -1
  // when P is complete and within the bound. Pᵀ, not P, so that the sums over earlier columns are
  // dot products of contiguous vectors. (LAPACK's dtrsyl cannot stop early, and spends a quarter of
  // this routine's time taking norms of T22 on every call.)
  Index solve_coupling(Index l11, Index l22, Eigen::Ref<MatrixXd> pt) const {
    const Index k = l22 - l11, r = n_ - l22;
    for (Index j0 = 0; j0 < r;) {
      const Index bj = block_at(l22 + j0);
      double rhs[2][2];  // rhs[column][row] of the current row block
      for (Index jj = 0; jj < bj; ++jj) {
        const auto t22_col = t_.col(l22 + j0 + jj).segment(l22, j0);
        for (Index i = 0; i < k; ++i) pt(j0 + jj, i) = -t_(l11 + i, l22 + j0 + jj) + pt.col(i).head(j0).dot(t22_col);
      }
      for (Index i0 = k; i0 > 0;) {
        const Index bi = i0 >= 2 && t_(l11 + i0 - 1, l11 + i0 - 2) != 0.0 ? 2 : 1;
        i0 -= bi;
        for (Index jj = 0; jj < bj; ++jj)
          for (Index ii = 0; ii < bi; ++ii) {
            double sum = pt(j0 + jj, i0 + ii);
            for (Index l = i0 + bi; l < k; ++l) sum -= t_(l11 + i0 + ii, l11 + l) * pt(j0 + jj, l);
            rhs[jj][ii] = sum;
          }
        solve_small(l11 + i0, bi, l22 + j0, bj, rhs);
        for (Index jj = 0; jj < bj; ++jj)
          for (Index ii = 0; ii < bi; ++ii) pt(j0 + jj, i0 + ii) = rhs[jj][ii];
      }
      j0 += bj;
      if (!(pt.middleRows(j0 - bj, bj).cwiseAbs().maxCoeff() <= max_condition_)) return j0;
    }
    return -1;
  }

  // Solves A X - X B = R in place (R holds X on return, as rhs[column][row]), A = T[ia:ia+bi, ...]
  // and B = T[jb:jb+bj, ...] diagonal blocks of order 1 or 2: the Kronecker system of order bi·bj
  // <= 4 by Gaussian elimination with complete pivoting. A pivot below smin (A and B share an
  // eigenvalue to working precision) is replaced by smin, as LAPACK's dlasy2 does: the solution is
  // then huge and the split refused.
  void solve_small(Index ia, Index bi, Index jb, Index bj, double rhs[2][2]) const {
    const int q = static_cast<int>(bi * bj);
    double m[4][4], v[4];
    int col_of[4] = {0, 1, 2, 3};
    // Unknown u = ii + bi·jj stands for X(ii, jj); equation e = ii' + bi·jj'.
    for (Index jj = 0; jj < bj; ++jj)
      for (Index ii = 0; ii < bi; ++ii) {
        const int e = static_cast<int>(ii + bi * jj);
        v[e] = rhs[jj][ii];
        for (Index jj2 = 0; jj2 < bj; ++jj2)
          for (Index ii2 = 0; ii2 < bi; ++ii2) {
            const int u = static_cast<int>(ii2 + bi * jj2);
            double value = jj2 == jj ? t_(ia + ii, ia + ii2) : 0.0;
            if (ii2 == ii) value -= t_(jb + jj2, jb + jj);
            m[e][u] = value;
          }
      }
    for (int c = 0; c < q; ++c) {
      int pr = c, pc = c;
      for (int i = c; i < q; ++i)
        for (int j = c; j < q; ++j)
          if (std::abs(m[i][j]) > std::abs(m[pr][pc])) pr = i, pc = j;
      if (pr != c) {
        for (int j = 0; j < q; ++j) std::swap(m[c][j], m[pr][j]);
        std::swap(v[c], v[pr]);
      }
      if (pc != c) {
        for (int i = 0; i < q; ++i) std::swap(m[i][c], m[i][pc]);
        std::swap(col_of[c], col_of[pc]);
      }
      if (std::abs(m[c][c]) < smin_) m[c][c] = m[c][c] < 0 ? -smin_ : smin_;
      for (int i = c + 1; i < q; ++i) {
        const double f = m[i][c] / m[c][c];
        for (int j = c + 1; j < q; ++j) m[i][j] -= f * m[c][j];
        v[i] -= f * v[c];
      }
    }
    double x[4];
    for (int c = q - 1; c >= 0; --c) {
      double sum = v[c];
      for (int j = c + 1; j < q; ++j) sum -= m[c][j] * x[j];
      x[c] = sum / m[c][c];
    }
    for (int c = 0; c < q; ++c) rhs[col_of[c] / bi][col_of[c] % bi] = x[c];
  }

  // Applies W ← W [I P; 0 I] (zeroing T12) when the accumulated transformation stays within the
  // bound. The cluster's columns of W and rows of W⁻¹ are scaled by α, the rest by β, so that each
  // part has equal norms in W and W⁻¹: a free block-diagonal similarity that keeps κ near its
  // minimum over such scalings (Demmel 1983), so that a split is not refused for a bad scaling.
  bool commit_if_conditioned(Index l11, Index l22, const MatrixXd& p) {
    const Index k = l22 - l11, r = n_ - l22;
    const double c = scale_;
    // New W[0:l22, rest], into a preallocated workspace (a fresh n × r temporary per split costs more
    // in page faults than the arithmetic). Rows from l22 down hold c I.
    auto rest_w = rest_w_.topLeftCorner(l22, r);
    rest_w = w_.block(0, l22, l22, r);
    rest_w.noalias() += w_.block(0, l11, l22, k) * p;
    const auto cluster_w = w_.block(0, l11, l22, k);
    // The cluster's new rows of W⁻¹ are [I, -P] / c; the rest's are I / c.
    const double alpha = std::sqrt(std::sqrt(static_cast<double>(k) + p.squaredNorm()) / c / cluster_w.norm());
    const double beta =
        std::sqrt(std::sqrt(static_cast<double>(r)) / c / std::sqrt(rest_w.squaredNorm() + static_cast<double>(r) * c * c));
    const RowVectorXd cw_cols = alpha * cluster_w.cwiseAbs().colwise().sum();
    const VectorXd cw_rows = alpha * cluster_w.cwiseAbs().rowwise().sum();
    const RowVectorXd p_cols = p.cwiseAbs().colwise().sum() / (alpha * c);
    const VectorXd ci_rows = (1.0 + p.cwiseAbs().rowwise().sum().array()).matrix() / (alpha * c);
    const double w1 = std::max({fixed_w_col_max_, cw_cols.maxCoeff(), beta * (rest_w.cwiseAbs().colwise().sum().maxCoeff() + c)});
    const double winf =
        std::max((fixed_w_rows_.head(l22) + cw_rows + beta * rest_w.cwiseAbs().rowwise().sum()).maxCoeff(), beta * c);
    const double wi_inf = std::max({largest(fixed_wi_rows_.head(l11)), ci_rows.maxCoeff(), 1.0 / (beta * c)});
    const double wi1 = std::max({largest(fixed_wi_cols_.head(l11)),
                                 fixed_wi_cols_.segment(l11, k).maxCoeff() + 1.0 / (alpha * c),
                                 (fixed_wi_cols_.tail(r) + p_cols).maxCoeff() + 1.0 / (beta * c)});
    const double condition = std::sqrt(w1 * winf * wi1 * wi_inf);
    if (!(condition <= max_condition_)) return false;
    w_.block(0, l11, l22, k) *= alpha;
    w_.block(0, l22, l22, r) = beta * rest_w;
    wi_.block(l11, l11, k, k) /= alpha;
    wi_.block(l11, l22, k, r) = -p / (alpha * c);
    scale_ = beta * c;
    for (Index i = l22; i < n_; ++i) w_(i, i) = scale_, wi_(i, i) = 1.0 / scale_;
    t_.block(l11, l22, k, r).setZero();
    fixed_w_col_max_ = std::max(fixed_w_col_max_, cw_cols.maxCoeff());
    fixed_w_rows_.head(l22) += cw_rows;
    fixed_wi_rows_.segment(l11, k) = ci_rows;
    fixed_wi_cols_.segment(l11, k).array() += 1.0 / (alpha * c);
    fixed_wi_cols_.tail(r) += p_cols;
    committed_condition_ = condition;
    return true;
  }

  // Moves the diagonal block starting at row j > l22 up to row l22 by swaps with the block above it,
  // one at a time. Returns the row where the block now starts: l22, or further down when a swap was
  // refused as too ill-conditioned (the blocks passed over then join the cluster as well).
  Index move_block(Index l11, Index l22, Index j) {
    Index at = j;
    while (at > l22) {
      const Index above = block_containing(l22, at - 1);
      if (!swap_blocks(l11, l22, above, at)) return at;
      at = above;
    }
    return l22;
  }

  // Swaps the adjacent diagonal blocks [i, j) and [j, ...) of T by an orthogonal similarity Z
  // (LAPACK dtrexc on their window, of order <= 4), then applies Z to the rest: the rows of T above
  // (zero above l11, as earlier clusters are split off) and the columns right of the window, U, and
  // the finished rows of W and W⁻¹ (on the unfinished part W and W⁻¹ are c I, which commutes with
  // Z). One swap at a time keeps a move over d blocks at O(n d), where one Z for the whole window
  // would cost O(n d²). False, with nothing changed, when LAPACK refuses the swap.
  bool swap_blocks(Index l11, Index l22, Index i, Index j) {
    const Index size = j - i + block_at(j), end = i + size;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4> z =
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>::Identity(size, size);
    const int nn = static_cast<int>(size), ld = static_cast<int>(n_);
    int first = static_cast<int>(j - i) + 1, last = 1, info = 0;
    double work[4];
    dtrexc_("V", &nn, &t_(i, i), &ld, z.data(), &nn, &first, &last, work, &info);
    wasted_ += 2.0 * static_cast<double>(size * size) * static_cast<double>(3 * n_);
    if (info != 0) return false;
    t_.block(l11, i, i - l11, size) = t_.block(l11, i, i - l11, size) * z;
    t_.block(i, end, size, n_ - end) = z.transpose() * t_.block(i, end, size, n_ - end);
    u_.middleCols(i, size) = u_.middleCols(i, size) * z;
    w_.block(0, i, l22, size) = w_.block(0, i, l22, size) * z;
    auto finished_wi = wi_.block(0, i, l11, size);
    fixed_wi_rows_.head(l11) -= finished_wi.cwiseAbs().rowwise().sum();
    finished_wi = finished_wi * z;
    fixed_wi_rows_.head(l11) += finished_wi.cwiseAbs().rowwise().sum();
    fixed_wi_cols_.segment(i, size) = finished_wi.cwiseAbs().colwise().sum();
    return true;
  }

  Index n_;
  MatrixXd t_, u_, w_, wi_;
  MatrixXd rest_w_, pt_;  // workspaces of commit_if_conditioned and try_split
  double scale_ = 1.0;  // c: W = c I and W⁻¹ = I / c on the unfinished part
  double max_condition_;
  double smin_ = 0.0;  // the smallest pivot of solve_small: eps ‖T‖max
  std::vector<Index> sizes_;
  double committed_condition_ = 1.0;
  double wasted_ = 0.0, wasted_budget_ = 0.0;
  // Shares of the finished clusters in the norms: the largest column sum of |W| over their columns,
  // the row sums of |W| over their columns, the row sums of |W⁻¹| over their rows, and the column
  // sums of |W⁻¹| over their rows.
  double fixed_w_col_max_ = 0.0;
  VectorXd fixed_w_rows_;
  VectorXd fixed_wi_rows_;
  RowVectorXd fixed_wi_cols_;
};

}  // namespace

BlockDiagonalSchur block_diagonal_schur(const Eigen::Ref<const Eigen::MatrixXd>& a, double max_condition) {
  require(a.rows() == a.cols(), "block_diagonal_schur",
          "matrix must be square, not " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()));
  require(a.allFinite(), "block_diagonal_schur", "matrix must be finite (no NaN or Inf)");
  require(max_condition >= 1.0, "block_diagonal_schur", "the condition bound must be >= 1");
  if (a.rows() == 0) return {};
  RealSchurForm schur = real_schur(a);
  if (!schur.converged) throw NumericError("block_diagonal_schur: the Schur decomposition did not converge");
  Reduction reduction(std::move(schur.t), std::move(schur.u), max_condition);
  reduction.run();
  return reduction.result();
}

}  // namespace ctl
