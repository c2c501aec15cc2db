// The figures the response builtins draw (time.cpp and freq.cpp, owned with lang/figures): the
// written SVG is well-formed and holds the series, legends, markers and axes grid a MATLAB user
// expects from step, bode, nyquist, margin, pzmap, impulse of discrete models and print.
#include <ctl/core/error.hpp>
#include <ctl/model/state_space.hpp>
#include <ctl/model/transfer_function.hpp>
#include <gtest/gtest.h>
#include <lang/builtins/builtins.hpp>
#include <lang/figures.hpp>

#include "lang/builtin_test_context.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "plot/xml_check.hpp"

using namespace ctl::lang;
using ctl::plot::testing::parse_xml;
using ctl::plot::testing::XmlDocument;
namespace fs = std::filesystem;
using ctl::lang::testing::BuiltinTestContext;

namespace {

class ResponsePlots : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ctl::lang::testing::fresh_test_directory("ctl_response_plots");
    context_ = std::make_unique<BuiltinTestContext>(dir_.string());
  }
  void TearDown() override {
    context_.reset();
    fs::remove_all(dir_);
  }
  static const Registry& registry() {
    static const Registry r = [] {
      Registry made;
      register_plot_builtins(made);
      register_figure_builtins(made);
      register_time_builtins(made);
      register_freq_builtins(made);
      return made;
    }();
    return r;
  }
  Values call(const char* name, Values args, int nargout = 0) {
    const Builtin* b = registry().find(name);
    if (!b) throw std::runtime_error(std::string("no builtin ") + name);
    return b->function(*context_, args, nargout);
  }
  static Value tf(std::initializer_list<double> num, std::initializer_list<double> den, double ts = 0.0) {
    return Value::model(ctl::TransferFunction(num, den, ts));
  }
  // figure1.svg as written now, checked well-formed.
  XmlDocument written(const std::string& name = "figure1.svg") {
    write_figures(*context_);
    std::ifstream in(dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    svg_ = s.str();
    XmlDocument doc = parse_xml(svg_);
    EXPECT_TRUE(doc.well_formed) << doc.error;
    return doc;
  }
  std::vector<std::string> texts(const XmlDocument& doc) {
    std::vector<std::string> out;
    for (const auto* e : doc.all("text")) out.push_back(e->text);
    for (const auto* e : doc.all("tspan")) out.push_back(e->text);
    return out;
  }
  bool has_text(const XmlDocument& doc, const std::string& t) {
    const auto all = texts(doc);
    return std::find(all.begin(), all.end(), t) != all.end();
  }
  std::size_t axes_count(const XmlDocument& doc) { return doc.count("clipPath"); }
  ctl::plot::Figure& figure() { return current_figure(*context_); }

  fs::path dir_;
  std::unique_ptr<BuiltinTestContext> context_;
  std::string svg_;
};

TEST_F(ResponsePlots, StepOfTwoSystemsSharesOneAxesWithALegend) {
  call("step", {tf({4}, {1, 2, 4}), tf({1}, {1, 1})});
  ASSERT_EQ(figure().axes.size(), 1u);
  const auto& axes = figure().axes[0];
  ASSERT_EQ(axes.series.size(), 2u);
  EXPECT_TRUE(axes.legend.visible);
  EXPECT_EQ(axes.series[0].x.back(), 7.0);  // one common horizon, 7 s
  EXPECT_EQ(axes.series[1].x.back(), 7.0);
  XmlDocument doc = written();
  EXPECT_EQ(doc.count("polyline"), 2u);
  EXPECT_TRUE(has_text(doc, "sys1"));
  EXPECT_TRUE(has_text(doc, "sys2"));
  EXPECT_TRUE(has_text(doc, "Step Response"));
}

