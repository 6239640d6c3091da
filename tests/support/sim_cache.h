#pragma once
// A small simulated drive shared by the end-to-end tests of one build: generated once with
// `landmarker simulate` into a cache folder keyed by the CLI binary (size and mtime) and the
// arguments, so ctest's parallel test processes reuse it instead of simulating it again. The
// simulator is deterministic, so sharing cannot change what a test sees.

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker::test {

struct SimDrive {
  std::filesystem::path root;   ///< the --output folder of simulate
  std::filesystem::path drive;  ///< root/<date>/<date>_drive_0001_sync
  std::filesystem::path ground_truth;  ///< root/ground_truth
};

/// The drive `simulate --frames frames` with `extra` arguments (e.g. {"--set", "..."}) writes;
/// fails the calling test (ADD_FAILURE) and returns empty paths when simulation fails.
SimDrive CachedSimDrive(int frames, const std::vector<std::string>& extra = {});

/// The fast settings the end-to-end tests use (fewer azimuth steps than the HDL-64E default).
std::vector<std::string> FastSimSettings();

}  // namespace landmarker::test
