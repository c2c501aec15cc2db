// include/ctl/freq/decibel.hpp — conversions between magnitudes and decibels (20 log10).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace ctl {

/// 20 log10(magnitude), as MATLAB's mag2db (-Inf for 0, NaN for negative magnitudes).
inline double mag2db(double magnitude) { return magnitude < 0 ? std::nan("") : 20.0 * std::log10(magnitude); }
/// 10^(db / 20), as MATLAB's db2mag.
inline double db2mag(double db) { return std::pow(10.0, db / 20.0); }

inline Eigen::MatrixXd mag2db(const Eigen::Ref<const Eigen::MatrixXd>& magnitude) {
  return magnitude.unaryExpr([](double x) { return mag2db(x); });
}
inline Eigen::MatrixXd db2mag(const Eigen::Ref<const Eigen::MatrixXd>& db) {
  return db.unaryExpr([](double x) { return db2mag(x); });
}

}  // namespace ctl
