#include <ctl/freq/freqresp.hpp>

#include <cmath>
#include <complex>
#include <ctl/core/dense.hpp>
#include <ctl/core/error.hpp>
#include <ctl/freq/frequency_evaluator.hpp>
#include <ctl/freq/frequency_grid.hpp>
#include <functional>
#include <limits>
#include <numbers>

namespace ctl {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

void check_frequencies(const char* function, const Eigen::Ref<const Eigen::VectorXd>& w, bool nonnegative) {
  if (nonnegative)
    require(w.allFinite() && (w.size() == 0 || w.minCoeff() >= 0.0), function,
            "frequencies must be finite and >= 0");
  else
    require(w.allFinite(), function, "frequencies must be finite (no NaN or Inf)");
}

// H(jω) (or H(e^{jωTs})) of a model at one frequency: the state-space evaluator, or the polynomials of
// an improper transfer function evaluated directly.
using ResponseAt = std::function<Eigen::MatrixXcd(double)>;

std::vector<Eigen::MatrixXcd> respond(const ResponseAt& at, const Eigen::Ref<const Eigen::VectorXd>& w) {
  std::vector<Eigen::MatrixXcd> h;
  h.reserve(static_cast<std::size_t>(w.size()));
  for (Eigen::Index k = 0; k < w.size(); ++k) h.push_back(at(w(k)));
  return h;
}

std::vector<Eigen::MatrixXcd> respond(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  const FrequencyEvaluator evaluator(sys);
  return respond([&](double x) { return evaluator.at_frequency(x); }, w);
}

// Wraps an angle into (-π, π].
double wrap(double x) {
  double r = std::remainder(x, 2.0 * kPi);
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

// The phase (radians) of every channel at w0, continued from the low-frequency asymptote K (jω)^r:
// evaluated on a logarithmic path from w0·1e-4 up to w0 and unwrapped along it.
Eigen::MatrixXd low_frequency_reference(const ResponseAt& at, Eigen::Index p, Eigen::Index m, double w0) {
  Eigen::MatrixXd reference = Eigen::MatrixXd::Zero(p, m);
  if (!(w0 > 0.0)) return reference;
  const double start = w0 * 1e-4;
  const Eigen::MatrixXcd h1 = at(start), h2 = at(2.0 * start);
  Eigen::MatrixXd phase(p, m);
  for (Eigen::Index i = 0; i < p; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      const double a1 = std::abs(h1(i, j)), a2 = std::abs(h2(i, j));
      double slope = 0.0;
      if (a1 > 0 && a2 > 0 && std::isfinite(a1) && std::isfinite(a2)) slope = std::log2(a2 / a1);
      const double r = std::round(slope);
      // K (jω)^r has phase r·π/2, plus π when the real gain K is negative.
      double anchor = r * kPi / 2.0;
      if (std::abs(wrap(std::arg(h1(i, j)) - anchor)) > kPi / 2.0) anchor += kPi;
      phase(i, j) = anchor + wrap(std::arg(h1(i, j)) - anchor);
    }
  const int steps = 160;  // 40 per decade over four decades
  for (int k = 1; k <= steps; ++k) {
    const Eigen::MatrixXcd h = at(start * std::pow(1e4, static_cast<double>(k) / steps));
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index j = 0; j < m; ++j) phase(i, j) += wrap(std::arg(h(i, j)) - phase(i, j));
  }
  return phase;
}

bool has_phase(const Complex& h) { return std::isfinite(std::abs(h)) && h != 0.0; }

// The largest wrapped turn of any channel from `phase` to the samples h (radians).
double largest_turn(const Eigen::MatrixXcd& h, const Eigen::MatrixXd& phase) {
  double turn = 0.0;
  for (Eigen::Index k = 0; k < h.size(); ++k)
    if (has_phase(h(k))) turn = std::max(turn, std::abs(wrap(std::arg(h(k)) - phase(k))));
  return turn;
}

void advance(const Eigen::MatrixXcd& h, Eigen::MatrixXd& phase) {
  for (Eigen::Index k = 0; k < h.size(); ++k)
    if (has_phase(h(k))) phase(k) += wrap(std::arg(h(k)) - phase(k));
}

// Carries the phase (radians, p × m) from frequency a to b, where h = hb. Two samples alone cannot
// tell a turn of -30° from one of -390°, so the interval is split (geometrically) until it spans at
// most 1/40 decade and each half turns by at most 60°: sparse user frequencies (bode(sys, [0.01 1
// 100]) of 1/(s+1)^10, or a delay) then get the continuous phase, not one wrapped by ±360°. Dense
// grids whose steps turn by under 30° pass at once. A sample at a pole or a zero (no phase) carries
// the previous value on.
void continue_phase(const ResponseAt& at, double a, double b, const Eigen::MatrixXcd& hb, Eigen::MatrixXd& phase,
                    int depth) {
  const bool short_step = a == 0.0 || b <= a * std::pow(10.0, 1.0 / 40.0);
  if (depth == 0 || !(b > a) || (short_step && largest_turn(hb, phase) <= kPi / 6.0)) {
    advance(hb, phase);
    return;
  }
  const double middle = a > 0.0 ? std::sqrt(a * b) : 0.5 * b;
  const Eigen::MatrixXcd hm = at(middle);
  if (short_step) {
    Eigen::MatrixXd half = phase;
    if (largest_turn(hm, half) <= kPi / 3.0) {
      advance(hm, half);
      if (largest_turn(hb, half) <= kPi / 3.0) {
        advance(hb, half);
        phase = half;
        return;
      }
    }
  }
  continue_phase(at, a, middle, hm, phase, depth - 1);
  continue_phase(at, middle, b, hb, phase, depth - 1);
}

BodeResponse bode_data(const ResponseAt& at, Eigen::Index p, Eigen::Index m, const Eigen::Ref<const Eigen::VectorXd>& w) {
  const std::vector<Eigen::MatrixXcd> h = respond(at, w);
  const Eigen::Index n = w.size();
  BodeResponse r;
  r.w = w;
  r.magnitude.assign(static_cast<std::size_t>(n), Eigen::MatrixXd(p, m));
  r.phase.assign(static_cast<std::size_t>(n), Eigen::MatrixXd(p, m));
  if (n == 0) return r;
  // The branch comes from the low-frequency asymptote; a grid starting at ω = 0 takes it just above 0
  // (there an integrator has no phase, and 1/s³ must still start at -270°).
  double anchor = w(0);
  for (Eigen::Index k = 0; anchor == 0.0 && k < n; ++k)
    if (w(k) > 0.0) anchor = w(k) * 1e-6;
  Eigen::MatrixXd phase = low_frequency_reference(at, p, m, anchor);
  // The reference is the phase at w(0) itself: place each channel's sample on its branch.
  for (Eigen::Index k = 0; k < phase.size(); ++k)
    if (has_phase(h[0](k))) phase(k) += wrap(std::arg(h[0](k)) - phase(k));
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::MatrixXcd& hk = h[static_cast<std::size_t>(k)];
    if (k > 0) continue_phase(at, w(k - 1), w(k), hk, phase, 24);
    r.magnitude[static_cast<std::size_t>(k)] = hk.cwiseAbs();
    r.phase[static_cast<std::size_t>(k)] = phase * (180.0 / kPi);
  }
  return r;
}

