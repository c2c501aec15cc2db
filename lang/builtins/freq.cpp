// lang/builtins/freq.cpp — frequency responses and margins: freqresp bode bodemag nyquist nichols sigma
// margin allmargin bandwidth h2norm hinfnorm (norm(sys) and norm(sys, Inf) forward here) mag2db db2mag.
// Responses come back in MATLAB's shapes: p × m × N arrays (1 × 1 × N for SISO), w as N × 1.
// Without output arguments bode, bodemag, nyquist, nichols, sigma and margin draw into the current figure.
#include <ctl/freq/bandwidth.hpp>
#include <ctl/freq/decibel.hpp>
#include <ctl/freq/frequency_grid.hpp>
#include <ctl/freq/freqresp.hpp>
#include <ctl/freq/margin.hpp>
#include <ctl/freq/norm.hpp>
#include <ctl/model/conversions.hpp>
#include <lang/builtins/builtins.hpp>
#include <lang/figures.hpp>
#include <lang/line_options.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <variant>

namespace ctl::lang {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// A model as the response builtins see it: its state-space realization or, for an improper continuous
// transfer function or zpk model (a PD controller, s + 1), which has none, the transfer function
// itself, evaluated directly, as MATLAB draws bode(tf([1 1], 1)).
struct Subject {
  std::variant<StateSpace, TransferFunction> model;
  Index outputs() const { return std::visit([](const auto& m) { return m.outputs(); }, model); }
  Index inputs() const { return std::visit([](const auto& m) { return m.inputs(); }, model); }
};

Subject subject_of(const Model& model, const char* caller) {
  try {
    return {proper_state_space(model, caller)};
  } catch (const InputError&) {
    if (std::holds_alternative<StateSpace>(model)) throw;
    TransferFunction tf = std::holds_alternative<TransferFunction>(model)
                              ? std::get<TransferFunction>(model)
                              : to_transfer_function(std::get<ZeroPoleGain>(model));
    if (tf.is_discrete())
      fail(caller, "the discrete model is improper (not causal: more zeros than poles); " + std::string(caller) +
                       " needs a proper model");
    return {std::move(tf)};
  }
}

// Frequencies that resolve an improper transfer function: its poles and zeros are the zeros and poles
// of the reciprocal of each improper channel, which is proper (delays only add phase, left out here).
VectorXd improper_grid(const TransferFunction& tf) {
  std::vector<double> w;
  for (Index i = 0; i < tf.outputs(); ++i)
    for (Index j = 0; j < tf.inputs(); ++j) {
      const Polynomial& num = tf.numerator(i, j);
      const Polynomial& den = tf.denominator(i, j);
      if (num.degree() < 0) continue;
      const TransferFunction channel = num.degree() > den.degree() ? TransferFunction(den, num) : TransferFunction(num, den);
      const VectorXd g = frequency_grid(to_state_space(channel));
      w.insert(w.end(), g.data(), g.data() + g.size());
    }
  if (w.empty()) return frequency_grid(StateSpace::gain(MatrixXd::Zero(1, 1)));
  return Eigen::Map<VectorXd>(w.data(), static_cast<Index>(w.size()));
}

VectorXd grid_of(const Subject& subject) {
  if (const auto* ss = std::get_if<StateSpace>(&subject.model)) return frequency_grid(*ss);
  return improper_grid(std::get<TransferFunction>(subject.model));
}

BodeResponse bode_of(const Subject& s, const VectorXd& w) {
  return std::visit([&](const auto& m) { return bode(m, w); }, s.model);
}
BodeResponse nichols_of(const Subject& s, const VectorXd& w) {
  return std::visit([&](const auto& m) { return nichols(m, w); }, s.model);
}
NyquistResponse nyquist_of(const Subject& s, const VectorXd& w) {
  return std::visit([&](const auto& m) { return nyquist(m, w); }, s.model);
}
SigmaResponse sigma_of(const Subject& s, const VectorXd& w) {
  return std::visit([&](const auto& m) { return sigma(m, w); }, s.model);
}

struct FrequencyArguments {
  std::vector<Subject> systems;
  std::vector<std::string> names;  // legend entries: the variables' names, as MATLAB shows them
  std::vector<std::optional<plot::LineSpec>> specs;
  std::optional<VectorXd> w;                      // explicit frequencies
  std::optional<std::pair<double, double>> range;  // {wmin, wmax}
};

FrequencyArguments read_arguments(const Context& context, std::span<const Value> args, const char* name) {
  FrequencyArguments out;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const Value& a = args[k];
    if (a.is_model()) {
      if (out.w || out.range) fail(name, "the frequencies must come after the models");
      out.systems.push_back(subject_of(a.model_data(), name));
      out.names.push_back(system_label(context, k, out.systems.size()));
      out.specs.emplace_back();
      continue;
    }
    if (auto spec = line_spec_argument(a); spec && !out.systems.empty()) {
      out.specs.back() = spec;
      continue;
    }
    if (out.systems.empty()) fail(name, "the first argument must be a model");
    if (out.w || out.range) fail(name, "too many frequency arguments");
    if (a.is_cell()) {
      const CellArray& c = a.cell_data();
      if (c.elements.size() != 2) fail(name, "the frequency range must be a cell {wmin, wmax}");
      const double lo = to_scalar(c.elements[0], name, "wmin"), hi = to_scalar(c.elements[1], name, "wmax");
      if (!(lo > 0 && hi > lo && std::isfinite(hi))) fail(name, "the frequency range must satisfy 0 < wmin < wmax < Inf");
      out.range = {lo, hi};
    } else {
      out.w = to_vector(a, name, "the frequency vector");
    }
  }
  if (out.systems.empty()) fail(name, "not enough input arguments");
  return out;
}

