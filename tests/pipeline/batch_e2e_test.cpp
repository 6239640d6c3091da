// `landmarker batch` with the real `run` on simulated drives: a broken drive among good ones,
// SIGTERM in the middle and a resumed run that gives the same merged COCO as an uninterrupted
// one, and the Slurm / Kubernetes examples of tools/cluster run as written (with the variables
// the schedulers set).
#include "landmarker/core/atomic_file.h"
#include "landmarker/export/coco.h"
#include "sim_cache.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Three drives cut from one simulated drive (disjoint frame ranges) and one that is broken.
struct BatchSetup {
  fs::path dir, manifest, config;
};

BatchSetup MakeSetup() {
  const auto sim = test::CachedSimDrive(6, test::FastSimSettings());
  BatchSetup s;
  s.dir = test::ScratchDir();
  fs::create_directories(s.dir / "broken_drive");  // no scans, no calibration
  s.manifest = s.dir / "drives.yaml";
  WriteFileAtomic(s.manifest, "drives:\n"
                              "  - {name: a, path: " + sim.drive.string() + ", frames: \"0:1\"}\n"
                              "  - {name: broken, path: broken_drive}\n"
                              "  - {name: b, path: " + sim.drive.string() + ", frames: \"2:3\"}\n"
                              "  - {name: c, path: " + sim.drive.string() + ", frames: \"4:5\"}\n");
  s.config = s.dir / "batch.yaml";
  WriteFileAtomic(s.config, "detect:\n  method: rules\nlabels:\n  overlays: false\n");
  return s;
}

std::vector<std::string> BatchArgs(const BatchSetup& s, const fs::path& out) {
  return {"batch", "--manifest", s.manifest.string(), "--output", out.string(), "--jobs", "2",
          "--config", s.config.string(), "--progress", "plain"};
}

nlohmann::json Summary(const fs::path& out) {
  return nlohmann::json::parse(ReadFileToString(out / "batch_summary.shard0of1.json"));
}

std::string StatusOf(const nlohmann::json& summary, const std::string& name) {
  for (const auto& d : summary["drives"]) {
    if (d["name"] == name) return d["status"];
  }
  return "missing";
}

// Everything of a merged COCO file except its description.
nlohmann::json Content(const fs::path& coco) {
  auto j = nlohmann::json::parse(ReadFileToString(coco));
  return {j["images"], j["annotations"], j["categories"], j["info"]["image_root"]};
}

std::vector<std::string> Leftovers(const fs::path& out) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (name.find(".partial-") != std::string::npos || name.find("staging") != std::string::npos ||
        name.find(".tmp") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    test::ExecCli(args);
  }
  return pid;
}

