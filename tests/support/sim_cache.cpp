#include "sim_cache.h"

#include "test_support.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <thread>

namespace landmarker::test {
namespace fs = std::filesystem;

namespace {

std::string CacheKey(int frames, const std::vector<std::string>& extra) {
  std::error_code ec;
  const fs::path cli = LANDMARKER_CLI;
  std::string text = std::to_string(fs::file_size(cli, ec)) + "|" +
                     std::to_string(fs::last_write_time(cli, ec).time_since_epoch().count()) + "|" +
                     std::to_string(frames);
  for (const auto& a : extra) text += "|" + a;
  return std::to_string(std::hash<std::string>{}(text));
}

fs::path FindDrive(const fs::path& root) {
  std::error_code ec;
  for (const auto& date : fs::directory_iterator(root, ec)) {
    if (!date.is_directory() || date.path().filename() == "ground_truth") continue;
    for (const auto& drive : fs::directory_iterator(date.path(), ec)) {
      if (drive.is_directory() && drive.path().filename().string().ends_with("_sync")) return drive.path();
    }
  }
  return {};
}

}  // namespace

std::vector<std::string> FastSimSettings() { return {"--set", "sim.lidar.azimuth_steps=1500"}; }

SimDrive CachedSimDrive(int frames, const std::vector<std::string>& extra) {
  const fs::path base = fs::temp_directory_path() / "landmarker_tests" / "sim_cache";
  const fs::path root = base / CacheKey(frames, extra);
  std::error_code ec;
  if (!fs::exists(root / "ground_truth" / "landmarks.json", ec)) {
    // simulate stages its output and renames it into place, so a concurrent process either
    // finds the finished folder or loses the rename race harmlessly.
    const fs::path mine = base / (root.filename().string() + ".by-" + std::to_string(getpid()));
    fs::remove_all(mine, ec);
    fs::create_directories(base, ec);
    std::vector<std::string> args = {"simulate", "--output", mine.string(), "--frames",
                                     std::to_string(frames), "--quiet", "--progress", "none"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = RunCli(args, 600);
    if (r.exit_code != 0) {
      ADD_FAILURE() << "simulate failed: " << r.err;
      return {};
    }
    fs::rename(mine, root, ec);  // fails if another process was first: use theirs
    fs::remove_all(mine, ec);
  }
  return {root, FindDrive(root), root / "ground_truth"};
}

}  // namespace landmarker::test
