// The bad-input matrix: the CLI run on each kind of broken input or hostile environment must
// stop with exit code 1 (runtime/output failure) or 2 (bad input), a one-line message naming the
// file and the problem, within a time bound, and leave no partial output (no temporary or
// staging files, no half-written result). Inputs are made on the fly from a small simulated
// drive (3 frames, coarse LiDAR, quarter-size images).

#include "sim_cache.h"
#include "test_support.h"

#include "landmarker/io/cloud_io.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace landmarker {
namespace {
namespace fs = std::filesystem;
using test::CliResult;
using test::RunCli;

constexpr double kTimeout = 60.0;  // [s] a hang shows up as timed_out

const test::SimDrive& Sim() {
  static const test::SimDrive drive = test::CachedSimDrive(
      3, {"--set", "sim.lidar.azimuth_steps=500", "--set", "sim.cameras.scale=0.25"});
  return drive;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// Copies the simulated date folder (calibration + drive) into `dir`; returns the drive folder.
fs::path CopyDrive(const fs::path& dir) {
  const fs::path date = Sim().drive.parent_path();
  fs::copy(date, dir / date.filename(), fs::copy_options::recursive);
  return dir / date.filename() / Sim().drive.filename();
}

/// Replaces the line starting with `key` in `file` (removes it when `replacement` is empty).
void EditLine(const fs::path& file, const std::string& key, const std::string& replacement) {
  std::istringstream in(Slurp(file));
  std::string out, line;
  bool found = false;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) {
      found = true;
      if (replacement.empty()) continue;
      line = replacement;
    }
    out += line + "\n";
  }
  ASSERT_TRUE(found) << key << " not in " << file;
  Spit(file, out);
}

/// Names of temporary/staging leftovers anywhere under `dir`.
std::vector<std::string> Leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find(".tmp-") != std::string::npos || name.find(".staging-") != std::string::npos ||
        name.find(".old-") != std::string::npos) {
      found.push_back(it->path().string());
    }
  }
  return found;
}

/// The common assertions: failed with `code`, not by a signal or a hang, and stderr holds a
/// "landmarker CMD: error: ..." line containing every `needle` (file name and problem).
void ExpectFailure(const CliResult& r, int code, const std::vector<std::string>& needles) {
  EXPECT_FALSE(r.timed_out) << "hang: " << r.err;
  EXPECT_EQ(r.exit_code, code) << r.err;
  const auto at = r.err.find(": error: ");
  ASSERT_NE(at, std::string::npos) << "no error line: " << r.err;
  const std::string line = r.err.substr(at, r.err.find('\n', at) - at);
  for (const auto& n : needles) EXPECT_NE(line.find(n), std::string::npos) << n << " not in: " << line;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

class BadInputMatrix : public ::testing::Test {
 protected:
  void SetUp() override {
    if (Sim().drive.empty()) GTEST_SKIP() << "simulate failed";
    dir_ = test::ScratchDir();
  }
  void TearDown() override {
    if (!dir_.empty()) {
      EXPECT_EQ(Leftovers(dir_), std::vector<std::string>{});
    }
  }
  fs::path Scan() const { return Sim().drive / "velodyne_points" / "data" / "0000000000.bin"; }
  fs::path dir_;
};

// --- clouds ---------------------------------------------------------------------------

TEST_F(BadInputMatrix, TruncatedKittiScan) {
  const fs::path bad = dir_ / "truncated.bin";
  Spit(bad, Slurp(Scan()).substr(0, 1000));
  ExpectFailure(RunCli({"info", bad.string()}, kTimeout), 2,
                {bad.string(), "not a multiple of 16"});
}

TEST_F(BadInputMatrix, TruncatedBinaryPcd) {
  const fs::path full = dir_ / "scan.pcd";
  WriteCloud(full, ReadCloud(Scan()));
  const fs::path bad = dir_ / "truncated.pcd";
  const std::string bytes = Slurp(full);
  Spit(bad, bytes.substr(0, bytes.size() * 2 / 3));
  ExpectFailure(RunCli({"info", bad.string()}, kTimeout), 2, {bad.string(), "truncated"});
  // detect must refuse it before creating its output folder.
  const fs::path out = dir_ / "det";
  ExpectFailure(RunCli({"detect", "--map", bad.string(), "--output", out.string()}, kTimeout), 2,
                {bad.string(), "truncated"});
  EXPECT_FALSE(fs::exists(out));
}

std::string PcdHeader(int width, int points) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         std::to_string(width) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(points) + "\nDATA ascii\n";
}

