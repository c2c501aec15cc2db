#include <ctl/core/real_schur.hpp>

#include <algorithm>
#include <vector>

extern "C" {
void dgees_(const char* jobvs, const char* sort, int (*select)(const double*, const double*), const int* n, double* a,
            const int* lda, int* sdim, double* wr, double* wi, double* vs, const int* ldvs, double* work,
            const int* lwork, int* bwork, int* info);
}

namespace ctl {

RealSchurForm real_schur(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  const int n = static_cast<int>(a.rows());
  RealSchurForm r{a, Eigen::MatrixXd(n, n), true};
  if (n == 0) return r;
  std::vector<double> wr(n), wi(n);
  int sdim = 0, info = 0, lwork = -1;
  double query = 0;
  dgees_("V", "N", nullptr, &n, r.t.data(), &n, &sdim, wr.data(), wi.data(), r.u.data(), &n, &query, &lwork, nullptr,
         &info);
  std::vector<double> work(static_cast<std::size_t>(std::max(static_cast<int>(query), 3 * n)));
  lwork = static_cast<int>(work.size());
  dgees_("V", "N", nullptr, &n, r.t.data(), &n, &sdim, wr.data(), wi.data(), r.u.data(), &n, work.data(), &lwork,
         nullptr, &info);
  r.converged = info == 0;
  for (int j = 0; j < n; ++j)
    for (int i = j + 2; i < n; ++i) r.t(i, j) = 0.0;
  return r;
}

}  // namespace ctl
