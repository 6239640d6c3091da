#include "landmarker/batch/manifest.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

namespace landmarker {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(Manifest, PlainLinesWithCommentsAndRelativePaths) {
  const fs::path dir = test::ScratchDir();
  WriteFileAtomic(dir / "m.txt", "# drives\n\n2011_09_26_drive_0001_sync\n/abs/other_drive/  \n");
  const auto entries = ReadManifest(dir / "m.txt");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].name, "2011_09_26_drive_0001_sync");
  EXPECT_EQ(entries[0].input, dir / "2011_09_26_drive_0001_sync");
  EXPECT_EQ(entries[1].name, "other_drive");
  EXPECT_EQ(entries[1].input, fs::path("/abs/other_drive/"));
}

TEST(Manifest, YamlWithPerDriveOptions) {
  const fs::path dir = test::ScratchDir();
  WriteFileAtomic(dir / "m.yaml",
                  "drives:\n  - a/drive\n  - path: b/drive\n    name: second\n    frames: \"0:10\"\n"
                  "    set: {detect.method: rules}\n  - path: c\n    set: [\"labels.min_area=50\"]\n");
  const auto entries = ReadManifest(dir / "m.yaml");
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].name, "drive");
  EXPECT_EQ(entries[1].name, "second");
  EXPECT_EQ(entries[1].frames, "0:10");
  EXPECT_EQ(entries[1].overrides, std::vector<std::string>{"detect.method=rules"});
  EXPECT_EQ(entries[2].overrides, std::vector<std::string>{"labels.min_area=50"});
}

TEST(Manifest, DuplicateNamesAndBadEntriesAreErrors) {
  const fs::path dir = test::ScratchDir();
  WriteFileAtomic(dir / "dup.txt", "x/drive\ny/drive\n");
  try {
    ReadManifest(dir / "dup.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("dup.txt"));
    EXPECT_THAT(e.what(), HasSubstr("same name 'drive'"));
  }
  WriteFileAtomic(dir / "bad.yaml", "drives:\n  - pth: a\n");
  EXPECT_THROW(ReadManifest(dir / "bad.yaml"), Error);
  WriteFileAtomic(dir / "empty.txt", "# nothing\n");
  EXPECT_THROW(ReadManifest(dir / "empty.txt"), Error);
  EXPECT_THROW(ReadManifest(dir / "missing.txt"), Error);
}

TEST(Shard, ParsesExplicitAndSchedulerShards) {
  std::map<std::string, std::string> env;
  auto lookup = [&](const char* k) -> const char* {
    auto it = env.find(k);
    return it == env.end() ? nullptr : it->second.c_str();
  };
  Shard s = ParseShard("2/5", lookup);
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  s = ParseShard("auto", lookup);
  EXPECT_EQ(s.count, 1u);
  env = {{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "8"}};
  s = ParseShard("auto", lookup);
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 8u);
  env = {{"JOB_COMPLETION_INDEX", "0"}, {"LANDMARKER_SHARD_COUNT", "3"}};
  s = ParseShard("auto", lookup);
  EXPECT_EQ(s.index, 0u);
  EXPECT_EQ(s.count, 3u);
  env = {{"JOB_COMPLETION_INDEX", "0"}};
  EXPECT_THROW(ParseShard("auto", lookup), Error);
  for (const char* bad : {"3/3", "1", "a/b", "1/0", "-1/2", "1/2/3"}) {
    EXPECT_THROW(ParseShard(bad, lookup), Error) << bad;
  }
}

TEST(Shard, ShardsPartitionTheManifestExactly) {
  // Property: for any manifest size and shard count, every entry is in exactly one shard.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t n = rng() % 200, count = 1 + rng() % 17;
    std::vector<int> seen(n, 0);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t k : ShardIndices(n, {i, count})) {
        ASSERT_LT(k, n);
        ++seen[k];
      }
    }
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(seen[k], 1) << "n=" << n << " count=" << count;
  }
}

}  // namespace
}  // namespace landmarker
