// src/model/channel_grid.hpp (private) — MIMO algebra shared by transfer functions and zero-pole-gain
// models: a p × m grid of SISO channels with one total delay per channel. Sums and products are
// formed channel by channel; a delay survives as long as every term of a channel carries the same
// delay (otherwise the result needs internal delays, which only state space has: the caller gets
// std::nullopt and the LTI layer falls back to ss).
#pragma once

#include <Eigen/Core>
#include <ctl/core/error.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ctl::detail {

template <typename Channel>
struct ChannelGrid {
  std::vector<std::vector<Channel>> channels;  // p rows of m
  Eigen::MatrixXd delay;                       // p × m, total delay per channel
  double ts = 0.0;
  Eigen::Index rows() const { return delay.rows(); }
  Eigen::Index cols() const { return delay.cols(); }
};

/// Why an operation has no transfer-function/zpk result: the delays of a channel's terms differ.
struct DelayConflict {};

// Ops must provide: static Channel zero(); static bool is_zero(const Channel&);
// static Channel add(const Channel&, const Channel&); static Channel multiply(const Channel&, const Channel&).

/// Adds a term (value with its delay) into an accumulating channel; false when delays conflict.
template <typename Ops, typename Channel>
bool accumulate(Channel& sum, double& sum_delay, bool& empty, const Channel& term, double term_delay) {
  if (Ops::is_zero(term)) return true;
  if (empty) {
    sum = term;
    sum_delay = term_delay;
    empty = false;
    return true;
  }
  if (sum_delay != term_delay) return false;
  sum = Ops::add(sum, term);
  return true;
}

/// Elementwise a + b (same sizes); nullopt on a delay conflict.
template <typename Ops, typename Channel>
std::optional<ChannelGrid<Channel>> grid_add(const ChannelGrid<Channel>& a, const ChannelGrid<Channel>& b, double ts) {
  ChannelGrid<Channel> r{std::vector<std::vector<Channel>>(a.rows(), std::vector<Channel>(a.cols(), Ops::zero())),
                         Eigen::MatrixXd::Zero(a.rows(), a.cols()), ts};
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      bool empty = true;
      Channel& c = r.channels[i][j];
      if (!accumulate<Ops>(c, r.delay(i, j), empty, a.channels[i][j], a.delay(i, j)) ||
          !accumulate<Ops>(c, r.delay(i, j), empty, b.channels[i][j], b.delay(i, j)))
        return std::nullopt;
    }
  return r;
}

/// Matrix product a · b (a.cols() == b.rows()); nullopt on a delay conflict.
template <typename Ops, typename Channel>
std::optional<ChannelGrid<Channel>> grid_multiply(const ChannelGrid<Channel>& a, const ChannelGrid<Channel>& b,
                                                  double ts) {
  ChannelGrid<Channel> r{std::vector<std::vector<Channel>>(a.rows(), std::vector<Channel>(b.cols(), Ops::zero())),
                         Eigen::MatrixXd::Zero(a.rows(), b.cols()), ts};
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      bool empty = true;
      for (Eigen::Index k = 0; k < a.cols(); ++k) {
        if (Ops::is_zero(a.channels[i][k]) || Ops::is_zero(b.channels[k][j])) continue;
        const Channel term = Ops::multiply(a.channels[i][k], b.channels[k][j]);
        if (!accumulate<Ops>(r.channels[i][j], r.delay(i, j), empty, term, a.delay(i, k) + b.delay(k, j)))
          return std::nullopt;
      }
    }
  return r;
}

/// Every channel of a scaled by the SISO channel s (MATLAB's scalar expansion of products).
template <typename Ops, typename Channel>
ChannelGrid<Channel> grid_scale(const ChannelGrid<Channel>& a, const Channel& s, double s_delay, double ts) {
  ChannelGrid<Channel> r = a;
  r.ts = ts;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      r.channels[i][j] = Ops::multiply(s, a.channels[i][j]);
      r.delay(i, j) += s_delay;
    }
  return r;
}

/// A 1 × 1 grid repeated to rows × cols (scalar expansion of sums).
template <typename Channel>
ChannelGrid<Channel> grid_broadcast(const ChannelGrid<Channel>& s, Eigen::Index rows, Eigen::Index cols) {
  return {std::vector<std::vector<Channel>>(rows, std::vector<Channel>(cols, s.channels[0][0])),
          Eigen::MatrixXd::Constant(rows, cols, s.delay(0, 0)), s.ts};
}

/// Block diagonal [a 0; 0 b].
template <typename Ops, typename Channel>
ChannelGrid<Channel> grid_append(const ChannelGrid<Channel>& a, const ChannelGrid<Channel>& b, double ts) {
  const Eigen::Index p = a.rows() + b.rows(), m = a.cols() + b.cols();
  ChannelGrid<Channel> r{std::vector<std::vector<Channel>>(p, std::vector<Channel>(m, Ops::zero())),
                         Eigen::MatrixXd::Zero(p, m), ts};
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) r.channels[i][j] = a.channels[i][j], r.delay(i, j) = a.delay(i, j);
  for (Eigen::Index i = 0; i < b.rows(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j)
      r.channels[a.rows() + i][a.cols() + j] = b.channels[i][j], r.delay(a.rows() + i, a.cols() + j) = b.delay(i, j);
  return r;
}

/// Splits total channel delays into input delays (the common part of each column), output delays (the
/// common part of each row of what is left) and io delays, ignoring zero channels whose delay is
/// meaningless. Every part is >= 0 and in + out + io equals the total on the nonzero channels.
struct DelaySplit {
  Eigen::VectorXd input, output;
  Eigen::MatrixXd io;
};
inline DelaySplit split_delays(const Eigen::MatrixXd& total, const std::vector<std::vector<bool>>& zero) {
  const Eigen::Index p = total.rows(), m = total.cols();
  DelaySplit s{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(p), Eigen::MatrixXd::Zero(p, m)};
  for (Eigen::Index j = 0; j < m; ++j) {
    bool any = false;
    for (Eigen::Index i = 0; i < p; ++i)
      if (!zero[i][j]) s.input(j) = any ? std::min(s.input(j), total(i, j)) : total(i, j), any = true;
  }
  for (Eigen::Index i = 0; i < p; ++i) {
    bool any = false;
    for (Eigen::Index j = 0; j < m; ++j)
      if (!zero[i][j]) {
        const double rest = total(i, j) - s.input(j);
        s.output(i) = any ? std::min(s.output(i), rest) : rest;
        any = true;
      }
  }
  for (Eigen::Index i = 0; i < p; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      if (!zero[i][j]) s.io(i, j) = std::max(0.0, total(i, j) - s.input(j) - s.output(i));
  return s;
}

}  // namespace ctl::detail
