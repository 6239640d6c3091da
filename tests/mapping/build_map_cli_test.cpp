#include "landmarker/io/cloud_io.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

TEST(BuildMapCli, WritesMapJsonAndConfig) {
  LANDMARKER_REQUIRE_DATA(drive, "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync");
  const fs::path out = test::ScratchDir() / "out";
  const auto r =
      test::RunCli({"build-map", "--input", drive.string(), "--output", (out / "map.pcd").string(),
                    "--frames", "3:6", "--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "map.pcd"));
  ASSERT_TRUE(fs::exists(out / "config.yaml"));
  const auto j = nlohmann::json::parse(std::ifstream(out / "map.json"));
  EXPECT_EQ(j["frame"], "enu");
  double latitude = 0;  // the first fix used: frame 3's
  std::ifstream(drive / "oxts/data/0000000003.txt") >> latitude;
  EXPECT_DOUBLE_EQ(j["origin"]["latitude"].get<double>(), latitude);
  EXPECT_EQ(j["scans_used"].get<int>(), 2);
  EXPECT_TRUE(j["deskew"].get<bool>());
  EXPECT_GT(j["skipped_count"].get<int>(), 0);
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["points"], j["point_count"]);
  const PointCloud map = ReadCloud(out / "map.pcd");
  EXPECT_EQ(map.size(), j["point_count"].get<std::size_t>());
  ASSERT_TRUE(map.has_source());
  ASSERT_TRUE(map.has_intensity());
  for (std::uint32_t s : map.source) ASSERT_TRUE(s == 3 || s == 4) << s;
  // Frames 5 (no OXTS) and 6 (no scan) are reported, on stderr and in map.json.
  EXPECT_NE(r.err.find("velodyne_points frame 5 (1): no OXTS file in oxts/data"), std::string::npos) << r.err;
  EXPECT_EQ(j["skipped"][0], "velodyne_points frame 5 (1): no OXTS file in oxts/data");
}

TEST(BuildMapCli, BadInputsExitWithTwo) {
  const fs::path out = test::ScratchDir();
  auto r = test::RunCli(
      {"build-map", "--input", (out / "absent").string(), "--output", (out / "m.pcd").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such file or folder"), std::string::npos) << r.err;
  r = test::RunCli({"build-map", "--input", out.string(), "--output", (out / "m.las").string()});
  EXPECT_EQ(r.exit_code, 2);
  r = test::RunCli({"build-map", "--input", out.string(), "--output", (out / "m.pcd").string(),
                    "--frames", "5:1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'5:1' ends before it starts"), std::string::npos) << r.err;
  r = test::RunCli({"build-map", "--output", (out / "m.pcd").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out / "m.pcd"));
}

}  // namespace
}  // namespace landmarker
