// `landmarker simulate` as a user runs it: a small drive with the effective config written next
// to it, bad scene files and occupied output folders rejected with exit code 2, --print-scene.
#include "landmarker/core/atomic_file.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::vector<std::string> kSmall = {"--set", "sim.lidar.azimuth_steps=300", "--set",
                                         "sim.cameras.scale=0.2", "--progress", "none"};

std::vector<std::string> Args(std::vector<std::string> a) {
  a.insert(a.end(), kSmall.begin(), kSmall.end());
  return a;
}

TEST(SimulateCli, WritesADriveWithItsConfigAndNothingElse) {
  const fs::path base = test::ScratchDir();
  const auto r = test::RunCli(Args({"simulate", "--output", (base / "out").string(), "--frames", "2", "--seed", "9"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("frames: 2"));
  const std::string config = ReadFileToString(base / "out" / "config.yaml");
  EXPECT_THAT(config, HasSubstr("frames: 2"));
  EXPECT_THAT(config, HasSubstr("seed: 9"));
  EXPECT_TRUE(fs::exists(base / "out" / "ground_truth" / "landmarks.json"));
  EXPECT_TRUE(fs::exists(base / "out" / "ground_truth" / "coco_image_02.json"));
  // The staging folder is gone: only the output remains.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(base)) names.push_back(e.path().filename().string());
  EXPECT_THAT(names, ::testing::ElementsAre("out"));
  // A second run into the same folder is refused unless --overwrite.
  const auto again = test::RunCli(Args({"simulate", "--output", (base / "out").string(), "--frames", "1"}));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("--overwrite"));
  const auto overwrite =
      test::RunCli(Args({"simulate", "--output", (base / "out").string(), "--frames", "1", "--overwrite"}));
  EXPECT_EQ(overwrite.exit_code, 0) << overwrite.err;
  EXPECT_THAT(ReadFileToString(base / "out" / "config.yaml"), HasSubstr("frames: 1"));
}

TEST(SimulateCli, BadSceneFileNamesTheKeyAndExitsTwo) {
  const fs::path base = test::ScratchDir();
  WriteFileAtomic(base / "scene.yaml", "trees:\n  count: many\n");
  const auto r = test::RunCli(Args({"simulate", "--output", (base / "out").string(), "--scene",
                                    (base / "scene.yaml").string()}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("scene.yaml: 'trees.count' must be a number in [0, 1000], got 'many'"));
  EXPECT_FALSE(fs::exists(base / "out"));
  const auto missing = test::RunCli(Args({"simulate", "--output", (base / "out").string(), "--scene",
                                          (base / "nope.yaml").string()}));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("nope.yaml"));
}

TEST(SimulateCli, PrintSceneIsTheShippedDefault) {
  const auto r = test::RunCli({"simulate", "--print-scene"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, ReadFileToString(test::SourceDir() / "datasets" / "street_default.yaml"));
  const auto bad = test::RunCli({"simulate", "--frames", "0", "--output", "x"});
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
}  // namespace landmarker
