#include "landmarker/batch/batch.h"

#include "fingerprint.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/export/merge.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <thread>

namespace landmarker {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

struct RunningDrive {
  std::size_t entry = 0;     ///< index into the manifest
  pid_t pid = -1;
  fs::path partial;          ///< temporary output folder
  fs::path log;
  Clock::time_point start;
};

std::string HostName() {
  char name[256] = {0};
  if (gethostname(name, sizeof(name) - 1) != 0) return "host";
  return name;
}

fs::path PartialFolder(const fs::path& output, const std::string& name) {
  return output / fmt::format(".{}.partial-{}-{}", name, HostName(), getpid());
}

// Removes partial folders of this shard's drives left by a killed earlier run, and the staging
// folders ("." + partial name + ".staging-PID") a killed `run` left beside them. Another shard
// never owns these names (each drive belongs to one shard), so this is safe on a shared disk.
void RemoveStalePartials(const fs::path& output, const std::string& name) {
  std::error_code ec;
  const std::string prefix = "." + name + ".partial-";
  for (const auto& e : fs::directory_iterator(output, ec)) {
    const std::string file = e.path().filename().string();
    if (file.rfind(prefix, 0) == 0 || file.rfind("." + prefix, 0) == 0) fs::remove_all(e.path(), ec);
  }
}

std::string LastLines(const fs::path& log, std::size_t count) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string out;
  for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i) {
    out += (out.empty() ? "" : " | ") + lines[i];
  }
  return out.empty() ? "no output" : out;
}

pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  std::vector<std::string> storage = args;
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::fprintf(stderr, "cannot start %s\n", argv[0]);
  _exit(127);
}

class Reporter {
 public:
  Reporter(bool json, std::size_t total) : json_(json), total_(total) {}
  void Started(const std::string& name) {
    if (json_) Emit({{"event", "drive_started"}, {"drive", name}});
  }
  void Finished(const DriveOutcome& o) {
    ++finished_;
    static const char* kNames[] = {"done", "skipped", "failed", "cancelled"};
    const char* status = kNames[static_cast<int>(o.status)];
    if (json_) {
      nlohmann::ordered_json j = {{"event", "drive_finished"}, {"drive", o.name}, {"status", status},
                                  {"seconds", o.seconds}, {"max_rss_mib", o.max_rss_mib},
                                  {"finished", finished_}, {"total", total_}};
      if (!o.error.empty()) j["error"] = o.error;
      Emit(j);
      return;
    }
    if (o.status == DriveStatus::kSkipped) {
      LogInfo("[{}/{}] {}: up to date, skipped", finished_, total_, o.name);
    } else if (o.status == DriveStatus::kDone) {
      LogInfo("[{}/{}] {}: done in {:.1f} s, peak memory {:.0f} MiB", finished_, total_, o.name, o.seconds,
              o.max_rss_mib);
    } else {
      LogWarn("[{}/{}] {}: {} after {:.1f} s: {}", finished_, total_, o.name, status, o.seconds, o.error);
    }
  }

 private:
  void Emit(const nlohmann::ordered_json& j) {
    const std::string line = j.dump() + "\n";
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
  }
  bool json_;
  std::size_t total_;
  std::size_t finished_ = 0;
};

bool IsUpToDate(const fs::path& folder, const std::string& marker) {
  std::error_code ec;
  if (!fs::is_regular_file(folder / "DONE", ec)) return false;
  try {
    return ReadFileToString(folder / "DONE") == marker;
  } catch (const Error&) {
    return false;
  }
}

// Puts a finished partial folder in place of the old result (if any) with renames only.
void Publish(const fs::path& partial, const fs::path& final_folder) {
  std::error_code ec;
  const fs::path old = final_folder.parent_path() / fmt::format(".{}.old-{}", final_folder.filename().string(), getpid());
  if (fs::exists(final_folder, ec)) {
    fs::rename(final_folder, old, ec);
    if (ec) throw IoError(final_folder.string(), "cannot move the previous result aside: " + ec.message());
  }
  fs::rename(partial, final_folder, ec);
  if (ec) throw IoError(final_folder.string(), "cannot move the result into place: " + ec.message());
  fs::remove_all(old, ec);
}

fs::path MergeFinished(const std::vector<DriveEntry>& manifest, const fs::path& output) {
  std::vector<CocoSource> sources;
  for (const auto& drive : manifest) {
    const fs::path coco = output / drive.name / "coco";
    std::error_code ec;
    if (!fs::is_directory(coco, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(coco, ec)) {
      if (e.path().extension() == ".json") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) sources.push_back({f, ReadCoco(f)});
  }
  if (sources.empty()) return {};
  const fs::path merged = output / "merged_coco.json";
  WriteCoco(merged, MergeCoco(sources, merged).dataset);
  return merged;
}

}  // namespace

std::string DoneMarker(const DriveEntry& drive, const BatchOptions& options) {
  std::string settings = options.config_text + "\n" + options.extra_hash_input + "\nframes=" + drive.frames;
  for (const auto& o : drive.overrides) settings += "\nset " + o;
  nlohmann::ordered_json j = {{"drive", drive.name},
                              {"input", drive.input.string()},
                              {"config_hash", HashHex(settings)},
                              {"input_fingerprint", InputFingerprint(drive.input)}};
  return j.dump(1) + "\n";
}

