#pragma once
// The batch manifest (which drives to process, with optional per-drive options) and sharding,
// so that N independent jobs of a cluster scheduler cover every drive exactly once.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace landmarker {

struct DriveEntry {
  std::string name;                    ///< output folder name, unique in the manifest
  std::filesystem::path input;         ///< the drive (absolute, or relative to the manifest)
  std::vector<std::string> overrides;  ///< per-drive "section.key=value" settings
  std::string frames;                  ///< optional "A:B[:S]" frame range for `run`
};

/// Reads a manifest: plain text (one drive path per line, `#` comments, blank lines ignored) or
/// YAML (`drives:` list of paths or of maps with `path`, optional `name`, `set` and `frames`).
/// Relative paths are resolved against the manifest's folder. Throws InputError naming the file
/// and line/entry for malformed entries and duplicate names.
std::vector<DriveEntry> ReadManifest(const std::filesystem::path& path);

/// Which part of the manifest this job processes: drives i with i % count == index.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};

/// Parses "I/N" (0 <= I < N) or "auto": Slurm job arrays (SLURM_ARRAY_TASK_ID minus
/// SLURM_ARRAY_TASK_MIN, of SLURM_ARRAY_TASK_COUNT), else a Kubernetes Indexed Job
/// (JOB_COMPLETION_INDEX, of LANDMARKER_SHARD_COUNT), else 0/1. Throws UsageError otherwise.
/// `env` looks up environment variables (injectable for tests).
Shard ParseShard(const std::string& text, const std::function<const char*(const char*)>& env);

/// Indices of the manifest entries in `shard`, in manifest order.
std::vector<std::size_t> ShardIndices(std::size_t entries, const Shard& shard);

}  // namespace landmarker