// The frequencies for the models: the given vector, or one automatic grid covering all of them
// (restricted to {wmin, wmax} when given), so that several systems share the axis.
VectorXd frequencies(const FrequencyArguments& a) {
  if (a.w) return *a.w;
  std::vector<double> w;
  double lo = a.range ? a.range->first : 0, hi = a.range ? a.range->second : 0;
  for (const Subject& sys : a.systems) {
    const VectorXd g = grid_of(sys);
    w.insert(w.end(), g.data(), g.data() + g.size());
  }
  if (a.range) {
    for (int k = 0; k <= 200; ++k) w.push_back(lo * std::pow(hi / lo, k / 200.0));
    std::erase_if(w, [&](double x) { return x < lo || x > hi; });
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return Eigen::Map<VectorXd>(w.data(), static_cast<Index>(w.size()));
}

Value stack(const std::vector<MatrixXd>& pages, Index rows, Index cols) {
  std::vector<double> data;
  for (const auto& page : pages) data.insert(data.end(), page.data(), page.data() + page.size());
  return Value::array(Dims{rows, cols, static_cast<Index>(pages.size())}, std::move(data));
}

Value stack_complex(const std::vector<Eigen::MatrixXcd>& pages, Index rows, Index cols) {
  std::vector<double> re, im;
  bool complex = false;
  for (const auto& page : pages)
    for (Index k = 0; k < page.size(); ++k) {
      re.push_back(page.data()[k].real());
      im.push_back(page.data()[k].imag());
      complex = complex || page.data()[k].imag() != 0.0;
    }
  if (!complex) im.clear();
  return Value::array(Dims{rows, cols, static_cast<Index>(pages.size())}, std::move(re), std::move(im));
}

std::vector<double> as_std(const VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::vector<double> channel(const std::vector<MatrixXd>& pages, Index i, Index j, bool db) {
  std::vector<double> out;
  for (const auto& page : pages) out.push_back(db ? mag2db(page(i, j)) : page(i, j));
  return out;
}

std::string series_name(const FrequencyArguments& a, std::size_t s, Index i, Index j, const Subject& sys) {
  std::string name = a.systems.size() > 1 ? a.names[s] : "";
  if (sys.inputs() * sys.outputs() > 1)
    name += (name.empty() ? "" : " ") + std::string("In(") + std::to_string(j + 1) + ")→Out(" + std::to_string(i + 1) + ")";
  return name;
}

// The axes of a Bode diagram, laid out as MATLAB does: for a p × m model a grid of m columns (inputs)
// and p rows of magnitude (each followed by a phase row when there is one), so that channels never
// hide each other; a SISO model gets magnitude over phase.
struct BodeGrid {
  std::vector<plot::Axes*> cells;
  Index outputs = 1, inputs = 1;
  bool with_phase = true;
  plot::Axes& magnitude(Index i, Index j) const {
    return *cells[static_cast<std::size_t>((with_phase ? 2 * i : i) * inputs + j)];
  }
  plot::Axes& phase(Index i, Index j) const { return *cells[static_cast<std::size_t>((2 * i + 1) * inputs + j)]; }
};

BodeGrid bode_axes(Context& context, bool with_phase, const std::string& title, Index outputs = 1, Index inputs = 1) {
  BodeGrid grid;
  grid.outputs = std::max<Index>(outputs, 1);
  grid.inputs = std::max<Index>(inputs, 1);
  grid.with_phase = with_phase;
  const Index rows = grid.outputs * (with_phase ? 2 : 1);
  if (rows * grid.inputs == 1) grid.cells.push_back(&new_plot(context));
  else grid.cells = new_subplots(context, static_cast<int>(rows), static_cast<int>(grid.inputs));
  const bool mimo = grid.outputs * grid.inputs > 1;
  for (Index i = 0; i < grid.outputs; ++i)
    for (Index j = 0; j < grid.inputs; ++j) {
      std::vector<plot::Axes*> pair{&grid.magnitude(i, j)};
      if (with_phase) pair.push_back(&grid.phase(i, j));
      for (plot::Axes* axes : pair) {
        if (!is_fresh(*axes)) continue;
        axes->x.scale = plot::Scale::log;
        axes->grid = true;
        axes->x.tight = true;  // the frequency axis spans the grid; gain and phase snap to their ticks
      }
      plot::Axes& mag = grid.magnitude(i, j);
      if (is_fresh(mag)) {
        if (i == 0) {
          const std::string from = mimo ? "From: In(" + std::to_string(j + 1) + ")" : "";
          mag.title = j == 0 ? title + (from.empty() || title.empty() ? "" : "\n") + from : from;
        }
        if (j == 0) mag.y.label = mimo ? "To: Out(" + std::to_string(i + 1) + ") (dB)" : "Magnitude (dB)";
      }
      if (with_phase && is_fresh(grid.phase(i, j))) {
        plot::Axes& ph = grid.phase(i, j);
        if (j == 0) ph.y.label = "Phase (deg)";
        ph.y.degrees = true;  // ticks and limits at multiples of 45° (90°, 180° over wide ranges)
      }
    }
  const std::size_t bottom_row = grid.cells.size() - static_cast<std::size_t>(grid.inputs);
  for (std::size_t k = 0; k < grid.cells.size(); ++k) {
    if (!is_fresh(*grid.cells[k])) continue;
    if (k >= bottom_row) grid.cells[k]->x.label = "Frequency (rad/s)";
    else if (mimo) grid.cells[k]->x.tick_labels = false;  // the bottom row's labels serve the column
  }
  return grid;
}

// The largest outputs × inputs among the systems: the size of their shared grid.
std::pair<Index, Index> grid_size(const FrequencyArguments& a) {
  Index p = 1, m = 1;
  for (const Subject& sys : a.systems) p = std::max(p, sys.outputs()), m = std::max(m, sys.inputs());
  return {p, m};
}

void draw_bode(const BodeGrid& grid, const FrequencyArguments& a, const VectorXd& w) {
  const bool several = a.systems.size() > 1;
  for (std::size_t s = 0; s < a.systems.size(); ++s) {
    const Subject& sys = a.systems[s];
    const BodeResponse r = bode_of(sys, w);
    for (Index i = 0; i < sys.outputs(); ++i)
      for (Index j = 0; j < sys.inputs(); ++j) {
        // Every cell adds the systems in the same order, so a system has one colour throughout.
        const std::string name = several && i == 0 && j == 0 ? a.names[s] : "";
        plot::Series& m = plot::add_series(grid.magnitude(i, j), plot::line(as_std(w), channel(r.magnitude, i, j, true), name));
        if (a.specs[s]) plot::apply_line_spec(*a.specs[s], m);
        if (grid.with_phase) {
          plot::Series& p = plot::add_series(grid.phase(i, j), plot::line(as_std(w), channel(r.phase, i, j, false)));
          if (a.specs[s]) plot::apply_line_spec(*a.specs[s], p);
        }
      }
  }
  grid.magnitude(0, 0).legend.visible = several;
  // MATLAB marks the Nyquist frequency π/Ts of a discrete model, where its response ends.
  for (const Subject& sys : a.systems) {
    const auto* ss = std::get_if<StateSpace>(&sys.model);
    if (!ss || !ss->is_discrete()) continue;
    const double nyquist_frequency = M_PI / (ss->ts() > 0 ? ss->ts() : 1.0);
    for (plot::Axes* axes : grid.cells) {
      bool present = false;
      for (const auto& line : axes->reference_lines) present = present || line.value == nyquist_frequency;
      if (!present)
        axes->reference_lines.push_back({plot::ReferenceLine::Orientation::vertical, nyquist_frequency,
                                         plot::LineStyle::solid, 1.0, plot::colors::axis, ""});
    }
  }
}

Values bode_builtin(Context& context, std::span<const Value> args, int nargout, const char* name, bool nichols_chart) {
  const FrequencyArguments a = read_arguments(context, args, name);
  const VectorXd w = frequencies(a);
  if (nargout > 0) {
    if (a.systems.size() != 1) fail(name, "returns the response of one model only");
    const Subject& sys = a.systems[0];
    const BodeResponse r = nichols_chart ? nichols_of(sys, w) : bode_of(sys, w);
    return {stack(r.magnitude, sys.outputs(), sys.inputs()), stack(r.phase, sys.outputs(), sys.inputs()), Value::column(w)};
  }
  if (!nichols_chart) {
    const auto [p, m] = grid_size(a);
    draw_bode(bode_axes(context, true, "Bode Diagram", p, m), a, w);
    return {};
  }
  plot::Axes& axes = new_plot(context);
  if (is_fresh(axes)) {
    axes.title = "Nichols Chart";
    axes.x.label = "Open-Loop Phase (deg)";
    axes.y.label = "Open-Loop Gain (dB)";
    axes.x.degrees = true;
    axes.grid = true;
  }
  bool named = false;
  for (std::size_t s = 0; s < a.systems.size(); ++s) {
    const Subject& sys = a.systems[s];
    const BodeResponse r = nichols_of(sys, w);
    for (Index i = 0; i < sys.outputs(); ++i)
      for (Index j = 0; j < sys.inputs(); ++j) {
        const std::string label = series_name(a, s, i, j, sys);
        named = named || !label.empty();
        plot::Series& series = plot::add_series(axes, plot::line(channel(r.phase, i, j, false), channel(r.magnitude, i, j, true), label));
        if (a.specs[s]) plot::apply_line_spec(*a.specs[s], series);
      }
  }
  plot::Series& critical = plot::add_series(axes, plot::markers({-180}, {0}, plot::Marker::plus));
  critical.color = plot::colors::critical;
  critical.in_legend = false;
  axes.legend.visible = named;
  return {};
}

// The frequencies a Nyquist curve is drawn through: the grid, from ω = 0 so that the positive and
// mirrored branches meet on the real axis (an integrator's Inf there just breaks the line), with
// points added where the curve would show corners: a lightly damped resonance sweeps a large circle
// over a narrow band. Each pass halves (geometrically) every step whose chord exceeds 1% of the
// curve's extent.
VectorXd nyquist_drawing_grid(const Subject& sys, const VectorXd& w) {
  std::vector<double> grid(w.data(), w.data() + w.size());
  if (!grid.empty() && grid.front() > 0.0) grid.insert(grid.begin(), 0.0);
  for (int pass = 0; pass < 6; ++pass) {
    const VectorXd x = Eigen::Map<VectorXd>(grid.data(), static_cast<Index>(grid.size()));
    const NyquistResponse r = nyquist_of(sys, x);
    const std::size_t n = grid.size();
    std::vector<double> extent(n, 0.0);
    double lo_re = INFINITY, hi_re = -INFINITY, lo_im = INFINITY, hi_im = -INFINITY;
    for (std::size_t k = 0; k < n; ++k)
      for (Index c = 0; c < r.real[k].size(); ++c) {
        const double re = r.real[k](c), im = r.imag[k](c);
        if (!std::isfinite(re) || !std::isfinite(im)) continue;
        lo_re = std::min(lo_re, re), hi_re = std::max(hi_re, re), lo_im = std::min(lo_im, im), hi_im = std::max(hi_im, im);
      }
    const double limit = 0.01 * std::hypot(hi_re - lo_re, hi_im - lo_im);
    if (!(limit > 0.0) || !std::isfinite(limit)) break;
    std::vector<double> refined;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      refined.push_back(grid[k]);
      double chord = 0.0;
      for (Index c = 0; c < r.real[k].size(); ++c)
        chord = std::max(chord, std::hypot(r.real[k + 1](c) - r.real[k](c), r.imag[k + 1](c) - r.imag[k](c)));
      if (grid[k] > 0.0 && std::isfinite(chord) && chord > limit) refined.push_back(std::sqrt(grid[k] * grid[k + 1]));
    }
    refined.push_back(grid.back());
    if (refined.size() == grid.size() || refined.size() > 20000) break;
    grid = std::move(refined);
  }
  return Eigen::Map<VectorXd>(grid.data(), static_cast<Index>(grid.size()));
}

Values nyquist_builtin(Context& context, std::span<const Value> args, int nargout) {
  const FrequencyArguments a = read_arguments(context, args, "nyquist");
  const VectorXd w = frequencies(a);
  if (nargout > 0) {
    if (a.systems.size() != 1) fail("nyquist", "returns the response of one model only");
    const Subject& sys = a.systems[0];
    const NyquistResponse r = nyquist_of(sys, w);
    return {stack(r.real, sys.outputs(), sys.inputs()), stack(r.imag, sys.outputs(), sys.inputs()), Value::column(w)};
  }
  // A MIMO model is drawn as MATLAB does, a grid of one axes per channel (outputs × inputs); every
  // system adds its curves to the same cells in the same order, so it keeps one colour throughout.
  const auto [p, m] = grid_size(a);
  std::vector<plot::Axes*> cells;
  if (p * m == 1) cells.push_back(&new_plot(context));
  else cells = new_subplots(context, static_cast<int>(p), static_cast<int>(m));
  for (Index i = 0; i < p; ++i)
    for (Index j = 0; j < m; ++j) {
      plot::Axes& axes = *cells[static_cast<std::size_t>(i * m + j)];
      if (!is_fresh(axes)) continue;
      axes.title = i == 0 && j == 0 ? "Nyquist Diagram" : "";
      if (m > 1 && i == 0) axes.title += std::string(j == 0 ? "\n" : "") + "From: In(" + std::to_string(j + 1) + ")";
      axes.x.label = i + 1 == p ? "Real Axis" : "";
      axes.y.label = p * m == 1 ? "Imaginary Axis" : (j == 0 ? "To: Out(" + std::to_string(i + 1) + ")" : "");
      axes.grid = true;
    }
  const bool several = a.systems.size() > 1;
  for (std::size_t s = 0; s < a.systems.size(); ++s) {
    const Subject& sys = a.systems[s];
    const VectorXd drawn = a.w ? w : nyquist_drawing_grid(sys, w);
    const NyquistResponse r = nyquist_of(sys, drawn);
    for (Index i = 0; i < sys.outputs(); ++i)
      for (Index j = 0; j < sys.inputs(); ++j) {
        plot::Axes& axes = *cells[static_cast<std::size_t>(i * m + j)];
        std::vector<double> re = channel(r.real, i, j, false), im = channel(r.imag, i, j, false);
        const std::size_t index = axes.series.size();
        plot::Series& pos = plot::add_series(axes, plot::line(re, im, several ? a.names[s] : ""));
        if (a.specs[s]) plot::apply_line_spec(*a.specs[s], pos);
        pos.arrows = 2;
        // The negative frequencies mirror the curve: from -∞ up to 0, so the reversed conjugate.
        std::vector<double> re_neg(re.rbegin(), re.rend()), im_neg(im.rbegin(), im.rend());
        for (double& y : im_neg) y = -y;
        plot::Series neg_series = plot::line(re_neg, im_neg);
        neg_series.color = pos.color ? *pos.color : plot::series_color(axes, index);
        neg_series.line_style = plot::LineStyle::dashed;
        neg_series.in_legend = false;
        neg_series.arrows = 2;
        plot::add_series(axes, std::move(neg_series));
      }
  }
  for (plot::Axes* axes : cells) {
    plot::Series& critical = plot::add_series(*axes, plot::markers({-1}, {0}, plot::Marker::plus));
    critical.color = plot::colors::critical;
    critical.in_legend = false;
  }
  cells[0]->legend.visible = several;
  return {};
}

Values sigma_builtin(Context& context, std::span<const Value> args, int nargout) {
  const FrequencyArguments a = read_arguments(context, args, "sigma");
  const VectorXd w = frequencies(a);
  if (nargout > 0) {
    if (a.systems.size() != 1) fail("sigma", "returns the response of one model only");
    const SigmaResponse r = sigma_of(a.systems[0], w);
    return {Value::matrix(r.sv), Value::column(w)};
  }
  plot::Axes& axes = *bode_axes(context, false, "Singular Values").cells[0];
  for (std::size_t s = 0; s < a.systems.size(); ++s) {
    const SigmaResponse r = sigma_of(a.systems[s], w);
    std::size_t first = axes.series.size();
    for (Index k = 0; k < r.sv.rows(); ++k) {
      std::vector<double> y;
      for (Index n = 0; n < r.sv.cols(); ++n) y.push_back(mag2db(r.sv(k, n)));
      plot::Series& series = plot::add_series(
          axes, plot::line(as_std(w), y, a.systems.size() > 1 && k == 0 ? a.names[s] : ""));
      if (a.specs[s]) plot::apply_line_spec(*a.specs[s], series);
      // All singular values of one system share its colour, as MATLAB draws them.
      if (k > 0 && !series.color) series.color = plot::series_color(axes, first);
    }
  }
  axes.y.label = "Singular Values (dB)";
  axes.legend.visible = a.systems.size() > 1;
  return {};
}

std::string number_text(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "Inf" : "-Inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

Values margin_values(const Margins& m) {
  return {Value::number(m.gain_margin), Value::number(m.phase_margin), Value::number(m.gm_frequency),
          Value::number(m.pm_frequency)};
}

std::string margin_title(const Margins& m) {
  return "Bode Diagram\nGm = " + number_text(mag2db(m.gain_margin)) + " dB (at " + number_text(m.gm_frequency) +
         " rad/s), Pm = " + number_text(m.phase_margin) + " deg (at " + number_text(m.pm_frequency) + " rad/s)";
}

// Any shape holding N numbers (bode's 1 × 1 × N arrays included) as a vector.
VectorXd flattened(const Value& v, const char* what) {
  if (!v.is_numeric_like() || v.is_complex()) fail("margin", std::string(what) + " must be real numbers");
  return Eigen::Map<const VectorXd>(v.real_data(), v.numel());
}

// margin(mag, phase, w): the margins of response data; drawn as the data's Bode diagram.
Values margin_of_data(Context& context, std::span<const Value> args, int nargout) {
  const VectorXd mag = flattened(args[0], "mag"), phase = flattened(args[1], "phase"), w = flattened(args[2], "w");
  const Margins m = margin(mag, phase, w);
  if (nargout > 0) return margin_values(m);
  const BodeGrid grid = bode_axes(context, true, "");
  std::vector<double> db;
  for (Index k = 0; k < mag.size(); ++k) db.push_back(mag2db(mag(k)));
  plot::add_series(grid.magnitude(0, 0), plot::line(as_std(w), db));
  plot::add_series(grid.phase(0, 0), plot::line(as_std(w), as_std(phase)));
  grid.magnitude(0, 0).title = margin_title(m);
  return {};
}

Values margin_builtin(Context& context, std::span<const Value> args, int nargout) {
  require_args("margin", args, 1, 3);
  if (args.size() == 2) fail("margin", "expected margin(sys) or margin(mag, phase, w)");
  if (args.size() == 3) return margin_of_data(context, args, nargout);
  if (!args[0].is_model()) fail("margin", "the argument must be a SISO model");
  const StateSpace sys = proper_state_space(args[0].model_data(), "margin");
  const Margins m = margin(sys);
  if (nargout > 0) return margin_values(m);
  FrequencyArguments a;
  a.systems = {Subject{sys}};
  a.specs = {std::nullopt};
  // The crossover frequencies join the grid, so the margin markers sit on the curves.
  VectorXd w = frequencies(a);
  std::vector<double> grid(w.data(), w.data() + w.size());
  for (double crossing : {m.gm_frequency, m.pm_frequency})
    if (std::isfinite(crossing) && crossing > 0) grid.push_back(crossing);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  w = Eigen::Map<VectorXd>(grid.data(), static_cast<Index>(grid.size()));
  const BodeGrid bode_grid = bode_axes(context, true, "");
  const std::vector<plot::Axes*>& cells = bode_grid.cells;
  draw_bode(bode_grid, a, w);
  cells[0]->title = margin_title(m);
  using Orientation = plot::ReferenceLine::Orientation;
  cells[0]->reference_lines.push_back({Orientation::horizontal, 0.0, plot::LineStyle::dotted, 1.0, std::nullopt, ""});
  // The critical phase is -180° + k·360°: the branch the margins are measured from (a loop whose phase
  // lives near +180° gets its line there, not an empty half axis down to -180°).
  const BodeResponse drawn = bode(sys, w);
  double critical = -180.0;
  if (std::isfinite(m.pm_frequency) && m.pm_frequency > 0) {
    const auto at = std::lower_bound(grid.begin(), grid.end(), m.pm_frequency) - grid.begin();
    critical = drawn.phase[static_cast<std::size_t>(at)](0, 0) - m.phase_margin;
  } else if (std::isfinite(m.gm_frequency) && m.gm_frequency > 0) {
    const auto at = std::lower_bound(grid.begin(), grid.end(), m.gm_frequency) - grid.begin();
    critical = drawn.phase[static_cast<std::size_t>(at)](0, 0);
  } else if (!grid.empty()) {
    critical = drawn.phase[grid.size() / 2](0, 0);
  }
  critical = -180.0 + 360.0 * std::round((critical + 180.0) / 360.0);
  cells[1]->reference_lines.push_back({Orientation::horizontal, critical, plot::LineStyle::dotted, 1.0, std::nullopt, ""});
  if (std::isfinite(m.gm_frequency) && m.gm_frequency > 0) {
    const double level = -mag2db(m.gain_margin);
    plot::Series& gm = plot::add_series(*cells[0], plot::line({m.gm_frequency, m.gm_frequency}, {level, 0.0}));
    gm.color = plot::colors::critical;
    gm.line_width = 2.0;
    gm.in_legend = false;
    cells[1]->reference_lines.push_back({Orientation::vertical, m.gm_frequency, plot::LineStyle::dotted, 1.0, std::nullopt, ""});
  }
  if (std::isfinite(m.pm_frequency) && m.pm_frequency > 0) {
    const auto at = std::lower_bound(grid.begin(), grid.end(), m.pm_frequency) - grid.begin();
    const double phase = drawn.phase[static_cast<std::size_t>(at)](0, 0);
    const double base = phase - m.phase_margin;  // the critical line the margin is measured from
    plot::Series& pm = plot::add_series(*cells[1], plot::line({m.pm_frequency, m.pm_frequency}, {base, phase}));
    pm.color = plot::colors::critical;
    pm.line_width = 2.0;
    pm.in_legend = false;
    cells[0]->reference_lines.push_back({Orientation::vertical, m.pm_frequency, plot::LineStyle::dotted, 1.0, std::nullopt, ""});
  }
  return {};
}

Value row(const VectorXd& v) {
  return Value::row(std::vector<double>(v.data(), v.data() + v.size()));
}

}  // namespace

void register_freq_builtins(Registry& r) {
  r.add("freqresp",
        "Frequency response of a model at given frequencies.\nH = freqresp(sys, w) is p x m x N; [H, w] = freqresp(sys) picks the frequencies\nExample: H = freqresp(tf(1, [1 1]), [0 1 10])",
        [](Context&, std::span<const Value> args, int nargout) -> Values {
          require_args("freqresp", args, 1, 2);
          if (!args[0].is_model()) fail("freqresp", "the first argument must be a model");
          const Subject sys = subject_of(args[0].model_data(), "freqresp");
          const VectorXd w = args.size() == 2 ? to_vector(args[1], "freqresp", "the frequency vector") : grid_of(sys);
          const std::vector<Eigen::MatrixXcd> h = std::visit([&](const auto& m) { return freqresp(m, w); }, sys.model);
          Values out{stack_complex(h, sys.outputs(), sys.inputs())};
          if (nargout > 1) out.push_back(Value::column(w));
          return out;
        });
  r.add("bode",
        "Bode diagram: magnitude and phase of the frequency response.\n[mag, phase, w] = bode(sys), bode(sys, w), bode(sys, {wmin, wmax}), bode(sys1, 'r', sys2, ...) draws\nmag and phase are outputs x inputs x N (phase in degrees, continuous along w); a MIMO model is drawn as a grid\n(magnitude and phase rows per output, a column per input). Improper models (s + 1, PD) are evaluated directly.\nExample: bode(tf(1, [1 0.4 1]))",
        [](Context& c, std::span<const Value> args, int nargout) { return bode_builtin(c, args, nargout, "bode", false); });
  r.add("bodemag",
        "Bode magnitude diagram.\nbodemag(sys), bodemag(sys, w), bodemag(sys1, sys2, ...); [mag, w] = bodemag(sys)\nExample: bodemag(tf(1, [1 0.4 1]))",
        [](Context& c, std::span<const Value> args, int nargout) -> Values {
          const FrequencyArguments a = read_arguments(c, args, "bodemag");
          const VectorXd w = frequencies(a);
          if (nargout > 0) {
            if (a.systems.size() != 1) fail("bodemag", "returns the response of one model only");
            const Subject& sys = a.systems[0];
            const auto mag = std::visit([&](const auto& m) { return bodemag(m, w); }, sys.model);
            return {stack(mag, sys.outputs(), sys.inputs()), Value::column(w)};
          }
          const auto [p, m] = grid_size(a);
          draw_bode(bode_axes(c, false, "Bode Diagram", p, m), a, w);
          return {};
        });
  r.add("nyquist",
        "Nyquist diagram of the frequency response, with the -1 point.\n[re, im, w] = nyquist(sys), nyquist(sys, w), nyquist(sys1, sys2, ...) draws\nExample: nyquist(tf(1, [1 2 1 0]))",
        nyquist_builtin);
  r.add("nichols",
        "Nichols chart: open-loop gain (dB) against phase (deg).\n[mag, phase, w] = nichols(sys), nichols(sys, w), nichols(sys1, sys2, ...) draws\nExample: nichols(tf(1, [1 2 1 0]))",
        [](Context& c, std::span<const Value> args, int nargout) { return bode_builtin(c, args, nargout, "nichols", true); });
  r.add("sigma",
        "Singular values of the frequency response.\n[sv, w] = sigma(sys), sigma(sys, w); sv is min(p, m) x N\nExample: sigma(ss(-eye(2), eye(2), [1 2; 3 4], 0))",
        sigma_builtin);
  r.add("margin",
        "Gain and phase margins of a SISO loop (Pm in [-180, 180] degrees, also for unstable loops).\n[Gm, Pm, Wcg, Wcp] = margin(sys) with Gm a ratio; margin(sys) draws the Bode diagram with the margins\n[Gm, Pm, Wcg, Wcp] = margin(mag, phase, w): from response data (mag absolute, phase in degrees), interpolated\nExample: [Gm, Pm] = margin(tf(24, [1 6 11 6]))",
        margin_builtin);
  r.add("allmargin",
        "All gain, phase and delay margins of a SISO loop, with closed-loop stability.\nS = allmargin(sys): GainMargin GMFrequency PhaseMargin PMFrequency DelayMargin DMFrequency Stable\nExample: S = allmargin(tf(24, [1 6 11 6]))",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("allmargin", args, 1, 1);
          if (!args[0].is_model()) fail("allmargin", "the argument must be a SISO model");
          const AllMargins m = allmargin(proper_state_space(args[0].model_data(), "allmargin"));
          Value s = Value::structure();
          s.set_field("GainMargin", row(m.gain_margin));
          s.set_field("GMFrequency", row(m.gm_frequency));
          s.set_field("PhaseMargin", row(m.phase_margin));
          s.set_field("PMFrequency", row(m.pm_frequency));
          s.set_field("DelayMargin", row(m.delay_margin));
          s.set_field("DMFrequency", row(m.dm_frequency));
          s.set_field("Stable", Value::number(m.stable));
          return {s};
        });
  r.add("bandwidth",
        "First frequency where the gain drops 3 dB (or dbdrop) below its DC value.\nfb = bandwidth(sys), fb = bandwidth(sys, dbdrop)\nExample: bandwidth(tf(1, [1 1]))",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("bandwidth", args, 1, 2);
          if (!args[0].is_model()) fail("bandwidth", "the first argument must be a model");
          const double drop = args.size() == 2 ? to_scalar(args[1], "bandwidth", "dbdrop") : -3.0;
          return {Value::number(bandwidth(proper_state_space(args[0].model_data(), "bandwidth"), drop))};
        });
  r.add("h2norm",
        "H2 norm of a model (what norm(sys) computes).\nn = h2norm(sys)\nExample: h2norm(tf(1, [1 1]))",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("norm", args, 1, 1);
          if (!args[0].is_model()) fail("norm", "the argument must be a model");
          // An improper model's gain grows without bound: both norms are infinite, as MATLAB says.
          const Subject sys = subject_of(args[0].model_data(), "norm");
          if (!std::holds_alternative<StateSpace>(sys.model)) return {Value::number(INFINITY)};
          return {Value::number(h2_norm(std::get<StateSpace>(sys.model)))};
        });
  r.add("hinfnorm",
        "Peak gain (H-infinity norm) of a model and its frequency (what norm(sys, Inf) computes).\n[ninf, fpeak] = hinfnorm(sys)\nExample: [n, w] = hinfnorm(tf(1, [1 0.2 1]))",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("norm", args, 1, 2);
          if (!args[0].is_model()) fail("norm", "the argument must be a model");
          const double tol = args.size() == 2 ? to_scalar(args[1], "norm", "the tolerance") : 1e-10;
          const Subject sys = subject_of(args[0].model_data(), "norm");
          if (!std::holds_alternative<StateSpace>(sys.model)) return {Value::number(INFINITY), Value::number(INFINITY)};
          const PeakGain p = hinf_norm(std::get<StateSpace>(sys.model), tol);
          return {Value::number(p.value), Value::number(p.frequency)};
        });
  r.add("mag2db", "Magnitude to decibels: 20*log10(m).\ndb = mag2db(m)\nExample: mag2db(10)",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("mag2db", args, 1, 1);
          return {Value::matrix(mag2db(to_matrix(args[0], "mag2db", "the magnitude")))};
        });
  r.add("db2mag", "Decibels to magnitude: 10^(db/20).\nm = db2mag(db)\nExample: db2mag(-3)",
        [](Context&, std::span<const Value> args, int) -> Values {
          require_args("db2mag", args, 1, 1);
          return {Value::matrix(db2mag(to_matrix(args[0], "db2mag", "the value in dB")))};
        });
}

}  // namespace ctl::lang
