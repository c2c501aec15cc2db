// tests/lang/format_display_test.cpp — lang/format/number_display against GNU Octave 7.3's own output
// for `x = value` and disp(value), recorded by tests/reference/lang/format_display.m.
#include <gtest/gtest.h>

#include <fstream>
#include <lang/format/number_display.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/reference.hpp"

namespace ctl::lang::format {
namespace {

struct DisplayCase {
  std::string expression;
  std::vector<std::int64_t> dims;
  std::string kind;
  std::vector<double> re, im;
  std::string display, disp;
};

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  std::string token;
  while (in >> token) out.push_back(std::stod(token));  // stod reads Inf, -Inf and NaN
  return out;
}

std::vector<DisplayCase> load_cases() {
  std::ifstream file(ctl::test::reference_path("lang/format_display.txt"));
  std::vector<DisplayCase> cases;
  std::string line;
  std::string* block = nullptr;
  while (std::getline(file, line)) {
    if (line.rfind("@case ", 0) == 0) {
      cases.emplace_back();
      cases.back().expression = line.substr(6);
      block = nullptr;
    } else if (line.rfind("@dims", 0) == 0) {
      for (double d : numbers(line.substr(5))) cases.back().dims.push_back(static_cast<std::int64_t>(d));
    } else if (line.rfind("@kind ", 0) == 0) {
      cases.back().kind = line.substr(6);
    } else if (line.rfind("@re", 0) == 0) {
      cases.back().re = numbers(line.substr(3));
    } else if (line.rfind("@im", 0) == 0) {
      cases.back().im = numbers(line.substr(3));
    } else if (line == "@display") {
      block = &cases.back().display;
    } else if (line == "@disp") {
      block = &cases.back().disp;
    } else if (line == "@end") {
      block = nullptr;
    } else if (block) {
      *block += line + "\n";
    }
  }
  return cases;
}

ArrayView view_of(const DisplayCase& c) {
  ArrayView v;
  v.dims = c.dims;
  v.re = c.re.data();
  v.im = c.im.empty() ? nullptr : c.im.data();
  v.kind = c.kind == "logical" ? ElementKind::Logical : ElementKind::Double;
  return v;
}

// Octave prints [1e-100 1] as "1e-100   1", an overflow of its own field-width rule; not followed.
bool known_difference(const std::string& expression) { return expression == "[1e-100 1]"; }

TEST(FormatDisplay, MatchesOctaveForEveryRecordedCase) {
  std::vector<DisplayCase> cases = load_cases();
  ASSERT_GT(cases.size(), 100u);
  for (const DisplayCase& c : cases) {
    if (known_difference(c.expression)) continue;
    SCOPED_TRACE("x = " + c.expression);
    EXPECT_EQ(display("x", view_of(c)), c.display);
    EXPECT_EQ(disp(view_of(c)), c.disp);
  }
}

TEST(FormatDisplay, ScalarsPrintWithoutPadding) {
  EXPECT_EQ(display_matrix("ans", Eigen::MatrixXd(Eigen::MatrixXd::Constant(1, 1, 5.0))), "ans = 5\n");
  EXPECT_EQ(display_matrix("x", Eigen::MatrixXd(Eigen::MatrixXd::Constant(1, 1, 3.14159265358979))), "x = 3.1416\n");
  EXPECT_EQ(scalar_text(-0.5), "-0.5000");
  EXPECT_EQ(complex_scalar_text(1.5, -2.25), " 1.5000 - 2.2500i");
}

TEST(FormatDisplay, MatricesAreIndentedAndFramedByBlankLines) {
  Eigen::MatrixXd m(1, 3);
  m << 1, 2, 3;
  EXPECT_EQ(display_matrix("x", m), "x =\n\n   1   2   3\n\n");
  EXPECT_EQ(matrix_body(ArrayView{{1, 3}, m.data()}, {}, 4), "       1   2   3\n");
}

TEST(FormatDisplay, StringsAndEmptyArrays) {
  EXPECT_EQ(display_string("s", "hello"), "s = hello\n");
  EXPECT_EQ(display_string("s", ""), "s = \n");
  EXPECT_EQ(display_char_rows("s", {"ab", "cd"}), "s =\n\nab\ncd\n\n");
  EXPECT_EQ(display_matrix("x", Eigen::MatrixXd(0, 3)), "x = [](0x3)\n");
  EXPECT_EQ(empty_text({2, 0}), "[](2x0)");
}

TEST(FormatDisplay, FormatLongShowsSixteenDigits) {
  DisplayOptions long_format{16};
  EXPECT_EQ(scalar_text(3.14159265358979323846, long_format), "3.141592653589793");
  EXPECT_EQ(scalar_text(0.01 * 3.14159265358979323846, long_format), "3.141592653589793e-02");
  Eigen::MatrixXd m(1, 2);
  m << 1, 2.5;
  EXPECT_EQ(display_matrix("x", m, long_format), "x =\n\n   1.000000000000000   2.500000000000000\n\n");
}

TEST(FormatDisplay, NonIntegerRangesGetOneMoreSpace) {
  std::vector<double> r{0, 0.25, 0.5, 0.75, 1};
  ArrayView v{{1, 5}, r.data()};
  v.is_range = true;
  // Octave 7.3: x = 0:0.25:1
  EXPECT_EQ(display("x", v), "x =\n\n         0    0.2500    0.5000    0.7500    1.0000\n\n");
}

}  // namespace
}  // namespace ctl::lang::format
