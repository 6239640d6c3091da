#include "landmarker/config/config.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "yaml_apply.h"
#include "yaml_print.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace landmarker {

std::vector<std::string> Config::Check() { return CheckFields(*this); }

void ApplyConfigYaml(Config& config, const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not valid YAML: {}", source_name, e.what()));
  }
  ApplyYamlTree(root, source_name, [&](FieldVisitor& v) { config.Visit(v); });
}

void ApplyConfigOverride(Config& config, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string source = fmt::format("--set {}", assignment);
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(fmt::format("{}: expected section.key=value", source));
  }
  const std::string path = assignment.substr(0, eq);
  const std::string value_text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: value is not valid YAML: {}", source, e.what()));
  }
  if (!value.IsDefined() || value.IsNull()) value = YAML::Node(value_text);
  // Build {a: {b: {c: value}}} and apply it like a file holding just that key.
  YAML::Node root(YAML::NodeType::Map);
  YAML::Node cursor = root;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError(fmt::format("{}: empty key in '{}'", source, path));
    if (dot == std::string::npos) {
      cursor[part] = value;
      break;
    }
    YAML::Node next(YAML::NodeType::Map);
    cursor[part] = next;
    cursor.reset(next);
    start = dot + 1;
  }
  ApplyYamlTree(root, source, [&](FieldVisitor& v) { config.Visit(v); });
}

Config LoadConfig(const ConfigSources& sources) {
  Config config;
  if (!sources.file.empty()) {
    std::string text;
    try {
      text = ReadFileToString(sources.file);
    } catch (const Error& e) {
      throw ConfigError(e.what());
    }
    ApplyConfigYaml(config, text, sources.file.string());
  }
  for (const auto& assignment : sources.overrides) ApplyConfigOverride(config, assignment);
  const auto problems = config.Check();
  if (!problems.empty()) {
    throw ConfigError(fmt::format("invalid configuration: {}", fmt::join(problems, "; ")));
  }
  return config;
}

std::string ConfigToYaml(Config& config, bool comments) {
  return PrintYaml([&](FieldVisitor& v) { config.Visit(v); }, comments,
                   "landmarker configuration. Every key, its meaning, unit and default value.\n"
                   "Override with --config FILE (any subset of keys) and --set section.key=value.\n"
                   "Regenerate this file with: landmarker print-config > config/default.yaml");
}

std::filesystem::path WriteEffectiveConfig(Config& config, const std::filesystem::path& folder) {
  const auto path = folder / "config.yaml";
  WriteFileAtomic(path, ConfigToYaml(config, /*comments=*/false));
  return path;
}

}  // namespace landmarker
