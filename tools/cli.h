#pragma once
// The command-line front end: a table of subcommands, each declaring its options so that parsing,
// --help and usage errors come from one place. Every subcommand also accepts the common options
// --config FILE, --set section.key=value (repeatable), --progress MODE, --quiet, --verbose.

#include "landmarker/config/config.h"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace landmarker::cli {

struct OptionSpec {
  std::string name = {};        ///< "--output"
  std::string value_name = {};  ///< "DIR"; empty for a flag without a value
  std::string help = {};
  bool repeatable = false;
};

class Invocation;

struct CommandSpec {
  std::string name = {};
  std::string summary = {};      ///< one line for the command list
  std::string description = {};  ///< paragraph(s) for --help
  std::vector<OptionSpec> options = {};
  std::string positional = {};   ///< e.g. "FILE..." (empty: no positional arguments)
  std::size_t min_positional = 0;
  std::size_t max_positional = 0;
  std::function<int(Invocation&)> run = {};
};

/// Adds a command to the table; used from a static initialiser in each command's file.
bool Register(CommandSpec spec);
const std::map<std::string, CommandSpec>& Commands();

class Invocation {
 public:
  Invocation(const CommandSpec& spec, std::vector<std::string> args);

  const CommandSpec& spec() const { return spec_; }
  bool Has(const std::string& name) const;
  std::optional<std::string> Get(const std::string& name) const;
  /// The value of a required option; a usage error naming it when missing.
  std::string Require(const std::string& name) const;
  std::vector<std::string> All(const std::string& name) const;
  double GetDouble(const std::string& name, double fallback) const;
  long long GetInt(const std::string& name, long long fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

  /// The effective configuration (defaults <- --config <- --set), loaded on first use.
  Config& config();
  /// --set overrides given on the command line, in order (for commands that pass them on).
  std::vector<std::string> overrides() const { return All("--set"); }

 private:
  const OptionSpec* Find(const std::string& name) const;

  const CommandSpec& spec_;
  std::multimap<std::string, std::string> values_;
  std::vector<std::string> positional_;
  std::optional<Config> config_;
};

/// Runs `landmarker ARGS...`; returns the exit code (0 ok, 1 runtime failure, 2 usage/input).
int Main(int argc, char** argv);

/// "a,b,,c" -> {"a", "b", "c"}: the comma lists of options such as --cameras and --classes.
std::vector<std::string> SplitCommaList(const std::string& text);

}  // namespace landmarker::cli
