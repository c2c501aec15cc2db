// include/ctl/time/lsiminfo.hpp — characteristics of a general response, as MATLAB's lsiminfo.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace ctl {

struct LsimInfo {
  double settling_time = std::numeric_limits<double>::quiet_NaN();  // see lsiminfo
  double min = std::numeric_limits<double>::quiet_NaN();             // smallest sample
  double min_time = std::numeric_limits<double>::quiet_NaN();        // its (first) time
  double max = std::numeric_limits<double>::quiet_NaN();             // largest sample
  double max_time = std::numeric_limits<double>::quiet_NaN();        // its (first) time
};

/// Characteristics of the response samples y(t_k):
///   SettlingTime  first time T with |y(t) - y_final| <= threshold · max_t |y(t) - y_final| for all t >= T,
///                 located by linear interpolation between the last sample outside the band and the next
///                 (0 when y never leaves the band; NaN when y_final is not finite);
///   Min, MinTime, Max, MaxTime  extreme samples and their first times.
/// @param y        N samples;  t  N increasing times
/// @param y_final  steady-state value; NaN means the last sample
/// @param threshold  SettlingTimeThreshold in (0, 1)
/// @throws InputError "lsiminfo: y and t must have the same length (N and M)", "lsiminfo: t must be increasing",
///         "lsiminfo: SettlingTimeThreshold must be in (0, 1)"
LsimInfo lsiminfo(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& t,
                  double y_final = std::numeric_limits<double>::quiet_NaN(), double threshold = 0.02);

}  // namespace ctl
