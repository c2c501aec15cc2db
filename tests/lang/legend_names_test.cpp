// Legends of plots of several models name them as MATLAB does, by the variables passed (inputname):
// step(G1, G2) shows "G1" and "G2"; an expression argument falls back to "sys<n>". Runs whole scripts
// through the Interpreter, since only it knows the argument expressions.
#include <gtest/gtest.h>
#include <lang/interp.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lang/builtin_test_context.hpp"
#include "plot/xml_check.hpp"

namespace {

namespace fs = std::filesystem;
using ctl::plot::testing::parse_xml;
using ctl::plot::testing::XmlDocument;

class LegendNames : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ctl::lang::testing::fresh_test_directory("ctl_legend_names");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The texts of figure1.svg after running the script (figures are written when the session ends).
  std::vector<std::string> texts_after(const std::string& script) {
    {
      std::ostringstream out, err;
      ctl::lang::Interpreter interpreter(out, err);
      interpreter.set_figure_directory(dir_.string());
      interpreter.run(script, "legend.m");
    }
    std::ifstream in(dir_ / "figure1.svg");
    std::stringstream s;
    s << in.rdbuf();
    const XmlDocument doc = parse_xml(s.str());
    EXPECT_TRUE(doc.well_formed) << doc.error;
    std::vector<std::string> all;
    for (const auto* e : doc.all("text")) all.push_back(e->text);
    for (const auto* e : doc.all("tspan")) all.push_back(e->text);
    return all;
  }
  static bool has(const std::vector<std::string>& texts, const std::string& t) {
    return std::find(texts.begin(), texts.end(), t) != texts.end();
  }

  fs::path dir_;
};

TEST_F(LegendNames, StepNamesTheVariables) {
  const auto texts = texts_after("G1 = tf(1, [1 1]); plant = tf(4, [1 2 4]);\nstep(G1, 'r', plant)\n");
  EXPECT_TRUE(has(texts, "G1"));
  EXPECT_TRUE(has(texts, "plant"));
  EXPECT_FALSE(has(texts, "sys1"));
}

TEST_F(LegendNames, AnExpressionArgumentIsNumbered) {
  const auto texts = texts_after("G = tf(1, [1 1]);\nbode(G, 2*G)\n");
  EXPECT_TRUE(has(texts, "G"));
  EXPECT_TRUE(has(texts, "sys2"));
}

TEST_F(LegendNames, NyquistAndPzmapToo) {
  EXPECT_TRUE(has(texts_after("L1 = tf(1, [1 2 1]); L2 = tf(2, [1 3 3 1]);\nnyquist(L1, L2)\n"), "L2"));
  EXPECT_TRUE(has(texts_after("A = zpk([-1], [-2 -3], 1); B = zpk([], [-1+1i -1-1i], 2);\npzmap(A, B)\n"), "B"));
}

TEST_F(LegendNames, InsideAFunctionTheLocalNamesAreShown) {
  const std::string script =
      "1;\nfunction show(first, second)\n  impulse(first, second)\nend\n"
      "show(tf(1, [1 1]), tf(1, [1 2]))\n";
  const auto texts = texts_after(script);
  EXPECT_TRUE(has(texts, "first"));
  EXPECT_TRUE(has(texts, "second"));
}

}  // namespace
