// tests/lang/format_num2str_test.cpp — num2str and mat2str against GNU Octave 7.3, recorded by
// tests/reference/lang/format_num2str.m.
#include <gtest/gtest.h>

#include <fstream>
#include <lang/format/num2str.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/reference.hpp"

namespace ctl::lang::format {
namespace {

struct Num2strCase {
  std::string expression;
  std::vector<std::int64_t> dims;
  std::string kind;
  std::vector<double> re, im;
  std::vector<std::string> num2str_rows, num2str4_rows;
  std::string mat2str;
};

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  std::string token;
  while (in >> token) out.push_back(std::stod(token));
  return out;
}

std::vector<Num2strCase> load_cases() {
  std::ifstream file(ctl::test::reference_path("lang/format_num2str.txt"));
  std::vector<Num2strCase> cases;
  std::string line;
  std::vector<std::string>* rows = nullptr;
  bool in_mat2str = false;
  while (std::getline(file, line)) {
    if (line.rfind("@case ", 0) == 0) {
      cases.emplace_back();
      cases.back().expression = line.substr(6);
      rows = nullptr;
    } else if (line.rfind("@dims", 0) == 0) {
      for (double d : numbers(line.substr(5))) cases.back().dims.push_back(static_cast<std::int64_t>(d));
    } else if (line.rfind("@kind ", 0) == 0) {
      cases.back().kind = line.substr(6);
    } else if (line.rfind("@re", 0) == 0) {
      cases.back().re = numbers(line.substr(3));
    } else if (line.rfind("@im", 0) == 0) {
      cases.back().im = numbers(line.substr(3));
    } else if (line == "@num2str") {
      rows = &cases.back().num2str_rows;
    } else if (line == "@num2str4") {
      rows = &cases.back().num2str4_rows;
    } else if (line == "@mat2str") {
      rows = nullptr;
      in_mat2str = true;
    } else if (line == "@end") {
      rows = nullptr;
    } else if (in_mat2str) {
      cases.back().mat2str = line;
      in_mat2str = false;
    } else if (rows) {
      rows->push_back(line);
    }
  }
  return cases;
}

ArrayView view_of(const Num2strCase& c) {
  ArrayView v;
  v.dims = c.dims;
  v.re = c.re.data();
  v.im = c.im.empty() ? nullptr : c.im.data();
  v.kind = c.kind == "logical" ? ElementKind::Logical : ElementKind::Double;
  return v;
}

// Octave writes an empty num2str result as no rows at all; ctl returns one empty row.
std::vector<std::string> without_empty_row(std::vector<std::string> rows) {
  if (rows.size() == 1 && rows[0].empty()) rows.clear();
  return rows;
}

TEST(FormatNum2str, MatchesOctaveForEveryRecordedCase) {
  std::vector<Num2strCase> cases = load_cases();
  ASSERT_GT(cases.size(), 50u);
  for (const Num2strCase& c : cases) {
    SCOPED_TRACE(c.expression);
    EXPECT_EQ(without_empty_row(num2str(view_of(c))), c.num2str_rows);
    EXPECT_EQ(without_empty_row(num2str(view_of(c), 4)), c.num2str4_rows);
    EXPECT_EQ(mat2str(view_of(c)), c.mat2str);
  }
}

TEST(FormatNum2str, FormatArgumentAppliesToEachRow) {
  std::vector<double> m{1, 3, 2, 4};
  ArrayView v{{2, 2}, m.data()};
  EXPECT_EQ(num2str(v, "%d,"), (std::vector<std::string>{"1,2,", "3,4,"}));
  std::vector<double> seven{7};
  EXPECT_EQ(num2str(ArrayView{{1, 1}, seven.data()}, "%5.2f"), std::vector<std::string>{"7.00"});
}

TEST(FormatNum2str, Mat2strPrecisionAndStrings) {
  std::vector<double> v{3.14159265358979, 2.71828182845905};
  EXPECT_EQ(mat2str(ArrayView{{1, 2}, v.data()}, 4), "[3.142 2.718]");
  std::vector<double> text{'a', 'b'};
  EXPECT_EQ(mat2str(ArrayView{{1, 2}, text.data(), nullptr, ElementKind::Char}), "\"ab\"");
}

TEST(FormatNum2str, TrimCommonBlanks) {
  EXPECT_EQ(trim_common_blanks({"  ab ", "   c "}), (std::vector<std::string>{"ab", " c"}));
}

}  // namespace
}  // namespace ctl::lang::format