// Exit status of `pid`, or -1 after `seconds` (the process is then killed).
int WaitFor(pid_t pid, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(BatchEndToEnd, BrokenDriveSigtermAndResumeGiveTheUninterruptedResult) {
  const BatchSetup s = MakeSetup();

  // Uninterrupted reference run: the broken drive fails, the others are done and merged.
  const fs::path reference = s.dir / "reference";
  auto r = test::RunCli(BatchArgs(s, reference), 600);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, ::testing::HasSubstr("broken"));
  auto summary = Summary(reference);
  EXPECT_EQ(StatusOf(summary, "broken"), "failed");
  for (const char* name : {"a", "b", "c"}) {
    EXPECT_EQ(StatusOf(summary, name), "done") << name;
    EXPECT_TRUE(fs::exists(reference / name / "DONE")) << name;
    EXPECT_TRUE(fs::exists(reference / name / "coco" / "image_02.json")) << name;
  }
  EXPECT_FALSE(fs::exists(reference / "broken"));
  ASSERT_TRUE(fs::exists(reference / "merged_coco.json"));
  const CocoDataset merged = ReadCoco(reference / "merged_coco.json");
  EXPECT_EQ(merged.images.size(), 2u * (2 + 2 + 2));  // two cameras, two frames per drive
  EXPECT_THAT(Leftovers(reference), ::testing::IsEmpty());

  // SIGTERM once the first drive is done: nothing partial remains.
  const fs::path out = s.dir / "interrupted";
  const pid_t pid = Spawn(BatchArgs(s, out), s.dir / "interrupted.log");
  const auto deadline = Clock::now() + std::chrono::seconds(300);
  while (!fs::exists(out / "a" / "DONE") && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(out / "a" / "DONE")) << ReadFileToString(s.dir / "interrupted.log");
  kill(pid, SIGTERM);
  const int code = WaitFor(pid, 120);
  EXPECT_NE(code, -1) << "batch did not stop after SIGTERM";
  EXPECT_NE(code, 0);
  EXPECT_THAT(Leftovers(out), ::testing::IsEmpty());
  for (const char* name : {"b", "c"}) {
    if (fs::exists(out / name)) {
      EXPECT_TRUE(fs::exists(out / name / "DONE")) << name;
    }
  }

  // Resumed: finished drives are skipped and the merged dataset equals the reference.
  r = test::RunCli(BatchArgs(s, out), 600);
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the broken drive still fails
  summary = Summary(out);
  EXPECT_EQ(StatusOf(summary, "a"), "skipped");
  EXPECT_EQ(StatusOf(summary, "broken"), "failed");
  ASSERT_TRUE(fs::exists(out / "merged_coco.json"));
  EXPECT_EQ(Content(out / "merged_coco.json"), Content(reference / "merged_coco.json"));
  EXPECT_THAT(Leftovers(out), ::testing::IsEmpty());
}

