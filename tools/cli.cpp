#include "cli.h"

#include "landmarker/core/cancel.h"
#include "landmarker/core/edit_distance.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/core/version.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <sstream>

namespace landmarker::cli {
namespace {

std::map<std::string, CommandSpec>& Table() {
  static std::map<std::string, CommandSpec> table;
  return table;
}

const std::vector<OptionSpec>& CommonOptions() {
  static const std::vector<OptionSpec> common = {
      {"--config", "FILE", "YAML configuration (any subset of config/default.yaml)"},
      {"--set", "KEY=VALUE", "override one configuration key, e.g. --set don.threshold=0.3", true},
      {"--progress", "MODE", "progress display: auto, tty, plain, json or none (default auto)"},
      {"--quiet", "", "only warnings and errors on stderr"},
      {"--verbose", "", "debug messages on stderr"},
      {"--help", "", "show this help"},
  };
  return common;
}

std::string ToolHelp() {
  std::string text = fmt::format(
      "landmarker {} - turns LiDAR drives into labelled image datasets\n\n"
      "usage: landmarker <command> [options]\n\ncommands:\n",
      VersionString());
  std::size_t width = 0;  // the longest name sets the column, so no summary touches its name
  for (const auto& entry : Table()) width = std::max(width, entry.first.size());
  for (const auto& [name, spec] : Table()) {
    text += fmt::format("  {:<{}} {}\n", name, width + 1, spec.summary);
  }
  text +=
      "\nRun 'landmarker <command> --help' for the options of a command.\n"
      "Exit codes: 0 success, 1 runtime failure, 2 bad usage, configuration or input.\n";
  return text;
}

std::string CommandHelp(const CommandSpec& spec) {
  std::string usage = fmt::format("usage: landmarker {} [options]", spec.name);
  if (!spec.positional.empty()) usage += " " + spec.positional;
  std::string text = fmt::format("{}\n\n{}\n", usage, spec.summary);
  if (!spec.description.empty()) text += "\n" + spec.description + "\n";
  auto list = [&](const std::vector<OptionSpec>& options, const char* title) {
    if (options.empty()) return;
    text += fmt::format("\n{}:\n", title);
    for (const auto& o : options) {
      const std::string left = o.value_name.empty() ? o.name : o.name + " " + o.value_name;
      text += fmt::format("  {:<24} {}{}\n", left, o.help, o.repeatable ? " (repeatable)" : "");
    }
  };
  list(spec.options, "options");
  list(CommonOptions(), "common options");
  return text;
}

}  // namespace

bool Register(CommandSpec spec) {
  const std::string name = spec.name;
  Table().emplace(name, std::move(spec));
  return true;
}

const std::map<std::string, CommandSpec>& Commands() {
  return Table();
}

Invocation::Invocation(const CommandSpec& spec, std::vector<std::string> args) : spec_(spec) {
  bool only_positional = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (only_positional || arg.size() < 2 || arg.rfind("--", 0) != 0) {
      if (arg == "--") {
        only_positional = true;
        continue;
      }
      positional_.push_back(arg);
      continue;
    }
    std::optional<std::string> inline_value;
    if (const auto eq = arg.find('='); eq != std::string::npos) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    const OptionSpec* option = Find(arg);
    if (!option) {
      std::string best;
      std::size_t best_d = 4;
      auto consider = [&](const std::vector<OptionSpec>& options) {
        for (const auto& o : options) {
          const std::size_t d = EditDistance(arg, o.name);
          if (d < best_d) best_d = d, best = o.name;
        }
      };
      consider(spec.options);
      consider(CommonOptions());
      throw UsageError(fmt::format("unknown option '{}'{}", arg,
                                   best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best)));
    }
    std::string value;
    if (option->value_name.empty()) {
      if (inline_value) throw UsageError(fmt::format("option '{}' takes no value", arg));
    } else if (inline_value) {
      value = *inline_value;
    } else {
      if (i + 1 >= args.size())
        throw UsageError(fmt::format("option '{}' needs a value {}", arg, option->value_name));
      value = args[++i];
    }
    if (!option->repeatable && values_.count(arg)) {
      throw UsageError(fmt::format("option '{}' given more than once", arg));
    }
    values_.emplace(arg, value);
  }
  if (positional_.size() < spec.min_positional) {
    throw UsageError(spec.positional.empty() ? "missing arguments"
                                             : fmt::format("missing {}", spec.positional));
  }
  if (positional_.size() > spec.max_positional) {
    throw UsageError(fmt::format("unexpected argument '{}'", positional_[spec.max_positional]));
  }
}

