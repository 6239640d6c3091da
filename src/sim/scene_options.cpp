#include "landmarker/sim/scene_options.h"

#include "config/yaml_apply.h"
#include "config/yaml_print.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace landmarker::sim {
namespace {

void CheckOrder(std::vector<std::string>& problems, const char* section, const char* lo_key,
                double lo, const char* hi_key, double hi) {
  if (lo > hi) {
    problems.push_back(
        fmt::format("{}.{} ({}) must not exceed {}.{} ({})", section, lo_key, lo, section, hi_key, hi));
  }
}

}  // namespace

std::vector<std::string> BuildingOptions::Check() const {
  std::vector<std::string> problems;
  CheckOrder(problems, "buildings", "min_length", min_length, "max_length", max_length);
  CheckOrder(problems, "buildings", "min_height", min_height, "max_height", max_height);
  return problems;
}

std::vector<std::string> TreeOptions::Check() const {
  std::vector<std::string> problems;
  CheckOrder(problems, "trees", "min_height", min_height, "max_height", max_height);
  CheckOrder(problems, "trees", "min_trunk_diameter", min_trunk_diameter, "max_trunk_diameter",
             max_trunk_diameter);
  return problems;
}

std::vector<std::string> SceneOptions::Check() {
  std::vector<std::string> problems = CheckFields(*this);
  for (auto& p : buildings.Check()) problems.push_back(std::move(p));
  for (auto& p : trees.Check()) problems.push_back(std::move(p));
  if (drive.start >= street.length - 20.0) {
    problems.push_back(fmt::format("drive.start ({}) must be at least 20 m before the street end "
                                   "(street.length {})",
                                   drive.start, street.length));
  }
  if (drive.speed_variation > drive.speed) {
    problems.push_back(fmt::format("drive.speed_variation ({}) must not exceed drive.speed ({})",
                                   drive.speed_variation, drive.speed));
  }
  return problems;
}

SceneOptions ParseSceneOptions(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not valid YAML: {}", source, e.what()));
  }
  SceneOptions options;
  ApplyYamlTree(root, source, [&](FieldVisitor& v) { options.Visit(v); });
  const auto problems = options.Check();
  if (!problems.empty()) throw ConfigError(fmt::format("{}: {}", source, problems.front()));
  return options;
}

SceneOptions LoadSceneOptions(const std::filesystem::path& path) {
  std::string text;
  try {
    text = ReadFileToString(path);
  } catch (const Error& e) {
    throw ConfigError(e.what());
  }
  return ParseSceneOptions(text, path.string());
}

std::string SceneOptionsToYaml(SceneOptions& options, bool comments) {
  return PrintYaml([&](FieldVisitor& v) { options.Visit(v); }, comments,
                   "landmarker scene file: what `landmarker simulate --scene FILE` builds.\n"
                   "The layout is drawn from these ranges with the simulation seed (sim.seed).\n"
                   "Any subset of keys may be given; the others keep these defaults.");
}

}  // namespace landmarker::sim
