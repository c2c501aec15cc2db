// include/ctl/freq/freqresp.hpp — frequency responses: freqresp, bode, bodemag, nyquist, nichols, sigma.
// A p × m × N response (outputs × inputs × frequencies, as MATLAB's arrays) is stored as N matrices.
#pragma once

#include <Eigen/Core>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <vector>

namespace ctl {

/// H(jω_k) for continuous models, H(e^{jω_k Ts}) for discrete ones (Ts = -1 taken as 1), delays
/// included exactly: result[k] is p × m. Entries are Inf at poles on the axis. One O(n³) reduction of A
/// (block-diagonal modal form from 16 states on, Hessenberg form below), then O(n) per frequency for
/// separated modes, O(n²) at most (see FrequencyEvaluator).
/// @param w N frequencies in rad/s, finite
/// @throws InputError "freqresp: frequencies must be finite (no NaN or Inf)"
std::vector<Eigen::MatrixXcd> freqresp(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w);

struct BodeResponse {
  std::vector<Eigen::MatrixXd> magnitude;  // N matrices p × m, |H| (absolute, not dB)
  std::vector<Eigen::MatrixXd> phase;      // N matrices p × m, degrees, unwrapped along ω
  Eigen::VectorXd w;                       // N frequencies, rad/s
};

/// Bode magnitude and phase, as MATLAB's [mag, phase, w] = bode(sys, w). The phase of each channel is
/// unwrapped continuously along ω and anchored at low frequency the way MATLAB draws it: near ω → 0 a
/// response behaves as K (jω)^r, whose phase is taken as 90 r (plus 180 when K < 0) and followed
/// continuously up to w(0) (so 1/s³ starts at -270°, not +90°). Delay phase is included.
/// @param w N frequencies in rad/s, finite and >= 0
/// @throws InputError "bode: frequencies must be finite and >= 0"
BodeResponse bode(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
/// The same on the automatic grid of frequency_grid(sys).
BodeResponse bode(const StateSpace& sys);

/// Magnitude only (|H|, absolute), as MATLAB's bodemag's data; same frequencies rules as bode.
std::vector<Eigen::MatrixXd> bodemag(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w);

struct NyquistResponse {
  std::vector<Eigen::MatrixXd> real;  // N matrices p × m, Re H
  std::vector<Eigen::MatrixXd> imag;  // N matrices p × m, Im H
  Eigen::VectorXd w;                  // N frequencies
};
/// [re, im, w] = nyquist(sys, w).
/// @throws InputError "nyquist: frequencies must be finite (no NaN or Inf)"
NyquistResponse nyquist(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
NyquistResponse nyquist(const StateSpace& sys);

/// [mag, phase, w] = nichols(sys, w): the data of bode, plotted as gain (dB) against phase.
/// @throws InputError "nichols: frequencies must be finite and >= 0"
BodeResponse nichols(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
BodeResponse nichols(const StateSpace& sys);

struct SigmaResponse {
  Eigen::MatrixXd sv;  // min(p, m) × N singular values of H(jω_k), descending in each column
  Eigen::VectorXd w;   // N frequencies
};
/// [sv, w] = sigma(sys, w): singular values of the frequency response (JacobiSVD per frequency).
/// @throws InputError "sigma: frequencies must be finite (no NaN or Inf)"
SigmaResponse sigma(const StateSpace& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
SigmaResponse sigma(const StateSpace& sys);

/// The same responses of a transfer function evaluated directly, num(s)/den(s) per channel with its
/// delays, so that improper models (a PD controller Kp + Kd s, a lead written as s + 1), which have no
/// state-space realization, still have Bode, Nyquist and Nichols diagrams, as in MATLAB. Proper
/// models are better served by the state-space forms (better conditioned for high orders).
/// @throws InputError as the state-space forms
std::vector<Eigen::MatrixXcd> freqresp(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
BodeResponse bode(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
std::vector<Eigen::MatrixXd> bodemag(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
NyquistResponse nyquist(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
BodeResponse nichols(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w);
SigmaResponse sigma(const TransferFunction& sys, const Eigen::Ref<const Eigen::VectorXd>& w);

/// The phases (radians) of consecutive samples h unwrapped so that neighbours differ by at most π, as
/// MATLAB's unwrap(angle(h)); the first sample keeps angle(h(0)) + 2π·k with k chosen so that it lies
/// within π of reference_phase.
Eigen::VectorXd unwrap_phase(const Eigen::Ref<const Eigen::VectorXcd>& h, double reference_phase = 0.0);

}  // namespace ctl
