#pragma once
// Many drives, one machine or many: each drive of the manifest runs `landmarker run` as its own
// process (a crash or out-of-memory in one drive cannot take the others down) into a temporary
// folder that is renamed into place when complete, with a DONE marker holding the config hash and
// the input fingerprint. Re-running skips finished drives and redoes changed or failed ones.

#include "landmarker/batch/manifest.h"

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

struct BatchOptions {
  std::filesystem::path output;            ///< DIR: one sub-folder per drive
  int jobs = 1;                            ///< drives processed at the same time
  Shard shard;                             ///< which drives of the manifest this job does
  std::filesystem::path landmarker_exe;    ///< the CLI that runs one drive (`run`)
  std::filesystem::path config_file;       ///< effective configuration passed to every drive
  std::string config_text;                 ///< its content (hashed into the DONE marker)
  std::string extra_hash_input;            ///< anything else that changes results (version)
  bool json_events = false;                ///< JSON-lines events on stderr instead of text
  bool merge_coco = true;                  ///< write DIR/merged_coco.json of all finished drives
};

enum class DriveStatus { kDone, kSkipped, kFailed, kCancelled };

struct DriveOutcome {
  std::string name;
  DriveStatus status = DriveStatus::kFailed;
  std::string error;          ///< last lines of the drive's log when it failed
  double seconds = 0.0;
  double max_rss_mib = 0.0;   ///< peak memory of the drive's process
};

struct BatchResult {
  std::vector<DriveOutcome> drives;  ///< in manifest order (this shard's drives only)
  std::size_t failed = 0;
  bool cancelled = false;
  std::filesystem::path merged_coco;  ///< empty when not written
};

/// Content of a DONE marker for a drive (stable JSON: hashes of config, options and input).
std::string DoneMarker(const DriveEntry& drive, const BatchOptions& options);
/// Fingerprint of a drive folder or file: a hash over relative paths, sizes and modification
/// times of every file under it (cheap, changes whenever a file is replaced or edited).
std::string InputFingerprint(const std::filesystem::path& input);

BatchResult RunBatch(const std::vector<DriveEntry>& manifest, const BatchOptions& options);

}  // namespace landmarker