BodeResponse bode_data(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  const FrequencyEvaluator evaluator(sys);
  return bode_data([&](double x) { return evaluator.at_frequency(x); }, sys.outputs(), sys.inputs(), w);
}

// num(s)/den(s) of every channel times its total delay, at s = jω; Inf at a pole, as evalfr.
ResponseAt transfer_function_response(const TransferFunction& sys) {
  const Eigen::MatrixXd delay = sys.total_delay();
  const double ts = sys.ts() > 0 ? sys.ts() : 1.0;
  const bool discrete = sys.is_discrete();
  return [sys, delay, ts, discrete](double w) {
    const Complex s = discrete ? std::exp(Complex(0.0, w * ts)) : Complex(0.0, w);
    Eigen::MatrixXcd h(sys.outputs(), sys.inputs());
    for (Eigen::Index i = 0; i < h.rows(); ++i)
      for (Eigen::Index j = 0; j < h.cols(); ++j) {
        const Complex num = sys.numerator(i, j).evaluate(s), den = sys.denominator(i, j).evaluate(s);
        Complex value = den == 0.0 ? Complex(std::numeric_limits<double>::infinity(), 0.0) : num / den;
        if (delay(i, j) != 0.0) value *= discrete ? std::pow(s, -delay(i, j)) : std::exp(-s * delay(i, j));
        h(i, j) = value;
      }
    return h;
  };
}