const OptionSpec* Invocation::Find(const std::string& name) const {
  for (const auto& o : spec_.options) {
    if (o.name == name) return &o;
  }
  for (const auto& o : CommonOptions()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

bool Invocation::Has(const std::string& name) const {
  return values_.count(name) > 0;
}

std::optional<std::string> Invocation::Get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Invocation::Require(const std::string& name) const {
  auto value = Get(name);
  if (!value || value->empty()) {
    const OptionSpec* o = Find(name);
    throw UsageError(fmt::format("missing required option {}{}", name,
                                 o && !o->value_name.empty() ? " " + o->value_name : ""));
  }
  return *value;
}

std::vector<std::string> Invocation::All(const std::string& name) const {
  std::vector<std::string> out;
  auto [begin, end] = values_.equal_range(name);
  for (auto it = begin; it != end; ++it) out.push_back(it->second);
  return out;
}

double Invocation::GetDouble(const std::string& name, double fallback) const {
  const auto value = Get(name);
  if (!value) return fallback;
  try {
    std::size_t used = 0;
    const double x = std::stod(*value, &used);
    if (used != value->size()) throw std::invalid_argument("trailing");
    return x;
  } catch (const std::exception&) {
    throw UsageError(fmt::format("option {} needs a number, got '{}'", name, *value));
  }
}

long long Invocation::GetInt(const std::string& name, long long fallback) const {
  const auto value = Get(name);
  if (!value) return fallback;
  try {
    std::size_t used = 0;
    const long long x = std::stoll(*value, &used);
    if (used != value->size()) throw std::invalid_argument("trailing");
    return x;
  } catch (const std::exception&) {
    throw UsageError(fmt::format("option {} needs an integer, got '{}'", name, *value));
  }
}

Config& Invocation::config() {
  if (!config_) {
    ConfigSources sources;
    if (auto file = Get("--config")) sources.file = *file;
    sources.overrides = All("--set");
    config_ = LoadConfig(sources);
  }
  return *config_;
}

int Main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(ToolHelp().c_str(), stderr);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    if (args.size() > 1 && Table().count(args[1])) {
      std::fputs(CommandHelp(Table().at(args[1])).c_str(), stdout);
    } else {
      std::fputs(ToolHelp().c_str(), stdout);
    }
    return 0;
  }
  if (args[0] == "--version") args[0] = "version";
  const auto it = Table().find(args[0]);
  if (it == Table().end()) {
    std::string best;
    std::size_t best_d = 4;
    for (const auto& [name, spec] : Table()) {
      const std::size_t d = EditDistance(args[0], name);
      if (d < best_d) best_d = d, best = name;
    }
    std::fprintf(
        stderr, "landmarker: unknown command '%s'%s\nRun 'landmarker --help' for the list.\n",
        args[0].c_str(), best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best).c_str());
    return 2;
  }
  const CommandSpec& spec = it->second;
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (std::find(rest.begin(), rest.end(), "--help") != rest.end() ||
      std::find(rest.begin(), rest.end(), "-h") != rest.end()) {
    std::fputs(CommandHelp(spec).c_str(), stdout);
    return 0;
  }
  InstallCancelHandlers();
  try {
    Invocation invocation(spec, rest);
    if (invocation.Has("--quiet")) SetLogLevel(LogLevel::kWarn);
    if (invocation.Has("--verbose")) SetLogLevel(LogLevel::kDebug);
    if (auto mode = invocation.Get("--progress")) SetProgressMode(ParseProgressMode(*mode));
    const int code = spec.run(invocation);
    // Machine output on stdout is a result too: a full disk or closed pipe must not exit 0.
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
      throw IoError("stdout", errno ? fmt::format("write failed: {}", std::strerror(errno))
                                    : std::string("write failed (disk full or not writable)"));
    }
    return code;
  } catch (const Error& e) {
    std::fprintf(stderr, "landmarker %s: error: %s\n", spec.name.c_str(), e.what());
    if (e.kind() == ErrorKind::kUsage) {
      std::fprintf(stderr, "Run 'landmarker %s --help' for its options.\n", spec.name.c_str());
    }
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "landmarker %s: error: out of memory\n", spec.name.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "landmarker %s: internal error: %s\n", spec.name.c_str(), e.what());
    return 1;
  }
}

std::vector<std::string> SplitCommaList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

}  // namespace landmarker::cli
