// A minimal interpreter Context for tests that call builtins straight through a Registry: output and
// warnings are kept in strings, figures go to the given directory, calls of function values return nothing.
// Also the scratch folder those tests write figures into.
#pragma once

#include <gtest/gtest.h>
#include <lang/builtins/registry.hpp>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>

namespace ctl::lang::testing {

/// An empty scratch folder for the figures of the running test: <tmp>/<prefix>_<pid>_<test name>.
inline std::filesystem::path fresh_test_directory(const std::string& prefix) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
      (prefix + "_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

class BuiltinTestContext : public Context {
 public:
  explicit BuiltinTestContext(std::string dir) : dir_(std::move(dir)) {}
  std::ostream& out() override { return out_; }
  std::ostream& err() override { return err_; }
  Values call(const Value&, std::span<const Value>, int) override { return {}; }
  void warning(std::string_view m) override { err_ << "warning: " << m << "\n"; }
  void display(std::string_view, const Value&) override {}
  const std::string& figure_directory() const override { return dir_; }
  bool json_output() const override { return false; }
  std::string warnings() const { return err_.str(); }

 protected:
  std::shared_ptr<void>& extension_slot(std::string_view key) override { return slots_[std::string(key)]; }

 private:
  std::string dir_;
  std::ostringstream out_, err_;
  std::map<std::string, std::shared_ptr<void>> slots_;
};

}  // namespace ctl::lang::testing
