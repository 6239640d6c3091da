#include "landmarker/batch/manifest.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstring>
#include <map>
#include <sstream>

namespace landmarker {
namespace fs = std::filesystem;
namespace {

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

// A drive's default name: its folder name (KITTI drives end in _sync, rigs in anything).
std::string DefaultName(const fs::path& input) {
  fs::path p = input.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

bool LooksLikeYaml(const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = Trim(line);
    if (line.empty() || line[0] == '#') continue;
    return line.rfind("drives:", 0) == 0;
  }
  return false;
}

std::vector<DriveEntry> ParseYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, fmt::format("not valid YAML: {}", e.what()));
  }
  const YAML::Node& drives = root["drives"];
  if (!drives || !drives.IsSequence()) throw InputError(source, "'drives' must be a list");
  std::vector<DriveEntry> entries;
  for (std::size_t i = 0; i < drives.size(); ++i) {
    const YAML::Node& d = drives[i];
    const std::string where = fmt::format("drives[{}]", i);
    DriveEntry e;
    if (d.IsScalar()) {
      e.input = d.as<std::string>();
    } else if (d.IsMap()) {
      for (const auto& kv : d) {
        const std::string key = kv.first.as<std::string>();
        if (key != "path" && key != "name" && key != "set" && key != "frames") {
          throw InputError(source, fmt::format("{}: unknown key '{}' (expected path, name, set, frames)", where, key));
        }
      }
      if (!d["path"] || !d["path"].IsScalar()) throw InputError(source, where + ": missing 'path'");
      e.input = d["path"].as<std::string>();
      if (d["name"]) e.name = d["name"].as<std::string>();
      if (d["frames"]) e.frames = d["frames"].as<std::string>();
      if (d["set"]) {
        if (d["set"].IsSequence()) {
          for (const auto& s : d["set"]) e.overrides.push_back(s.as<std::string>());
        } else if (d["set"].IsMap()) {
          for (const auto& kv : d["set"]) {
            e.overrides.push_back(kv.first.as<std::string>() + "=" + kv.second.as<std::string>());
          }
        } else {
          throw InputError(source, where + ": 'set' must be a list of key=value or a map");
        }
      }
    } else {
      throw InputError(source, where + ": must be a path or a map with 'path'");
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

std::vector<DriveEntry> ParseLines(const std::string& text) {
  std::vector<DriveEntry> entries;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = Trim(line);
    if (line.empty() || line[0] == '#') continue;
    DriveEntry e;
    e.input = line;
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace

std::vector<DriveEntry> ReadManifest(const fs::path& path) {
  const std::string text = ReadFileToString(path);
  const std::string source = path.string();
  std::vector<DriveEntry> entries = LooksLikeYaml(text) ? ParseYaml(text, source) : ParseLines(text);
  if (entries.empty()) throw InputError(source, "the manifest lists no drives");
  const fs::path base = fs::absolute(path).parent_path();
  std::map<std::string, std::size_t> names;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    DriveEntry& e = entries[i];
    if (e.input.is_relative()) e.input = (base / e.input).lexically_normal();
    if (e.name.empty()) e.name = DefaultName(e.input);
    if (e.name.empty() || e.name[0] == '.' || e.name.find('/') != std::string::npos) {
      throw InputError(source, fmt::format("entry {}: '{}' is not usable as a folder name", i + 1, e.name));
    }
    const auto [it, added] = names.emplace(e.name, i);
    if (!added) {
      throw InputError(source, fmt::format("entries {} and {} have the same name '{}'; give one a 'name'",
                                           it->second + 1, i + 1, e.name));
    }
  }
  return entries;
}

Shard ParseShard(const std::string& text, const std::function<const char*(const char*)>& env) {
  auto number = [&](const char* value, const char* what) -> std::size_t {
    std::size_t n = 0;
    const char* end = value + std::strlen(value);
    const auto [ptr, ec] = std::from_chars(value, end, n);
    if (ec != std::errc() || ptr != end) throw UsageError(fmt::format("{} is not a number: '{}'", what, value));
    return n;
  };
  Shard shard;
  if (text == "auto") {
    if (const char* id = env("SLURM_ARRAY_TASK_ID")) {
      const char* count = env("SLURM_ARRAY_TASK_COUNT");
      if (!count) throw UsageError("--shard auto: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
      const char* min = env("SLURM_ARRAY_TASK_MIN");
      const std::size_t first = min ? number(min, "SLURM_ARRAY_TASK_MIN") : 0;
      const std::size_t task = number(id, "SLURM_ARRAY_TASK_ID");
      if (task < first) throw UsageError("--shard auto: SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
      shard = {task - first, number(count, "SLURM_ARRAY_TASK_COUNT")};
    } else if (const char* index = env("JOB_COMPLETION_INDEX")) {
      const char* count = env("LANDMARKER_SHARD_COUNT");
      if (!count) throw UsageError("--shard auto: JOB_COMPLETION_INDEX is set; set LANDMARKER_SHARD_COUNT to the Job's completions");
      shard = {number(index, "JOB_COMPLETION_INDEX"), number(count, "LANDMARKER_SHARD_COUNT")};
    }
  } else {
    const auto slash = text.find('/');
    if (slash == std::string::npos) throw UsageError(fmt::format("--shard must be I/N or auto, got '{}'", text));
    shard = {number(text.substr(0, slash).c_str(), "shard index"), number(text.substr(slash + 1).c_str(), "shard count")};
  }
  if (shard.count == 0 || shard.index >= shard.count) {
    throw UsageError(fmt::format("shard {}/{}: need 0 <= I < N", shard.index, shard.count));
  }
  return shard;
}

std::vector<std::size_t> ShardIndices(std::size_t entries, const Shard& shard) {
  std::vector<std::size_t> out;
  for (std::size_t i = shard.index; i < entries; i += shard.count) out.push_back(i);
  return out;
}

}  // namespace landmarker
