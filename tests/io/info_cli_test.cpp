// `landmarker info` as a user runs it: every real cloud file (exit 0, each described), --json
// agreeing with the library, and bad files (exit 2, one line naming the file).
#include "io_test_helpers.h"

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::string> RealCloudFiles() {
  std::vector<std::string> files;
  const fs::path root = test::DataDir();
  if (!fs::is_directory(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".pcd" || ext == ".ply" || ext == ".bin" ||
                                    ext == ".xyz" || ext == ".las" || ext == ".laz")) {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(InfoCli, DescribesEveryRealCloudFile) {
  const auto files = RealCloudFiles();
  if (files.empty()) GTEST_SKIP() << "real data not found: " << test::DataDir();
  std::vector<std::string> args = {"info"};
  args.insert(args.end(), files.begin(), files.end());
  const auto result = test::RunCli(args, 120);
  ASSERT_FALSE(result.timed_out);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const auto& f : files) EXPECT_THAT(result.out, HasSubstr(f + "\n  format"));
}

TEST(InfoCli, OneFileOfEachKindExitsZero) {
  for (const char* relative :
       {"pcd_formats/pjlab_lidar2imu/2021-10-26-16-21-29-468.pcd", "pjlab_manual/0.pcd",
        "kitti_object/training/velodyne/000000.bin", "dales_objects/300.xyz"}) {
    const auto path = test::DataPath(relative);
    if (!fs::exists(path)) GTEST_SKIP() << "real data not found: " << path;
    const auto result = test::RunCli({"info", path.string()});
    EXPECT_EQ(result.exit_code, 0) << relative << ": " << result.err;
    EXPECT_THAT(result.out, HasSubstr("points     "));
    EXPECT_THAT(result.out, HasSubstr("bounds x"));
  }
}

TEST(InfoCli, JsonAgreesWithTheLibrary) {
  const auto dir = test::ScratchDir();
  PointCloud cloud = test::CloudWithEveryChannel(50, true);
  cloud.points[3].x() = std::numeric_limits<float>::quiet_NaN();
  const auto path = dir / "cloud.pcd";
  WriteCloud(path, cloud);
  const auto result = test::RunCli({"info", "--json", path.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto j = nlohmann::json::parse(result.out);
  ASSERT_EQ(j.size(), 1u);
  const CloudReadResult r = ReadCloudFile(path);
  EXPECT_EQ(j[0]["format"], "pcd");
  EXPECT_EQ(j[0]["encoding"], "binary");
  EXPECT_EQ(j[0]["points_in_file"], 50);
  EXPECT_EQ(j[0]["valid_points"], 49);
  EXPECT_EQ(j[0]["invalid_points"], 1);
  EXPECT_EQ(j[0]["fields"].size(), r.fields.size());
  EXPECT_EQ(j[0]["fields"][4]["name"], "time");
  EXPECT_EQ(j[0]["fields"][4]["size"], 8);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(j[0]["bounds"]["min"][k].get<double>(), r.bounds_min[k]);
    EXPECT_EQ(j[0]["bounds"]["max"][k].get<double>(), r.bounds_max[k]);
    EXPECT_EQ(j[0]["origin"][k].get<double>(), cloud.origin[k]);
  }
  EXPECT_THAT(result.err, HasSubstr("dropped 1 NaN/Inf points of 50"));
}

TEST(InfoCli, EmptyCloudIsReportedNotRefused) {
  const auto path = test::ScratchDir() / "empty.pcd";
  WriteCloud(path, PointCloud());
  const auto result = test::RunCli({"info", path.string()});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("(empty cloud)"));
  EXPECT_THAT(result.out, HasSubstr("bounds     none"));
}

TEST(InfoCli, BadFilesExitTwoWithOneLineNamingTheFile) {
  const auto dir = test::ScratchDir();
  const std::vector<fs::path> bad = {
      test::WriteBytes(dir / "truncated.pcd",
                       "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 9\nDATA binary\nabc"),
      test::WriteBytes(dir / "odd.bin", "12345"),
      test::WriteBytes(dir / "ragged.xyz", "1 2 3\n4 5\n"),
      test::WriteBytes(dir / "cut.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"),
      test::WriteBytes(dir / "scan.laz", "LASF"),
      dir / "missing.pcd",
      dir,
  };
  for (const auto& path : bad) {
    const auto result = test::RunCli({"info", path.string()});
    EXPECT_EQ(result.exit_code, 2) << path;
    EXPECT_THAT(result.err, HasSubstr("error: " + path.string() + ": ")) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
  // A good file next to a bad one is still described; the exit code reports the bad one.
  const auto good = dir / "good.pcd";
  WriteCloud(good, test::CloudWithEveryChannel(5, false));
  const auto mixed = test::RunCli({"info", (dir / "odd.bin").string(), good.string()});
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_THAT(mixed.out, HasSubstr(good.string()));
}

}  // namespace
}  // namespace landmarker