TEST_F(ResponsePlots, StepOfAMimoModelIsAGridOfSubplots) {
  const ctl::StateSpace sys(Eigen::MatrixXd::Identity(2, 2) * -1.0, Eigen::MatrixXd::Identity(2, 2),
                            Eigen::MatrixXd::Ones(3, 2), Eigen::MatrixXd::Zero(3, 2));
  call("step", {Value::model(sys)});
  XmlDocument doc = written();
  EXPECT_EQ(axes_count(doc), 6u);  // 3 outputs × 2 inputs
  EXPECT_EQ(doc.count("polyline"), 6u);
  EXPECT_TRUE(has_text(doc, "From: In(2)"));
  EXPECT_TRUE(has_text(doc, "To: Out(3)"));
}

TEST_F(ResponsePlots, DiscreteImpulseIsAStaircase) {
  call("impulse", {tf({1}, {1, -0.5}, 0.1)});
  const auto& s = figure().axes[0].series.at(0);
  // Each sample is held until the next: pairs of points share a time.
  ASSERT_GE(s.x.size(), 4u);
  EXPECT_EQ(s.x[1], s.x[2]);
  written();
}

TEST_F(ResponsePlots, BodeOfTwoSystemsSharesMagnitudeAndPhaseAxes) {
  call("bode", {tf({1}, {1, 0.4, 1}), tf({1}, {1, 1})});
  XmlDocument doc = written();
  EXPECT_EQ(axes_count(doc), 2u);
  EXPECT_EQ(doc.count("polyline"), 4u);
  EXPECT_TRUE(has_text(doc, "sys1"));
  EXPECT_TRUE(has_text(doc, "Magnitude (dB)"));
  EXPECT_TRUE(has_text(doc, "Phase (deg)"));
  // Same colour for a system in both axes.
  EXPECT_EQ(ctl::plot::series_color(figure().axes[0], 1), ctl::plot::series_color(figure().axes[1], 1));
}

TEST_F(ResponsePlots, BodeOfAMimoModelHasAMagnitudeAndAPhaseRowPerOutput) {
  const ctl::StateSpace sys(Eigen::MatrixXd::Identity(2, 2) * -1.0, Eigen::MatrixXd::Identity(2, 2),
                            Eigen::MatrixXd::Ones(2, 2), Eigen::MatrixXd::Zero(2, 2));
  call("bode", {Value::model(sys)});
  XmlDocument doc = written();
  EXPECT_EQ(axes_count(doc), 8u);
  EXPECT_EQ(doc.count("polyline"), 8u);
}

TEST_F(ResponsePlots, NyquistHasTheCriticalPointAndArrows) {
  call("nyquist", {tf({4}, {1, 3, 3, 1})});
  const auto& axes = figure().axes.at(0);
  bool critical = false;
  int arrows = 0;
  for (const auto& s : axes.series) {
    critical = critical || (s.marker == ctl::plot::Marker::plus && s.x == std::vector<double>{-1.0});
    arrows += s.arrows;
  }
  EXPECT_TRUE(critical);
  EXPECT_GE(arrows, 4);  // both branches show their direction
  XmlDocument doc = written();
  EXPECT_GE(doc.count("polyline"), 2u);
}

TEST_F(ResponsePlots, NyquistOfAMimoModelIsAGridWithTheCriticalPointInEachCell) {
  // 2 outputs × 3 inputs: six axes, each with its channel's two branches and the -1 point.
  const ctl::StateSpace sys(Eigen::MatrixXd::Identity(2, 2) * -1.0, Eigen::MatrixXd::Ones(2, 3),
                            Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Zero(2, 3));
  call("nyquist", {Value::model(sys)});
  ASSERT_EQ(figure().axes.size(), 6u);
  for (const auto& axes : figure().axes) {
    int curves = 0, critical = 0;
    for (const auto& s : axes.series) {
      if (s.marker == ctl::plot::Marker::plus && s.x == std::vector<double>{-1.0}) ++critical;
      else ++curves;
    }
    EXPECT_EQ(curves, 2);
    EXPECT_EQ(critical, 1);
  }
  XmlDocument doc = written();
  EXPECT_EQ(axes_count(doc), 6u);
  EXPECT_TRUE(has_text(doc, "From: In(3)"));
  EXPECT_TRUE(has_text(doc, "To: Out(2)"));
}