BatchResult RunBatch(const std::vector<DriveEntry>& manifest, const BatchOptions& options) {
  std::error_code ec;
  fs::create_directories(options.output, ec);
  if (ec) throw IoError(options.output.string(), "cannot create the output folder: " + ec.message());
  fs::create_directories(options.output / ".logs", ec);

  const std::vector<std::size_t> mine = ShardIndices(manifest.size(), options.shard);
  BatchResult result;
  std::map<std::size_t, DriveOutcome> outcomes;
  Reporter reporter(options.json_events, mine.size());
  LogInfo("batch: {} of {} drives in shard {}/{}, {} at a time -> {}", mine.size(), manifest.size(),
          options.shard.index, options.shard.count, options.jobs, options.output.string());

  std::vector<std::size_t> queue;
  std::map<std::size_t, std::string> markers;
  for (std::size_t i : mine) {
    const DriveEntry& drive = manifest[i];
    RemoveStalePartials(options.output, drive.name);
    if (!fs::exists(drive.input, ec)) {
      DriveOutcome o{drive.name, DriveStatus::kFailed, drive.input.string() + ": no such drive", 0, 0};
      reporter.Finished(o);
      outcomes[i] = o;
      continue;
    }
    markers[i] = DoneMarker(drive, options);
    if (IsUpToDate(options.output / drive.name, markers[i])) {
      DriveOutcome o{drive.name, DriveStatus::kSkipped, "", 0, 0};
      reporter.Finished(o);
      outcomes[i] = o;
      continue;
    }
    queue.push_back(i);
  }

  std::vector<RunningDrive> running;
  std::size_t next = 0;
  while (next < queue.size() || !running.empty()) {
    if (CancelRequested()) break;
    while (next < queue.size() && running.size() < static_cast<std::size_t>(std::max(1, options.jobs))) {
      const std::size_t i = queue[next++];
      const DriveEntry& drive = manifest[i];
      RunningDrive r;
      r.entry = i;
      r.partial = PartialFolder(options.output, drive.name);
      r.log = options.output / ".logs" / (drive.name + ".log");
      fs::remove_all(r.partial, ec);
      std::vector<std::string> args = {options.landmarker_exe.string(), "run", "--input", drive.input.string(),
                                       "--output", r.partial.string(), "--progress", "plain"};
      if (!options.config_file.empty()) args.insert(args.end(), {"--config", options.config_file.string()});
      if (!drive.frames.empty()) args.insert(args.end(), {"--frames", drive.frames});
      for (const auto& o : drive.overrides) args.insert(args.end(), {"--set", o});
      r.start = Clock::now();
      r.pid = Spawn(args, r.log);
      reporter.Started(drive.name);
      running.push_back(r);
    }
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = std::find_if(running.begin(), running.end(), [&](const RunningDrive& r) { return r.pid == pid; });
    if (it == running.end()) continue;
    const RunningDrive r = *it;
    running.erase(it);
    const DriveEntry& drive = manifest[r.entry];
    DriveOutcome o;
    o.name = drive.name;
    o.seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    o.max_rss_mib = usage.ru_maxrss / 1024.0;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
      try {
        WriteFileAtomic(r.partial / "DONE", markers[r.entry]);
        fs::copy_file(r.log, r.partial / "run.log", fs::copy_options::overwrite_existing, ec);
        Publish(r.partial, options.output / drive.name);
        o.status = DriveStatus::kDone;
      } catch (const Error& e) {
        o.status = DriveStatus::kFailed;
        o.error = e.what();
      }
    } else {
      o.status = CancelRequested() ? DriveStatus::kCancelled : DriveStatus::kFailed;
      o.error = WIFSIGNALED(status) ? fmt::format("killed by signal {}; {}", WTERMSIG(status), LastLines(r.log, 2))
                                    : fmt::format("exit code {}: {}", WEXITSTATUS(status), LastLines(r.log, 2));
    }
    if (o.status != DriveStatus::kDone) RemoveStalePartials(options.output, manifest[r.entry].name);
    reporter.Finished(o);
    outcomes[r.entry] = o;
  }

  if (CancelRequested()) {
    result.cancelled = true;
    for (const auto& r : running) kill(r.pid, SIGTERM);
    const auto deadline = Clock::now() + std::chrono::seconds(30);
    for (const auto& r : running) {
      int status = 0;
      while (waitpid(r.pid, &status, WNOHANG) == 0) {
        if (Clock::now() > deadline) {
          kill(r.pid, SIGKILL);
          waitpid(r.pid, &status, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      RemoveStalePartials(options.output, manifest[r.entry].name);  // also a killed run's staging
      outcomes[r.entry] = {manifest[r.entry].name, DriveStatus::kCancelled, "interrupted", 0, 0};
    }
    for (std::size_t k = next; k < queue.size(); ++k) {
      outcomes[queue[k]] = {manifest[queue[k]].name, DriveStatus::kCancelled, "not started", 0, 0};
    }
  }

  for (std::size_t i : mine) {
    result.drives.push_back(outcomes[i]);
    if (outcomes[i].status == DriveStatus::kFailed) ++result.failed;
  }
  if (!result.cancelled && options.merge_coco && options.shard.count == 1) {
    result.merged_coco = MergeFinished(manifest, options.output);
  }
  return result;
}

}  // namespace landmarker
