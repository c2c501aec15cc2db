// src/model/delay_checks.hpp — private: the delay checks tf and zpk share (same wording as ss).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <ctl/core/error.hpp>
#include <ctl/model/sample_time.hpp>
#include <string>

namespace ctl::detail {

/// @throws InputError "<function>: <what> must have R entries, not K" / "... must be finite and >= 0" /
/// "... of a discrete model must be a whole number of samples"
inline void check_delays(const char* function, const Eigen::Ref<const Eigen::MatrixXd>& delay, Eigen::Index rows,
                         Eigen::Index cols, double ts, const char* what) {  // cols < 0: a vector of rows
  if (cols < 0) {  // a vector
    require(delay.size() == rows, function,
            std::string(what) + " must have " + std::to_string(rows) + " entries, not " +
                std::to_string(delay.size()));
  } else {
    require(delay.rows() == rows && delay.cols() == cols, function,
            std::string(what) + " must be " + std::to_string(rows) + "x" + std::to_string(cols) + ", not " +
                std::to_string(delay.rows()) + "x" + std::to_string(delay.cols()));
  }
  for (Eigen::Index i = 0; i < delay.size(); ++i) {
    const double value = delay.data()[i];
    require(std::isfinite(value) && value >= 0.0, function, std::string(what) + " must be finite and >= 0");
    if (is_discrete_sample_time(ts))
      require(value == std::round(value), function,
              std::string(what) + " of a discrete model must be a whole number of samples");
  }
}

}  // namespace ctl::detail
