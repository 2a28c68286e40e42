// Running the built `tidesurf` binary from tests, as a user would.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tidesurf::testing_cli {

struct Result {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Any shell command, stdout and stderr together.
inline Result run_command(const std::string& command) {
  std::string cmd = command + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  int status = pclose(p);
  // A signal (a crash) is reported as 128 + signal, never as a normal exit code.
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// The tidesurf binary under test: the one built with the tests, or $TIDESURF_TEST_BINARY (to
/// replay these tests against another build, e.g. to see a new test fail on the old code).
inline std::string binary() {
  const char* other = std::getenv("TIDESURF_TEST_BINARY");
  return other && *other ? other : TIDESURF_BINARY;
}

/// The tidesurf binary with arguments.
inline Result run(const std::string& args) { return run_command(binary() + " " + args); }

/// A fresh folder under the test temp dir.
inline std::string temp_dir(const std::string& name) {
  std::string dir = (std::filesystem::path(::testing::TempDir()) / ("tidesurf_it_" + name)).lexically_normal().string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

inline std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Rows of a CSV (header dropped) as numbers.
inline std::vector<std::vector<double>> read_csv(const std::string& path, std::string* header = nullptr) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  if (header) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

inline std::string source(const std::string& rel) { return std::string(TIDESURF_SOURCE_DIR) + "/" + rel; }

/// `tidesurf args` ends with exit `code` and a message holding every one of `expected`.
inline void expect_exit(int code, const std::string& args, const std::vector<std::string>& expected) {
  const Result r = run(args);
  EXPECT_EQ(r.exit_code, code) << args << ": " << r.output;
  for (const auto& e : expected) EXPECT_THAT(r.output, ::testing::HasSubstr(e)) << args;
}

/// Both `validate` and `run` refuse `scenario` (given `args` after it, e.g. "--out DIR --set ..."):
/// exit 2, with every one of `expected` in the message. The refusal must not depend on the verb.
inline void expect_both_refuse(const std::string& scenario, const std::string& args,
                               const std::vector<std::string>& expected) {
  for (const char* cmd : {"validate", "run"}) {
    Result r = run(std::string(cmd) + " " + scenario + " " + args);
    EXPECT_EQ(r.exit_code, 2) << cmd << " " << scenario << " " << args << ": " << r.output;
    for (const auto& e : expected) EXPECT_THAT(r.output, ::testing::HasSubstr(e)) << cmd << " " << scenario;
  }
}

}  // namespace tidesurf::testing_cli