// Runs `command` with bash and `env` added to the environment; returns the exit code.
int RunShell(const std::string& command, const std::vector<std::string>& env, const fs::path& log) {
  std::string line;
  for (const auto& e : env) line += e + " ";
  line = "env " + line + "bash -c '" + command + "' > " + log.string() + " 2>&1";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BatchEndToEnd, SlurmArrayScriptAsWrittenCoversEveryDriveOnce) {
  const BatchSetup s = MakeSetup();
  const fs::path out = s.dir / "slurm_out";
  const fs::path script = test::SourceDir() / "tools/cluster/slurm_array.sbatch";
  ASSERT_TRUE(fs::exists(script));
  // Slurm sets these for `--array=3-4`: two tasks, ids offset by the array's minimum.
  for (int task : {3, 4}) {
    const fs::path log = s.dir / ("task" + std::to_string(task) + ".log");
    const int code = RunShell("bash " + script.string(),
                              std::vector<std::string>{"SLURM_ARRAY_TASK_ID=" + std::to_string(task), "SLURM_ARRAY_TASK_MIN=3",
                               "SLURM_ARRAY_TASK_COUNT=2", "MANIFEST=" + s.manifest.string(),
                               "OUT=" + out.string(), "CONFIG=" + s.config.string(),
                               std::string("LANDMARKER=") + LANDMARKER_CLI},
                              log);
    // Task 3 is shard 0 (drives a, b); task 4 is shard 1 (broken, c) and fails on the broken one.
    EXPECT_EQ(code, task == 3 ? 0 : 1) << ReadFileToString(log);
  }
  for (const char* name : {"a", "b", "c"}) EXPECT_TRUE(fs::exists(out / name / "DONE")) << name;
  const auto shard0 = nlohmann::json::parse(ReadFileToString(out / "batch_summary.shard0of2.json"));
  const auto shard1 = nlohmann::json::parse(ReadFileToString(out / "batch_summary.shard1of2.json"));
  EXPECT_EQ(shard0["drives"].size() + shard1["drives"].size(), 4u);
  // The merge the script's comment suggests.
  const auto r = test::RunCli({"merge-coco", (out / "a/coco/image_02.json").string(),
                               (out / "b/coco/image_02.json").string(), (out / "c/coco/image_02.json").string(),
                               "--output", (out / "merged_coco.json").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadCoco(out / "merged_coco.json").images.size(), 6u);
}

TEST(BatchEndToEnd, KubernetesIndexedJobCommandAsWritten) {
  const BatchSetup s = MakeSetup();
  const YAML::Node job = YAML::LoadFile((test::SourceDir() / "tools/cluster/k8s_indexed_job.yaml").string());
  const int completions = job["spec"]["completions"].as<int>();
  const YAML::Node container = job["spec"]["template"]["spec"]["containers"][0];
  std::string shard_count;
  for (const auto& e : container["env"]) {
    if (e["name"].as<std::string>() == "LANDMARKER_SHARD_COUNT") shard_count = e["value"].as<std::string>();
  }
  ASSERT_EQ(shard_count, std::to_string(completions)) << "LANDMARKER_SHARD_COUNT must equal completions";
  // The pod's command with /data mapped to the test folder and our manifest / binary.
  std::vector<std::string> command;
  for (const auto& a : container["command"]) command.push_back(a.as<std::string>());
  ASSERT_EQ(command.at(0), "landmarker");
  std::string line = LANDMARKER_CLI;
  for (std::size_t i = 1; i < command.size(); ++i) {
    std::string a = command[i];
    if (a == "/data/drives.txt") a = s.manifest.string();
    if (a.rfind("/data/", 0) == 0) a = (s.dir / a.substr(6)).string();
    line += " " + a;
  }
  line += " --config " + s.config.string();
  int failed_pods = 0;
  for (int index = 0; index < completions; ++index) {
    const fs::path log = s.dir / ("pod" + std::to_string(index) + ".log");
    const int code = RunShell(line, {"JOB_COMPLETION_INDEX=" + std::to_string(index),
                                     "LANDMARKER_SHARD_COUNT=" + shard_count}, log);
    EXPECT_TRUE(code == 0 || code == 1) << ReadFileToString(log);
    failed_pods += code != 0;
  }
  EXPECT_EQ(failed_pods, 1);  // the pod that got the broken drive
  for (const char* name : {"a", "b", "c"}) EXPECT_TRUE(fs::exists(s.dir / "out" / name / "DONE")) << name;
}

// The GNU parallel line of the README, run as written from a folder holding drives.yaml, with
// the built landmarker first on PATH.
TEST(BatchEndToEnd, ReadmeGnuParallelOneLinerAsWritten) {
  if (std::system("command -v parallel > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (tools/setup.sh installs it)";
  }
  std::string line;
  {
    std::istringstream readme(ReadFileToString(test::SourceDir() / "README.md"));
    for (std::string l; std::getline(readme, l);) {
      const auto start = l.find_first_not_of(' ');
      if (start != std::string::npos && l.compare(start, 9, "parallel ") == 0) line = l.substr(start);
    }
  }
  ASSERT_FALSE(line.empty()) << "no 'parallel ...' line in README.md";
  ASSERT_NE(line.find("--manifest drives.yaml"), std::string::npos) << line;
  const BatchSetup s = MakeSetup();
  // The drives are made quick with the test config, given right after "batch".
  const auto batch = line.find(" batch ");
  ASSERT_NE(batch, std::string::npos) << line;
  line.insert(batch + 7, "--config " + s.config.string() + " ");
  fs::rename(s.manifest, s.dir / "drives.yaml");
  fs::create_directories(s.dir / "bin");
  fs::create_symlink(LANDMARKER_CLI, s.dir / "bin" / "landmarker");
  const std::string command = "cd " + s.dir.string() + " && PATH=" + (s.dir / "bin").string() +
                              ":$PATH " + line + " > parallel.log 2>&1";
  const int status = std::system(command.c_str());
  // parallel's exit code is the number of failed jobs: the shard with the broken drive.
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1) << ReadFileToString(s.dir / "parallel.log");
  for (const char* name : {"a", "b", "c"}) EXPECT_TRUE(fs::exists(s.dir / "out" / name / "DONE")) << name;
  int summaries = 0;
  for (const auto& e : fs::directory_iterator(s.dir / "out")) {
    summaries += e.path().filename().string().rfind("batch_summary.shard", 0) == 0;
  }
  EXPECT_EQ(summaries, 4);
}

}  // namespace
}  // namespace landmarker
