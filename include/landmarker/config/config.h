#pragma once
// The whole configuration: one section per pipeline stage, each an options struct owned by its
// module. YAML files map onto it 1:1 (unknown keys and bad values are errors naming the key).
// Adding a section: include the module's options header and add one line to Config::Visit.

#include "landmarker/config/fields.h"
#include "landmarker/io/cloud_io.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

struct Config {
  CloudReadOptions io;

  void Visit(FieldVisitor& v) {
    v.Section("io", "point-cloud reading", [&](FieldVisitor& s) { io.Visit(s); });
  }
  /// Every violation of every section ("section.key: problem"); empty when valid.
  std::vector<std::string> Check();
};

/// Where the effective configuration comes from: defaults, then a YAML file, then overrides.
struct ConfigSources {
  std::filesystem::path file;            ///< empty: no file
  std::vector<std::string> overrides;    ///< "section.key=value", applied in order
};

/// Builds the effective configuration; throws Error(kConfig) naming the file or override and the
/// dotted key (with a "did you mean" suggestion for unknown keys).
Config LoadConfig(const ConfigSources& sources);
/// Applies YAML text on top of `config` (keys absent from the text keep their values).
void ApplyConfigYaml(Config& config, const std::string& yaml_text, const std::string& source_name);
/// Applies one "section.key=value" override.
void ApplyConfigOverride(Config& config, const std::string& assignment);
/// The configuration as YAML; with `comments`, each key is preceded by its doc line.
std::string ConfigToYaml(Config& config, bool comments);
/// Writes `config.yaml` into `folder` (atomically); returns the path written.
std::filesystem::path WriteEffectiveConfig(Config& config, const std::filesystem::path& folder);

}  // namespace landmarker
