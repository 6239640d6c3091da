// The detect, eval and gt-from-labels commands end to end: outputs, exit codes, bad input.
#include "../segmentation/scenes.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path WriteStreetMap(const fs::path& dir, bool with_nans = false) {
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  test::AddCylinder(map.points, -2, 1, 0.1, 0.05, 5.0, 0.05, 16, 0.003, 3);
  if (with_nans) map.points.insert(map.points.end(), 20, Eigen::Vector3f(NAN, 1.0f, 2.0f));
  const fs::path path = dir / "map.pcd";
  WriteCloud(path, map);
  return path;
}

TEST(DetectCli, RulesOnASyntheticMap) {
  const fs::path dir = test::ScratchDir();
  const fs::path map = WriteStreetMap(dir);
  WriteFileAtomic(dir / "map.json", R"({"origin": {"latitude": 49.0, "longitude": 8.4, "altitude": 110}})");
  const auto r = test::RunCli({"detect", "--map", map.string(), "--output", (dir / "out").string(),
                               "--method", "rules"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["landmarks"], 1);
  EXPECT_EQ(summary["georeferenced"], true);
  for (const char* file : {"landmarks.json", "landmarks.geojson", "candidates.json", "clusters.pcd",
                           "clusters.csv", "config.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / file)) << file;
  }
  const LandmarkSet set = ReadLandmarksJson(dir / "out" / "landmarks.json");
  ASSERT_EQ(set.landmarks.size(), 1u);
  EXPECT_EQ(set.landmarks[0].class_name, "pole");
  EXPECT_THAT(ReadFileToString(dir / "out" / "config.yaml"), HasSubstr("method: \"rules\""));
}

TEST(DetectCli, NanPointsAreDroppedWithAWarning) {
  const fs::path dir = test::ScratchDir();
  const auto r = test::RunCli({"detect", "--map", WriteStreetMap(dir, true).string(), "--output",
                               (dir / "out").string(), "--method", "rules"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["landmarks"], 1);
}

TEST(DetectCli, EmptyMapIsAnInputError) {
  const fs::path dir = test::ScratchDir();
  WriteCloud(dir / "empty.pcd", PointCloud{});
  const auto r = test::RunCli({"detect", "--map", (dir / "empty.pcd").string(), "--output",
                               (dir / "out").string(), "--method", "rules"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("empty.pcd: the map has no (valid) points"));
  EXPECT_FALSE(fs::exists(dir / "out" / "landmarks.json"));
}

TEST(DetectCli, MapWithoutClustersGivesEmptyValidOutputs) {
  const fs::path dir = test::ScratchDir();
  PointCloud flat;
  test::AddPlane(flat.points, 0, 10, 0, 10, 0.0, 0.1, 0.0, 1);
  WriteCloud(dir / "flat.pcd", flat);
  const auto r = test::RunCli({"detect", "--map", (dir / "flat.pcd").string(), "--output",
                               (dir / "out").string(), "--method", "rules"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(ReadLandmarksJson(dir / "out" / "landmarks.json").landmarks.empty());
  EXPECT_EQ(ReadFileToString(dir / "out" / "clusters.csv").find('\n') + 1,
            ReadFileToString(dir / "out" / "clusters.csv").size());  // the header only
  EXPECT_TRUE(ReadCloud(dir / "out" / "clusters.pcd").empty());
}

TEST(DetectCli, BadModelAndBadArgumentsAreUsageOrInputErrors) {
  const fs::path dir = test::ScratchDir();
  const fs::path map = WriteStreetMap(dir);
  WriteFileAtomic(dir / "model.yml", "%YAML:1.0\nsomething: else\n");
  auto r = test::RunCli({"detect", "--map", map.string(), "--output", (dir / "out").string(),
                         "--model", (dir / "model.yml").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("model.yml"));
  r = test::RunCli({"detect", "--map", map.string(), "--output", (dir / "out").string(),
                    "--model", (dir / "missing.yml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.yml"));
  r = test::RunCli({"detect", "--map", map.string(), "--output", (dir / "out").string(), "--method", "magic"});
  EXPECT_EQ(r.exit_code, 2);
  r = test::RunCli({"detect", "--map", (dir / "nothere.pcd").string(), "--output", (dir / "out").string(),
                    "--method", "rules"});
  EXPECT_EQ(r.exit_code, 2);
  r = test::RunCli({"detect", "--map", map.string(), "--output", (dir / "out").string(), "--method",
                    "rules", "--set", "don.radius_large=0.1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("radius_large"));
}

TEST(EvalCli, TableJsonAndErrors) {
  const fs::path dir = test::ScratchDir();
  WriteFileAtomic(dir / "gt.json", R"({"landmarks": [{"id": 1, "class": "pole", "centroid": [0, 0, 0]},
      {"id": 2, "class": "tree", "centroid": [5, 0, 0]}]})");
  WriteFileAtomic(dir / "det.json", R"({"landmarks": [{"id": 1, "class": "pole", "centroid": [0.2, 0, 0]},
      {"id": 2, "class": "pole", "centroid": [5, 0.1, 0]}]})");
  auto r = test::RunCli({"eval", "--landmarks", (dir / "det.json").string(), "--ground-truth",
                         (dir / "gt.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("pole"));
  r = test::RunCli({"eval", "--landmarks", (dir / "det.json").string(), "--ground-truth",
                    (dir / "gt.json").string(), "--alias", "tree=pole", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["classes"][0]["class"], "pole");
  EXPECT_EQ(json["classes"][0]["tp"], 2);
  r = test::RunCli({"eval", "--landmarks", (dir / "det.json").string(), "--ground-truth",
                    (dir / "gt.json").string(), "--range", "1", "--center", "5,0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["ground_truth_considered"], 1);
  r = test::RunCli({"eval", "--landmarks", (dir / "missing.json").string(), "--ground-truth",
                    (dir / "gt.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  r = test::RunCli({"eval", "--landmarks", (dir / "det.json").string(), "--ground-truth",
                    (dir / "gt.json").string(), "--center", "5"});
  EXPECT_EQ(r.exit_code, 2);
  // Two scans pooled: the counts add up over the scans.
  WriteFileAtomic(dir / "det2.json", R"({"landmarks": [{"id": 1, "class": "pole", "centroid": [0.1, 0, 0]}]})");
  r = test::RunCli({"eval", "--landmarks", (dir / "det.json").string(), "--ground-truth",
                    (dir / "gt.json").string(), "--landmarks", (dir / "det2.json").string(),
                    "--ground-truth", (dir / "gt.json").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto pooled = nlohmann::json::parse(r.out);
  EXPECT_EQ(pooled["classes"][0]["class"], "pole");
  EXPECT_EQ(pooled["classes"][0]["tp"], 2);
  EXPECT_EQ(pooled["classes"][0]["fp"], 1);
  EXPECT_EQ(pooled["classes"][1]["fn"], 2);
  EXPECT_EQ(pooled["ground_truth_considered"], 4);
  // Unpaired files are a usage error naming the options.
  r = test::RunCli({"eval", "--landmarks", (dir / "det.json").string(), "--landmarks",
                    (dir / "det2.json").string(), "--ground-truth", (dir / "gt.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("once per scan"));
}

// --seen-heights scores a height against what the labelled map saw of the landmark.
TEST(EvalCli, SeenHeightsComeFromTheLabelledMap) {
  const fs::path dir = test::ScratchDir();
  PointCloud map;
  test::AddPlane(map.points, -3, 3, -3, 3, 0.0, 0.1, 0.0, 1);
  map.label.assign(map.size(), 40u);
  test::AddCylinder(map.points, 0, 0, 0.1, 0.0, 3.0, 0.1, 8, 0.0, 2);  // seen to 3 m of its 8
  map.label.resize(map.size(), 80u | 1u << 16);
  WriteCloud(dir / "labelled.pcd", map);
  PointCloud unlabelled = map;
  unlabelled.label.clear();
  WriteCloud(dir / "plain.pcd", unlabelled);
  WriteFileAtomic(dir / "gt.json", R"({"landmarks": [{"id": 1, "class": "pole", "centroid": [0, 0, 4],
      "base": [0, 0, 0], "height": 8.0}]})");
  WriteFileAtomic(dir / "det.json", R"({"landmarks": [{"id": 5, "class": "pole", "centroid": [0.1, 0, 1.5],
      "height": 3.25}]})");
  auto eval = [&](const std::string& map_name, bool seen) {
    std::vector<std::string> args = {"eval", "--landmarks", (dir / "det.json").string(),
                                     "--ground-truth", (dir / "gt.json").string(), "--observed-in",
                                     (dir / map_name).string(), "--json"};
    if (seen) args.push_back("--seen-heights");
    return test::RunCli(args);
  };
  auto r = eval("labelled.pcd", false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["classes"][0]["median_height_error"].get<double>(), 4.75, 1e-3);
  r = eval("labelled.pcd", true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["classes"][0]["median_height_error"].get<double>(), 0.25, 1e-3);
  r = eval("plain.pcd", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("plain.pcd"));
  EXPECT_THAT(r.err, HasSubstr("label"));
  r = test::RunCli({"eval", "--landmarks", (dir / "det.json").string(), "--ground-truth",
                    (dir / "gt.json").string(), "--seen-heights"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--observed-in"));
}

TEST(GroundTruthCli, FromASemanticKittiScan) {
  LANDMARKER_REQUIRE_DATA(scan, "semantickitti_seq07/velodyne/000000.bin");
  const fs::path dir = test::ScratchDir();
  auto r = test::RunCli({"gt-from-labels", "--cloud", scan.string(), "--output",
                         (dir / "gt.json").string(), "--range", "25"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const LandmarkSet gt = ReadLandmarksJson(dir / "gt.json");
  EXPECT_EQ(std::to_string(gt.landmarks.size()) + "\n", r.out);
  int poles = 0, trees = 0;
  for (const auto& l : gt.landmarks) {
    EXPECT_LE(l.centroid.head<2>().norm(), 25.0);
    poles += l.class_name == "pole";
    trees += l.class_name == "tree";
  }
  EXPECT_GE(poles, 4);
  EXPECT_GE(trees, 2);
  // A label file of the wrong length is refused.
  WriteFileAtomic(dir / "short.label", "abcd");
  r = test::RunCli({"gt-from-labels", "--cloud", scan.string(), "--labels",
                    (dir / "short.label").string(), "--output", (dir / "gt2.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("short.label"));
}

}  // namespace
}  // namespace landmarker