TEST_F(BadInputMatrix, WrongPointsCount) {
  const fs::path more = dir_ / "more_points_than_lines.pcd";
  Spit(more, PcdHeader(5, 5) + "1 2 3\n4 5 6\n");
  ExpectFailure(RunCli({"info", more.string()}, kTimeout), 2, {more.string(), "POINTS 5"});
  const fs::path mismatch = dir_ / "points_not_width_x_height.pcd";
  Spit(mismatch, PcdHeader(2, 3) + "1 2 3\n4 5 6\n7 8 9\n");
  ExpectFailure(RunCli({"info", mismatch.string()}, kTimeout), 2, {mismatch.string(), "POINTS"});
}

TEST_F(BadInputMatrix, NanOnlyCloud) {
  const fs::path nan = dir_ / "nan.pcd";
  Spit(nan, PcdHeader(3, 3) + "nan nan nan\nnan 1 2\ninf 0 0\n");
  // A NaN-only file is readable (info reports it), but nothing can be detected on it.
  const CliResult info = RunCli({"info", "--json", nan.string()}, kTimeout);
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"invalid_points\": 3"), std::string::npos) << info.out;
  const fs::path out = dir_ / "det";
  ExpectFailure(RunCli({"detect", "--map", nan.string(), "--output", out.string()}, kTimeout), 2,
                {nan.string(), "no (valid) points"});
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BadInputMatrix, EmptyCloud) {
  const fs::path empty = dir_ / "empty.pcd";
  Spit(empty, PcdHeader(0, 0));
  const fs::path out = dir_ / "det";
  ExpectFailure(RunCli({"detect", "--map", empty.string(), "--output", out.string(), "--method",
                        "rules"}, kTimeout),
                2, {empty.string(), "no (valid) points"});
  EXPECT_FALSE(fs::exists(out));
}

// --- calibration and timestamps -------------------------------------------------------

TEST_F(BadInputMatrix, CalibrationMissingKey) {
  const fs::path drive = CopyDrive(dir_);
  const fs::path calib = drive.parent_path() / "calib_velo_to_cam.txt";
  EditLine(calib, "T:", "");
  const fs::path map = dir_ / "out" / "map.pcd";
  ExpectFailure(RunCli({"build-map", "--input", drive.string(), "--output", map.string()}, kTimeout),
                2, {"calib_velo_to_cam.txt", "missing key 'T'"});
  EXPECT_FALSE(fs::exists(map.parent_path()));
}

TEST_F(BadInputMatrix, CalibrationNonOrthonormalRotation) {
  const fs::path drive = CopyDrive(dir_);
  const fs::path calib = drive.parent_path() / "calib_velo_to_cam.txt";
  EditLine(calib, "R:", "R: 1.2 0 0 0 1 0 0 0 1");
  const fs::path map = dir_ / "out" / "map.pcd";
  ExpectFailure(RunCli({"build-map", "--input", drive.string(), "--output", map.string()}, kTimeout),
                2, {"calib_velo_to_cam.txt", "R: rotation is not orthonormal"});
  EXPECT_FALSE(fs::exists(map.parent_path()));
}

TEST_F(BadInputMatrix, NonMonotonicTimestamps) {
  for (const std::string stream : {"velodyne_points", "oxts", "image_02"}) {
    SCOPED_TRACE(stream);
    const fs::path root = dir_ / stream;
    fs::create_directories(root);
    const fs::path drive = CopyDrive(root);
    const fs::path stamps = drive / stream / "timestamps.txt";
    std::istringstream in(Slurp(stamps));
    std::string a, b, rest, line;
    std::getline(in, a);
    std::getline(in, b);
    while (std::getline(in, line)) rest += line + "\n";
    Spit(stamps, b + "\n" + a + "\n" + rest);  // line 2 is before line 1
    const fs::path map = root / "out" / "map.pcd";
    ExpectFailure(
        RunCli({"build-map", "--input", drive.string(), "--output", map.string()}, kTimeout), 2,
        {stamps.string(), "line 2: timestamp", "is not after line 1"});
    EXPECT_FALSE(fs::exists(map.parent_path()));
  }
}