TEST_F(ResponsePlots, MarginMarksTheMarginsInTheTitleAndOnTheCurves) {
  call("margin", {tf({24}, {1, 6, 11, 6})});
  XmlDocument doc = written();
  EXPECT_TRUE(has_text(doc, "Gm = 7.96 dB (at 3.32 rad/s), Pm = 35.4 deg (at 2.06 rad/s)"));
  // The gain-margin bar from -Gm dB up to 0 dB at Wcg, the phase-margin bar from -180° at Wcp.
  const auto& mag = figure().axes.at(0).series;
  const auto& phase = figure().axes.at(1).series;
  ASSERT_EQ(mag.size(), 2u);
  ASSERT_EQ(phase.size(), 2u);
  EXPECT_NEAR(mag[1].x[0], std::sqrt(11.0), 1e-6);
  EXPECT_NEAR(mag[1].y[0], -20 * std::log10(2.5), 1e-6);
  EXPECT_NEAR(phase[1].y[0], -180.0, 1e-6);
}

TEST_F(ResponsePlots, PrintWritesTheCurrentFigureAtOnce) {
  call("step", {tf({1}, {1, 1})});
  call("print", {Value::string("-dsvg"), Value::string((dir_ / "now.svg").string())});
  EXPECT_TRUE(fs::exists(dir_ / "now.svg"));
  written("now.svg");
  EXPECT_TRUE(svg_.find("Step Response") != std::string::npos);
}

TEST_F(ResponsePlots, LsimOfTwoSystemsDrawsTheInputBehindThem) {
  std::vector<double> t, u;
  for (int k = 0; k <= 100; ++k) t.push_back(0.05 * k), u.push_back(std::sin(0.1 * k));
  call("lsim", {tf({1}, {1, 1}), Value::string("r--"), tf({4}, {1, 2, 4}), Value::row(u), Value::row(t)});
  const auto& axes = figure().axes.at(0);
  ASSERT_EQ(axes.series.size(), 3u);
  EXPECT_EQ(axes.series[0].color, ctl::plot::colors::input_signal);  // drawn first, underneath
  EXPECT_FALSE(axes.series[0].in_legend);
  EXPECT_EQ(axes.series[1].line_style, ctl::plot::LineStyle::dashed);
  EXPECT_TRUE(axes.legend.visible);
  XmlDocument doc = written();
  EXPECT_EQ(doc.count("polyline"), 3u);
  EXPECT_TRUE(has_text(doc, "sys2"));
}

TEST_F(ResponsePlots, SigmaGivesEverySingularValueOfASystemItsColour) {
  const ctl::StateSpace sys(Eigen::MatrixXd::Identity(2, 2) * -1.0, Eigen::MatrixXd::Identity(2, 2),
                            (Eigen::MatrixXd(2, 2) << 1, 2, 3, 4).finished(), Eigen::MatrixXd::Zero(2, 2));
  call("sigma", {tf({1}, {1, 1}), Value::model(sys)});
  const auto& axes = figure().axes.at(0);
  ASSERT_EQ(axes.series.size(), 3u);
  EXPECT_NE(ctl::plot::series_color(axes, 0), ctl::plot::series_color(axes, 1));
  EXPECT_EQ(ctl::plot::series_color(axes, 1), ctl::plot::series_color(axes, 2));
  written();
}

TEST_F(ResponsePlots, NyquistCurveIsSmoothAndClosesOnTheRealAxis) {
  call("nyquist", {tf({1}, {1, 0.1, 1})});  // ζ = 0.05: a circle of diameter 10 swept near ω = 1
  const auto& pos = figure().axes.at(0).series.at(0);
  EXPECT_DOUBLE_EQ(pos.x.front(), 1.0);  // starts at H(0) = 1, where the mirrored branch ends
  EXPECT_DOUBLE_EQ(pos.y.front(), 0.0);
  double chord = 0.0;
  for (std::size_t k = 0; k + 1 < pos.x.size(); ++k)
    chord = std::max(chord, std::hypot(pos.x[k + 1] - pos.x[k], pos.y[k + 1] - pos.y[k]));
  EXPECT_LT(chord, 0.15);  // 1% of the curve's extent (its box diagonal, about 14): no visible corners
  written();
}

}  // namespace
