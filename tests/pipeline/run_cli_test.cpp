// `landmarker run` end to end on a small simulated drive: the folder layout, that its COCO
// files are valid and agree with running build-map, detect and label one after another, and
// that bad input leaves no output folder behind.
#include "landmarker/core/atomic_file.h"
#include "landmarker/export/coco.h"
#include "landmarker/io/landmarks_json.h"
#include "sim_cache.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kFrames = 6;

test::SimDrive Drive() { return test::CachedSimDrive(kFrames, test::FastSimSettings()); }

std::size_t CountFiles(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(RunCli, WritesMapDetectionLabelsAndSummary) {
  const auto sim = Drive();
  ASSERT_FALSE(sim.drive.empty());
  const fs::path out = test::ScratchDir() / "out";
  const auto r = test::RunCli({"run", "--input", sim.drive.string(), "--output", out.string(),
                               "--method", "rules", "--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"map/map.pcd", "map/map.json", "detect/landmarks.json", "detect/clusters.pcd",
                           "detect/clusters.csv", "detect/landmarks.geojson", "coco/image_02.json",
                           "coco/image_03.json", "run_summary.json", "config.yaml"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_EQ(CountFiles(out / "overlays" / "image_02"), static_cast<std::size_t>(kFrames));

  const auto summary = nlohmann::json::parse(ReadFileToString(out / "run_summary.json"));
  EXPECT_EQ(summary["frames_processed"], 2 * kFrames);
  EXPECT_EQ(summary["map"]["scans"], kFrames);
  EXPECT_EQ(summary["detect"]["method"], "rules");
  for (const char* stage : {"build_map", "detect", "labelling_total"}) {
    EXPECT_TRUE(summary["seconds"].contains(stage)) << stage;
  }
  const LandmarkSet landmarks = ReadLandmarksJson(out / "detect" / "landmarks.json");
  ASSERT_FALSE(landmarks.landmarks.empty());
  EXPECT_TRUE(landmarks.origin.has_value());  // KITTI raw maps are georeferenced

  // Every annotation points at an image of the file and at a landmark that was detected.
  const CocoDataset coco = ReadCoco(out / "coco" / "image_02.json");
  EXPECT_EQ(coco.images.size(), static_cast<std::size_t>(kFrames));
  ASSERT_FALSE(coco.annotations.empty());
  std::set<std::int64_t> image_ids;
  for (const auto& image : coco.images) {
    image_ids.insert(image.id);
    EXPECT_TRUE(fs::exists(fs::path(coco.image_root) / image.file_name)) << image.file_name;
  }
  std::set<int> landmark_ids;
  for (const auto& l : landmarks.landmarks) landmark_ids.insert(l.id);
  for (const auto& a : coco.annotations) {
    EXPECT_TRUE(image_ids.count(a.image_id)) << a.id;
    EXPECT_TRUE(landmark_ids.count(a.landmark_id)) << a.landmark_id;
    EXPECT_GT(a.area, 0);
  }
  // No staging folder is left beside the output.
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();
  }
}

TEST(RunCli, EqualsBuildMapDetectLabelRunSeparately) {
  const auto sim = Drive();
  ASSERT_FALSE(sim.drive.empty());
  const fs::path dir = test::ScratchDir();
  const std::string drive = sim.drive.string();
  auto ok = [](const test::CliResult& r) {
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0;
  };
  ASSERT_TRUE(ok(test::RunCli({"run", "--input", drive, "--output", (dir / "run").string(), "--method",
                               "rules", "--no-overlays", "--progress", "none"})));
  ASSERT_TRUE(ok(test::RunCli({"build-map", "--input", drive, "--output", (dir / "map/map.pcd").string(),
                               "--progress", "none"})));
  ASSERT_TRUE(ok(test::RunCli({"detect", "--map", (dir / "map/map.pcd").string(), "--output",
                               (dir / "detect").string(), "--method", "rules", "--progress", "none"})));
  ASSERT_TRUE(ok(test::RunCli({"label", "--input", drive, "--landmarks", (dir / "detect/landmarks.json").string(),
                               "--map", (dir / "map/map.pcd").string(), "--output", (dir / "label").string(),
                               "--no-overlays", "--progress", "none"})));
  EXPECT_EQ(ReadFileToString(dir / "run/detect/landmarks.json"), ReadFileToString(dir / "detect/landmarks.json"));
  for (const char* camera : {"image_02", "image_03"}) {
    const std::string file = std::string("coco/") + camera + ".json";
    EXPECT_EQ(ReadFileToString(dir / "run" / file), ReadFileToString(dir / "label" / file)) << camera;
  }
}

TEST(RunCli, ForestRunUsesTheShippedModelsClasses) {
  const auto sim = Drive();
  ASSERT_FALSE(sim.drive.empty());
  const fs::path out = test::ScratchDir() / "out";
  const auto r = test::RunCli({"run", "--input", sim.drive.string(), "--output", out.string(), "--no-overlays",
                               "--cameras", "image_02", "--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CocoDataset coco = ReadCoco(out / "coco" / "image_02.json");
  std::vector<std::string> names;
  for (const auto& c : coco.categories) names.push_back(c.name);
  EXPECT_THAT(names, ::testing::ElementsAre("pole", "tree"));
  EXPECT_FALSE(fs::exists(out / "coco" / "image_03.json"));
}

TEST(RunCli, BadInputLeavesNoOutputFolder) {
  const fs::path dir = test::ScratchDir();
  fs::create_directories(dir / "empty_drive");
  auto r = test::RunCli({"run", "--input", (dir / "empty_drive").string(), "--output", (dir / "out").string(),
                         "--progress", "none"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("empty_drive"));
  EXPECT_FALSE(fs::exists(dir / "out"));

  r = test::RunCli({"run", "--input", (dir / "missing").string(), "--output", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing"));
  EXPECT_FALSE(fs::exists(dir / "out"));

  const auto sim = Drive();
  ASSERT_FALSE(sim.drive.empty());
  r = test::RunCli({"run", "--input", sim.drive.string(), "--output", (dir / "out").string(), "--model",
                    (dir / "no_model.yml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no_model.yml"));
  EXPECT_FALSE(fs::exists(dir / "out"));

  r = test::RunCli({"run", "--input", sim.drive.string(), "--output", (dir / "out").string(), "--cameras",
                    "image_09"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("image_09"));
  EXPECT_FALSE(fs::exists(dir / "out"));

  // A non-empty output folder is refused before any work, and kept as it was.
  fs::create_directories(dir / "taken");
  WriteFileAtomic(dir / "taken" / "keep.txt", "mine");
  r = test::RunCli({"run", "--input", sim.drive.string(), "--output", (dir / "taken").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--overwrite"));
  EXPECT_EQ(ReadFileToString(dir / "taken" / "keep.txt"), "mine");
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace landmarker