// --- images -----------------------------------------------------------------------------

/// label on a copy of the drive, with the ground-truth landmarks and a map built once.
class LabelMatrix : public BadInputMatrix {
 protected:
  static fs::path Map() {
    static const fs::path map = [] {
      const fs::path m = Sim().root.parent_path() / (Sim().root.filename().string() + ".matrix_map") /
                         "map.pcd";
      if (!fs::exists(m)) {
        const fs::path mine = m.parent_path().string() + ".by-" + std::to_string(getpid());
        const CliResult r = RunCli({"build-map", "--input", Sim().drive.string(), "--output",
                                    (mine / "map.pcd").string(), "--quiet", "--progress", "none"},
                                   kTimeout);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        std::error_code ec;
        fs::rename(mine, m.parent_path(), ec);  // another process may have been first
        fs::remove_all(mine, ec);
      }
      return m;
    }();
    return map;
  }
  CliResult Label(const fs::path& drive, const fs::path& out) {
    return RunCli({"label", "--input", drive.string(), "--landmarks",
                   (Sim().ground_truth / "landmarks.json").string(), "--map", Map().string(),
                   "--output", out.string(), "--no-overlays", "--progress", "none"},
                  kTimeout);
  }
};

TEST_F(LabelMatrix, MissingImageIsSkippedAndReported) {
  // KITTI drives often lack some frames' images: the frame is skipped, reported on stderr and in
  // run_summary.json, and the rest is labelled (not an error).
  const fs::path drive = CopyDrive(dir_);
  fs::remove(drive / "image_02" / "data" / "0000000001.png");
  const fs::path out = dir_ / "labels";
  const CliResult r = Label(drive, out);
  EXPECT_FALSE(r.timed_out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("image_02 frame 1"), std::string::npos) << r.err;
  // The message names the folder the image is missing from.
  EXPECT_NE(r.err.find("no image file in image_02/data"), std::string::npos) << r.err;
  EXPECT_NE(Slurp(out / "run_summary.json").find("no image file in image_02/data"), std::string::npos);
  EXPECT_NE(r.out.find("\"frames_skipped\":1"), std::string::npos) << r.out;
}

TEST_F(LabelMatrix, ImageOfWrongSize) {
  const fs::path drive = CopyDrive(dir_);
  const fs::path image = drive / "image_02" / "data" / "0000000001.png";
  // A valid 8x4 PNG: the header check must refuse it against the calibrated size.
  fs::copy_file(drive / "image_03" / "data" / "0000000001.png", image,
                fs::copy_options::overwrite_existing);
  std::string bytes = Slurp(image);
  ASSERT_GT(bytes.size(), 24u);
  for (int k = 0; k < 8; ++k) bytes[16 + k] = "\0\0\0\x08\0\0\0\x04"[k];  // IHDR width, height
  Spit(image, bytes);
  const fs::path out = dir_ / "labels";
  ExpectFailure(Label(drive, out), 2, {image.string(), "image is 8x4 but camera 'image_02'"});
  EXPECT_FALSE(fs::exists(out));
}

// --- outputs ------------------------------------------------------------------------------

TEST_F(BadInputMatrix, OutputFolderNotWritable) {
  // As root, permission bits do not stop writes: a path below a regular file is unwritable for
  // everyone. Otherwise also try a read-only folder.
  const fs::path file = dir_ / "a_file";
  Spit(file, "x");
  std::vector<fs::path> parents = {file};
  if (geteuid() != 0) {
    const fs::path ro = dir_ / "read_only";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    parents.push_back(ro);
  }
  for (const fs::path& parent : parents) {
    SCOPED_TRACE(parent.string());
    ExpectFailure(RunCli({"build-map", "--input", Sim().drive.string(), "--output",
                          (parent / "map.pcd").string(), "--progress", "none"}, kTimeout),
                  1, {parent.string()});
    ExpectFailure(RunCli({"simulate", "--frames", "1", "--set", "sim.lidar.azimuth_steps=200",
                          "--output", (parent / "sim").string()}, kTimeout),
                  1, {parent.string()});
    ExpectFailure(RunCli({"detect", "--map", Scan().string(), "--method", "rules", "--output",
                          (parent / "det").string()}, kTimeout),
                  1, {parent.string()});
  }
  fs::permissions(dir_, fs::perms::owner_all);
  std::error_code ec;
  fs::permissions(dir_ / "read_only", fs::perms::owner_all, ec);
}