SigmaResponse singular_values(const std::vector<Eigen::MatrixXcd>& h, Eigen::Index p, Eigen::Index m,
                              const Eigen::Ref<const Eigen::VectorXd>& w) {
  SigmaResponse r;
  r.w = w;
  r.sv.resize(std::min(p, m), w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const Eigen::MatrixXcd& g = h[static_cast<std::size_t>(k)];
    if (!g.allFinite()) {
      r.sv.col(k).setConstant(std::numeric_limits<double>::infinity());
      continue;
    }
    r.sv.col(k) = ctl::singular_values(g);
  }
  return r;
}

}  // namespace

Eigen::VectorXd unwrap_phase(const Eigen::Ref<const Eigen::VectorXcd>& h, double reference_phase) {
  Eigen::VectorXd phase(h.size());
  for (Eigen::Index k = 0; k < h.size(); ++k) {
    const double raw = std::arg(h(k));
    const double previous = k == 0 ? reference_phase : phase(k - 1);
    // A sample at a pole (Inf) or exactly zero has no phase: carry the previous one on.
    phase(k) = std::isfinite(raw) && std::isfinite(std::abs(h(k))) ? previous + wrap(raw - previous) : previous;
  }
  return phase;
}

std::vector<Eigen::MatrixXcd> freqresp(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("freqresp", w, false);
  return respond(sys, w);
}

BodeResponse bode(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("bode", w, true);
  return bode_data(sys, w);
}

BodeResponse bode(const StateSpace& sys) { return bode_data(sys, frequency_grid(sys)); }

std::vector<Eigen::MatrixXd> bodemag(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("bodemag", w, true);
  std::vector<Eigen::MatrixXd> mag;
  for (const Eigen::MatrixXcd& h : respond(sys, w)) mag.push_back(h.cwiseAbs());
  return mag;
}

NyquistResponse nyquist(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("nyquist", w, false);
  NyquistResponse r;
  r.w = w;
  for (const Eigen::MatrixXcd& h : respond(sys, w)) {
    r.real.push_back(h.real());
    r.imag.push_back(h.imag());
  }
  return r;
}

NyquistResponse nyquist(const StateSpace& sys) { return nyquist(sys, frequency_grid(sys)); }

BodeResponse nichols(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("nichols", w, true);
  return bode_data(sys, w);
}

BodeResponse nichols(const StateSpace& sys) { return bode_data(sys, frequency_grid(sys)); }

SigmaResponse sigma(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("sigma", w, false);
  return singular_values(respond(sys, w), sys.outputs(), sys.inputs(), w);
}

SigmaResponse sigma(const StateSpace& sys) { return sigma(sys, frequency_grid(sys)); }

std::vector<Eigen::MatrixXcd> freqresp(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("freqresp", w, false);
  return respond(transfer_function_response(sys), w);
}

BodeResponse bode(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("bode", w, true);
  return bode_data(transfer_function_response(sys), sys.outputs(), sys.inputs(), w);
}

std::vector<Eigen::MatrixXd> bodemag(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("bodemag", w, true);
  std::vector<Eigen::MatrixXd> mag;
  for (const Eigen::MatrixXcd& h : respond(transfer_function_response(sys), w)) mag.push_back(h.cwiseAbs());
  return mag;
}

NyquistResponse nyquist(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("nyquist", w, false);
  NyquistResponse r;
  r.w = w;
  for (const Eigen::MatrixXcd& h : respond(transfer_function_response(sys), w)) {
    r.real.push_back(h.real());
    r.imag.push_back(h.imag());
  }
  return r;
}

BodeResponse nichols(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("nichols", w, true);
  return bode_data(transfer_function_response(sys), sys.outputs(), sys.inputs(), w);
}

SigmaResponse sigma(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w) {
  check_frequencies("sigma", w, false);
  return singular_values(respond(transfer_function_response(sys), w), sys.outputs(), sys.inputs(), w);
}

}  // namespace ctl
