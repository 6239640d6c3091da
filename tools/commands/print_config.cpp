// landmarker print-config: the full effective configuration as YAML, defaults included.
#include "cli.h"

#include <cstdio>

namespace landmarker::cli {
namespace {

int RunPrintConfig(Invocation& invocation) {
  const bool comments = !invocation.Has("--no-comments");
  std::fputs(ConfigToYaml(invocation.config(), comments).c_str(), stdout);
  return 0;
}

const bool kRegistered = Register({
    .name = "print-config",
    .summary = "print the effective configuration (defaults + --config + --set) as YAML",
    .description =
        "With no --config/--set this is config/default.yaml: every key with its meaning and unit.",
    .options = {{"--no-comments", "", "values only, without the doc comments"}},
    .run = RunPrintConfig,
});

}  // namespace
}  // namespace landmarker::cli
