// Known-answer test of the whole detection path on a simulated drive the shipped model was not
// trained on (seed 1; the model uses seeds 2-5): simulate -> build-map -> detect (forest and
// rules) -> eval against the simulator's ground truth, scoring only landmarks the map observed.
// The thresholds sit a little below the figures measured on this drive, so a regression in the
// front end, the features or the model fails here. A short drive keeps it fast.
#include "landmarker/classify/forest.h"
#include "landmarker/core/atomic_file.h"
#include "sim_cache.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstdio>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

// Measured on this drive minus a margin (shipped model of tools/train_default_model.sh):
// forest pole F1 0.67 (6 of 12, no FP), tree F1 0.55 (3 of 7); rules pole recall 0.25 at
// precision 1.0. The first 30 frames pass poles whose feet parked cars hide, which the
// rules reject; the full 100-frame drive scores higher (README, detection figures).
constexpr double kForestPoleF1 = 0.6;
constexpr double kForestTreeF1 = 0.45;
constexpr double kRulesPoleRecall = 0.2;
constexpr double kRulesPolePrecision = 0.8;

nlohmann::json ClassFigures(const nlohmann::json& eval, const std::string& name) {
  for (const auto& c : eval["classes"]) {
    if (c["class"] == name) return c;
  }
  return {};
}

/// detect with `method` on `map`, then eval (--json) against the observed ground truth.
nlohmann::json DetectAndEvaluate(const fs::path& dir, const fs::path& map,
                                 const fs::path& truth, const std::string& method) {
  const fs::path out = dir / method;
  const auto detect = test::RunCli({"detect", "--map", map.string(), "--output", out.string(),
                                    "--method", method, "--quiet", "--progress", "none"});
  EXPECT_EQ(detect.exit_code, 0) << detect.err;
  const auto eval = test::RunCli({"eval", "--landmarks", (out / "landmarks.json").string(),
                                  "--ground-truth", truth.string(), "--observed-in", map.string(),
                                  "--json"});
  EXPECT_EQ(eval.exit_code, 0) << eval.err;
  return nlohmann::json::parse(eval.out);
}

// One test (not one per method): the drive and its map are made once.
TEST(SimulatedDrive, ForestFindsPolesAndTreesRulesFindPoles) {
  if (!fs::exists(DefaultForestModelPath())) GTEST_SKIP() << "no shipped model";
  const test::SimDrive sim = test::CachedSimDrive(
      30, {"--seed", "1", "--set", "sim.cameras.enabled=false", "--set",
           "sim.lidar.azimuth_steps=2083"});
  ASSERT_FALSE(sim.drive.empty());
  const fs::path dir = test::ScratchDir();
  const fs::path map = dir / "map.pcd";
  const auto built = test::RunCli({"build-map", "--input", sim.drive.string(), "--output",
                                   map.string(), "--quiet", "--progress", "none"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const fs::path truth = sim.ground_truth / "landmarks.json";

  const auto forest = DetectAndEvaluate(dir, map, truth, "forest");
  const auto pole = ClassFigures(forest, "pole"), tree = ClassFigures(forest, "tree");
  std::printf("forest, sim seed 1, 30 frames: pole %s\n  tree %s\n", pole.dump().c_str(),
              tree.dump().c_str());
  ASSERT_FALSE(pole.is_null());
  ASSERT_FALSE(tree.is_null());
  EXPECT_GE(pole["tp"].get<int>() + pole["fn"].get<int>(), 5);  // the drive passes enough poles
  EXPECT_GE(pole["f1"].get<double>(), kForestPoleF1);
  EXPECT_GE(tree["f1"].get<double>(), kForestTreeF1);
  EXPECT_LE(pole["median_xy_error"].get<double>(), 0.10);

  const auto rules = ClassFigures(DetectAndEvaluate(dir, map, truth, "rules"), "pole");
  std::printf("rules, sim seed 1, 30 frames: pole %s\n", rules.dump().c_str());
  ASSERT_FALSE(rules.is_null());
  EXPECT_GE(rules["recall"].get<double>(), kRulesPoleRecall);
  EXPECT_GE(rules["precision"].get<double>(), kRulesPolePrecision);
}

// Labelling drive seed 3 (40 frames) has a sign post (ground truth 18, 2.98 m) 1.7 m from a
// tree (19). Its shaft is cut at 1.2-1.5 m; above the cut, the shaft and the plate touch the
// tree's low branch. Before shaft continuation the tree's cluster took them, and the post was a
// 1.76 m pole whose masks missed its plate (and the tree a 0.53 "tree" with the plate).
TEST(SimulatedDrive, SignPostBesideATreeKeepsItsUpperShaftAndPlate) {
  const test::SimDrive sim =
      test::CachedSimDrive(40, {"--seed", "3", "--set", "sim.cameras.enabled=false"});
  ASSERT_FALSE(sim.drive.empty());
  const auto truth = nlohmann::json::parse(ReadFileToString(sim.ground_truth / "landmarks.json"));
  nlohmann::json post, tree;
  for (const auto& l : truth["landmarks"]) {
    if (l["id"] == 18) post = l;
    if (l["id"] == 19) tree = l;
  }
  ASSERT_FALSE(post.is_null());
  ASSERT_EQ(post["subtype"], "sign_post");
  ASSERT_EQ(tree["class"], "tree");
  const auto xy = [](const nlohmann::json& l) {
    return Eigen::Vector2d(l["base"][0].get<double>(), l["base"][1].get<double>());
  };
  ASSERT_LT((xy(post) - xy(tree)).norm(), 2.0);  // the scene is still the one described

  const fs::path dir = test::ScratchDir();
  const fs::path map = dir / "map.pcd";
  const auto built = test::RunCli({"build-map", "--input", sim.drive.string(), "--output",
                                   map.string(), "--quiet", "--progress", "none"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  // The rules see the same clusters as the forest and need no model.
  const auto detect = test::RunCli({"detect", "--map", map.string(), "--output",
                                    (dir / "detect").string(), "--method", "rules", "--quiet",
                                    "--progress", "none"});
  ASSERT_EQ(detect.exit_code, 0) << detect.err;
  const auto found =
      nlohmann::json::parse(ReadFileToString(dir / "detect" / "candidates.json"));
  double height = 0.0;
  for (const auto& l : found["landmarks"]) {
    if ((xy(l) - xy(post)).norm() < 0.3) height = std::max(height, l["height"].get<double>());
  }
  EXPECT_GT(height, 2.6) << "the post's cluster lacks its upper shaft";
  EXPECT_LT(height, post["height"].get<double>() + 0.2);
}

}  // namespace
}  // namespace landmarker