/// Runs the CLI with stdout sent to `stdout_path`; returns the exit code (stderr discarded).
int RunWithStdout(const std::vector<std::string>& args, const char* stdout_path) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(stdout_path, O_WRONLY);
    const int null = open("/dev/null", O_WRONLY);
    if (fd < 0 || null < 0) _exit(127);
    dup2(fd, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    test::ExecCli(args);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST_F(BadInputMatrix, FullDisk) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // Results on stdout: a full disk must not be reported as success.
  EXPECT_EQ(RunWithStdout({"info", "--json", Scan().string()}, "/dev/full"), 1);
  EXPECT_EQ(RunWithStdout({"print-config"}, "/dev/full"), 1);
  EXPECT_EQ(RunWithStdout({"print-config"}, "/dev/null"), 0);
  // An output file on a full disk: a link to /dev/full in our scratch folder (so that even a
  // regression that renames over the target only replaces the link, never the device).
  const fs::path full = dir_ / "full.pcd";
  fs::create_symlink("/dev/full", full);
  ExpectFailure(RunCli({"build-map", "--input", Sim().drive.string(), "--output", full.string(),
                        "--progress", "none"}, kTimeout),
                1, {full.string(), "write failed"});
  EXPECT_TRUE(fs::is_symlink(full));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_FALSE(fs::exists(dir_ / "full.json")) << "map.json written although the map failed";
}

// --- signals ------------------------------------------------------------------------------

/// Starts the CLI, waits until it has logged something (so it is past start-up, which can take
/// seconds on a loaded machine, and its handlers are installed), sends SIGTERM after a further
/// `delay`, and waits (bounded) for it to stop.
/// stderr goes to `err_file`.
CliResult RunAndTerminate(const std::vector<std::string>& args, std::chrono::milliseconds delay,
                          const fs::path& err_file) {
  CliResult result;
  const pid_t pid = fork();
  if (pid == 0) {
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    test::ExecCli(args);
  }
  int status = 0;
  bool reaped = false;  // it ended before the signal: the asserts will say why
  const auto started = std::chrono::steady_clock::now();
  std::error_code ec;
  while (!reaped && (fs::file_size(err_file, ec) == 0 || ec) &&
         std::chrono::steady_clock::now() - started < std::chrono::seconds(30)) {
    reaped = waitpid(pid, &status, WNOHANG) == pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!reaped) {
    std::this_thread::sleep_for(delay);
    kill(pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!reaped && waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      result.timed_out = true;
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.err = Slurp(err_file);
  return result;
}

TEST_F(BadInputMatrix, SigtermDuringSimulate) {
  // 200 full-resolution frames take minutes: the signal always arrives mid-run.
  const fs::path out = dir_ / "sim";
  const CliResult r = RunAndTerminate(
      {"simulate", "--frames", "200", "--output", out.string(), "--progress", "none"},
      std::chrono::milliseconds(500), dir_ / "stderr.txt");
  ExpectFailure(r, 1, {"interrupted"});
  EXPECT_FALSE(fs::exists(out)) << "partial output left";
}

TEST_F(BadInputMatrix, SigtermDuringRunOfRealDrive) {
  // run on the real drive takes over 10 s (build-map alone finishes within the delay on an idle
  // machine): the signal arrives while the map is being built.
  LANDMARKER_REQUIRE_DATA(drive, "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync");
  const fs::path out = dir_ / "out";
  const CliResult r = RunAndTerminate({"run", "--input", drive.string(), "--output", out.string(),
                                       "--progress", "none"},
                                      std::chrono::milliseconds(500), dir_ / "stderr.txt");
  ExpectFailure(r, 1, {"interrupted"});
  EXPECT_FALSE(fs::exists(out)) << "partial output left";
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace landmarker
