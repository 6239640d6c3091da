#pragma once
// Helpers shared by the test suites: where the real data is, scratch folders, and running the CLI
// as a subprocess with a time limit.

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace landmarker::test {

/// The real-data folder: $LANDMARKER_DATA, else the path configured at build time.
std::filesystem::path DataDir();
/// DataDir() / relative (it may not exist: see LANDMARKER_REQUIRE_DATA).
std::filesystem::path DataPath(const std::string& relative);
/// A fresh, empty scratch folder for the current test (under $LANDMARKER_TEST_TMP or /tmp).
std::filesystem::path ScratchDir();
/// The repository root (for config/default.yaml and friends).
std::filesystem::path SourceDir();

struct CliResult {
  int exit_code = -1;     ///< process exit code; 128+signal when killed by a signal
  bool timed_out = false;
  std::string out;        ///< stdout
  std::string err;        ///< stderr
};

/// Runs the built `landmarker` with `args`, killing it after `timeout_s` seconds.
CliResult RunCli(const std::vector<std::string>& args, double timeout_s = 300.0);

/// For a forked child: replaces the process with the built `landmarker` running `args` (exit
/// code 127 when that fails). The caller has set up the child's file descriptors.
[[noreturn]] void ExecCli(const std::vector<std::string>& args);

/// The message of the landmarker::Error that `f` throws; "" when it throws none (so that a
/// HasSubstr expectation on it fails).
std::string ErrorOf(const std::function<void()>& f);

}  // namespace landmarker::test

/// Declares `var` as the path of a real-data file and skips the test when it is absent.
#define LANDMARKER_REQUIRE_DATA(var, relative)                                           \
  const std::filesystem::path var = ::landmarker::test::DataPath(relative);              \
  if (!std::filesystem::exists(var)) GTEST_SKIP() << "real data not found: " << var.string()
