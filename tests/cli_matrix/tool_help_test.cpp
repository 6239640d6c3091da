// The tool's own help and its answer to a command it does not know: where a user starts.

#include "test_support.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace landmarker {
namespace {

using test::RunCli;

// The command lines of the tool help: "  NAME  SUMMARY" between "commands:" and the blank line.
std::vector<std::string> CommandLines(const std::string& help) {
  std::vector<std::string> lines;
  std::istringstream in(help);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "commands:") {
      inside = true;
    } else if (inside && line.empty()) {
      break;
    } else if (inside) {
      lines.push_back(line);
    }
  }
  return lines;
}

// "gt-from-labels" is longer than the column the summaries started at, so its summary ran on
// from its name with one space; every summary now starts in one column, past the longest name.
TEST(ToolHelp, EveryCommandIsListedWithItsSummaryInOneColumn) {
  const test::CliResult r = RunCli({"--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = CommandLines(r.out);
  ASSERT_GE(lines.size(), 10u) << r.out;
  std::size_t column = std::string::npos;
  bool has_gt_from_labels = false;
  for (const std::string& line : lines) {
    ASSERT_EQ(line.rfind("  ", 0), 0u) << line;
    const std::size_t name_end = line.find(' ', 2);
    ASSERT_NE(name_end, std::string::npos) << line;
    const std::size_t summary = line.find_first_not_of(' ', name_end);
    ASSERT_NE(summary, std::string::npos) << line;
    EXPECT_GE(summary - name_end, 2u) << "summary touches its name: " << line;
    if (column == std::string::npos) column = summary;
    EXPECT_EQ(summary, column) << line;
    has_gt_from_labels |= line.substr(2, name_end - 2) == "gt-from-labels";
    // Each listed command answers --help itself.
    const test::CliResult own = RunCli({line.substr(2, name_end - 2), "--help"});
    EXPECT_EQ(own.exit_code, 0) << line << ": " << own.err;
    EXPECT_NE(own.out.find("usage: landmarker " + line.substr(2, name_end - 2)), std::string::npos)
        << own.out;
  }
  EXPECT_TRUE(has_gt_from_labels);
}

TEST(ToolHelp, AMistypedCommandIsABadUsageWithASuggestion) {
  const test::CliResult r = RunCli({"detcet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'detcet' (did you mean 'detect'?)"), std::string::npos)
      << r.err;
  const test::CliResult none = RunCli({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("commands:"), std::string::npos) << none.err;
}

// fmt's version came out as the raw FMT_VERSION number (90100); each library reads as x.y[.z].
TEST(ToolHelp, VersionNamesEachLibraryWithADottedVersion) {
  const test::CliResult r = RunCli({"version"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  int libraries = 0;
  const std::regex dotted(R"(([A-Za-z][A-Za-z-]*|landmarker) [0-9]+(\.[0-9]+)+)");
  while (std::getline(in, line)) {
    EXPECT_TRUE(std::regex_match(line, dotted)) << line;
    ++libraries;
  }
  EXPECT_GE(libraries, 7) << r.out;
  EXPECT_NE(r.out.find("\nfmt "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace landmarker
