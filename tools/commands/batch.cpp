// landmarker batch: `run` on every drive of a manifest, resumable, shardable across a cluster.
#include "cli.h"

#include "landmarker/batch/batch.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/core/version.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdlib>

namespace landmarker::cli {
namespace {

std::string StatusName(DriveStatus s) {
  switch (s) {
    case DriveStatus::kDone: return "done";
    case DriveStatus::kSkipped: return "skipped";
    case DriveStatus::kFailed: return "failed";
    case DriveStatus::kCancelled: return "cancelled";
  }
  return "unknown";
}

int RunBatchCommand(Invocation& invocation) {
  const auto manifest = ReadManifest(invocation.Require("--manifest"));
  BatchOptions options;
  options.output = std::filesystem::absolute(invocation.Require("--output"));
  options.jobs = static_cast<int>(invocation.GetInt("--jobs", 1));
  if (options.jobs < 1 || options.jobs > 256) throw UsageError("--jobs must be in [1, 256]");
  options.shard = ParseShard(invocation.Get("--shard").value_or("0/1"), [](const char* k) { return std::getenv(k); });
  options.landmarker_exe = std::filesystem::read_symlink("/proc/self/exe");
  options.json_events = GetProgressMode() == ProgressMode::kJson;
  options.merge_coco = !invocation.Has("--no-merge");

  // Every drive gets the batch's effective configuration as a file (per-drive --set on top).
  Config& config = invocation.config();
  options.config_text = ConfigToYaml(config, false);
  options.config_file = options.output / fmt::format("config.shard{}of{}.yaml", options.shard.index, options.shard.count);
  WriteFileAtomic(options.config_file, options.config_text);
  options.extra_hash_input = "landmarker " + VersionString();

  const BatchResult result = RunBatch(manifest, options);

  nlohmann::ordered_json summary = {{"shard", fmt::format("{}/{}", options.shard.index, options.shard.count)},
                                    {"drives", nlohmann::ordered_json::array()}};
  std::size_t done = 0, skipped = 0;
  for (const auto& d : result.drives) {
    nlohmann::ordered_json j = {{"name", d.name}, {"status", StatusName(d.status)}, {"seconds", d.seconds},
                                {"max_rss_mib", d.max_rss_mib}};
    if (!d.error.empty()) j["error"] = d.error;
    summary["drives"].push_back(j);
    done += d.status == DriveStatus::kDone;
    skipped += d.status == DriveStatus::kSkipped;
  }
  if (!result.merged_coco.empty()) summary["merged_coco"] = result.merged_coco.string();
  WriteFileAtomic(options.output / fmt::format("batch_summary.shard{}of{}.json", options.shard.index, options.shard.count),
                  summary.dump(1) + "\n");

  LogInfo("batch: {} done, {} skipped (up to date), {} failed{}", done, skipped, result.failed,
          result.cancelled ? ", interrupted" : "");
  for (const auto& d : result.drives) {
    if (d.status == DriveStatus::kFailed) LogError("  {}: {}", d.name, d.error);
  }
  if (!result.merged_coco.empty()) LogInfo("merged COCO of all finished drives: {}", result.merged_coco.string());
  return result.failed > 0 || result.cancelled ? 1 : 0;
}

const bool kRegistered = Register({
    .name = "batch",
    .summary = "run many drives from a manifest: resumable, parallel, shardable",
    .description =
        "Each drive runs `landmarker run` in its own process into DIR/<drive>/ (written under a\n"
        "temporary name, renamed when complete, with a DONE marker of the config hash and input\n"
        "fingerprint). Re-running skips finished drives and redoes changed or failed ones; a failing\n"
        "drive never stops the others; the exit code is 1 if any failed.\n"
        "--shard I/N takes drives i with i % N == I, so N independent jobs cover the manifest once;\n"
        "--shard auto reads SLURM_ARRAY_TASK_ID/_COUNT (Slurm arrays) or JOB_COMPLETION_INDEX with\n"
        "LANDMARKER_SHARD_COUNT (Kubernetes Indexed Jobs). Unsharded runs also write\n"
        "DIR/merged_coco.json; for shards, merge at the end with `landmarker merge-coco`.",
    .options = {{"--manifest", "FILE", "drives: one path per line, or YAML `drives:` (required)"},
                {"--output", "DIR", "output folder, one sub-folder per drive (required)"},
                {"--jobs", "N", "drives processed at the same time (default 1)"},
                {"--shard", "I/N|auto", "process only shard I of N (default 0/1)"},
                {"--no-merge", "", "do not write DIR/merged_coco.json"}},
    .run = RunBatchCommand,
});

}  // namespace
}  // namespace landmarker::cli
