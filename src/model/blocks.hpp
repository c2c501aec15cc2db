// src/model/blocks.hpp (private) — concatenation of matrices that may have no rows or columns.
// Eigen's comma initializer asserts on empty blocks, and models with no states, inputs or internal
// delays produce them all the time.
#pragma once

#include <Eigen/Core>

namespace ctl::detail {

/// [a b]; a and b have the same number of rows.
inline Eigen::MatrixXd hcat(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd r(a.rows(), a.cols() + b.cols());
  r.leftCols(a.cols()) = a;
  r.rightCols(b.cols()) = b;
  return r;
}

/// [a; b]; a and b have the same number of columns.
inline Eigen::MatrixXd vcat(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd r(a.rows() + b.rows(), a.cols());
  r.topRows(a.rows()) = a;
  r.bottomRows(b.rows()) = b;
  return r;
}

/// [a b; c d].
inline Eigen::MatrixXd block2(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                              const Eigen::MatrixXd& d) {
  Eigen::MatrixXd r(a.rows() + c.rows(), a.cols() + b.cols());
  r.topLeftCorner(a.rows(), a.cols()) = a;
  r.topRightCorner(b.rows(), b.cols()) = b;
  r.bottomLeftCorner(c.rows(), c.cols()) = c;
  r.bottomRightCorner(d.rows(), d.cols()) = d;
  return r;
}

/// [a; b] for vectors.
template <typename Vector>
Vector stack(const Vector& a, const Vector& b) {
  Vector r(a.size() + b.size());
  r.head(a.size()) = a;
  r.tail(b.size()) = b;
  return r;
}

}  // namespace ctl::detail
