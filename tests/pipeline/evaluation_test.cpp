#include "landmarker/pipeline/evaluation.h"

#include "landmarker/core/error.h"
#include "landmarker/pipeline/observed.h"

#include "../segmentation/scenes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace landmarker {
namespace {

Landmark At(int id, const std::string& cls, double x, double y, double height = 0.0) {
  Landmark l;
  l.id = id;
  l.class_name = cls;
  l.centroid = {x, y, 1.0};
  l.height = height;
  return l;
}

LandmarkSet Set(std::vector<Landmark> landmarks) {
  LandmarkSet set;
  set.landmarks = std::move(landmarks);
  return set;
}

TEST(Evaluation, CountsAndRatesPerClass) {
  const LandmarkSet truth = Set({At(1, "pole", 0, 0, 5.0), At(2, "pole", 10, 0, 4.0),
                                 At(3, "pole", 20, 0), At(4, "tree", 0, 10)});
  const LandmarkSet dets = Set({At(1, "pole", 0.3, 0, 5.5), At(2, "pole", 10, 0.8, 4.1),
                                At(3, "pole", 30, 0), At(4, "tree", 0, 12)});
  const EvaluationReport r = EvaluateLandmarks(dets, truth, {});
  ASSERT_EQ(r.classes.size(), 2u);
  const ClassEvaluation& pole = r.classes[0];
  EXPECT_EQ(pole.class_name, "pole");
  EXPECT_EQ(pole.true_positives, 2);
  EXPECT_EQ(pole.false_positives, 1);
  EXPECT_EQ(pole.false_negatives, 1);
  EXPECT_DOUBLE_EQ(pole.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(pole.recall, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(pole.f1, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(pole.median_xy_error, 0.55);   // of 0.3 and 0.8
  EXPECT_DOUBLE_EQ(pole.median_height_error, 0.3);  // of 0.5 and 0.1
  const ClassEvaluation& tree = r.classes[1];
  EXPECT_EQ(tree.true_positives, 0);  // 2 m away: beyond max_distance
  EXPECT_EQ(tree.false_positives, 1);
  EXPECT_EQ(tree.false_negatives, 1);
  EXPECT_TRUE(std::isnan(tree.median_xy_error));
  EXPECT_EQ(r.overall.true_positives, 2);
  EXPECT_EQ(r.overall.false_positives, 2);
}

TEST(Evaluation, IgnoreGroundTruthIsDontCare) {
  const LandmarkSet truth = Set({At(1, "pole", 0, 0), At(2, kIgnoreClass, 10, 0),
                                 At(3, kIgnoreClass, 20, 0), At(4, "tree", 30, 0)});
  // A pole on the pole, a pole and a tree on the first don't-care entry, a pole 1.5 m off the
  // second one (an FP), a tree on the tree.
  const LandmarkSet dets = Set({At(1, "pole", 0.2, 0), At(2, "pole", 10.3, 0), At(3, "tree", 9.5, 0),
                                At(4, "pole", 21.5, 0), At(5, "tree", 30, 0.4)});
  const EvaluationReport r = EvaluateLandmarks(dets, truth, {});
  ASSERT_EQ(r.classes.size(), 2u);  // "ignore" is not a class of its own
  EXPECT_EQ(r.classes[0].class_name, "pole");
  EXPECT_EQ(r.classes[0].true_positives, 1);
  EXPECT_EQ(r.classes[0].false_positives, 1);
  EXPECT_EQ(r.classes[0].false_negatives, 0);
  EXPECT_EQ(r.classes[1].true_positives, 1);
  EXPECT_EQ(r.classes[1].false_positives, 0);
  EXPECT_EQ(r.classes[1].false_negatives, 0);
  EXPECT_EQ(r.detections_ignored, 2);
  EXPECT_EQ(r.ground_truth_considered, 2);
  // A detection matched to real truth stays a match even on a don't-care entry.
  const LandmarkSet near = Set({At(1, "pole", 0, 0), At(2, kIgnoreClass, 0.5, 0)});
  const EvaluationReport n = EvaluateLandmarks(Set({At(1, "pole", 0.4, 0)}), near, {});
  EXPECT_EQ(n.classes[0].true_positives, 1);
  EXPECT_EQ(n.detections_ignored, 0);
  EXPECT_NE(EvaluationToJson(r, {}).find("\"detections_ignored\": 2"), std::string::npos);
}

TEST(Evaluation, PooledScansAreMatchedEachOnItsOwn) {
  // Two scans in their own sensor frames: the second scan's detection sits where the first
  // scan's pole is, but it belongs to another scan and must not match it.
  std::vector<EvaluationPair> pairs;
  pairs.push_back({Set({At(1, "pole", 0.1, 0, 3.0)}), Set({At(1, "pole", 0, 0, 3.5), At(2, "tree", 5, 0)})});
  pairs.push_back({Set({At(1, "pole", 0.2, 0, 2.0), At(2, "tree", 5, 0)}),
                   Set({At(1, "pole", 0, 0, 2.2), At(2, kIgnoreClass, 9, 9)})});
  pairs.push_back({Set({At(7, "tree", 5, 0)}), Set({})});
  const EvaluationReport r = EvaluateLandmarks(pairs, {});
  ASSERT_EQ(r.classes.size(), 2u);
  EXPECT_EQ(r.classes[0].true_positives, 2);  // one pole per scan
  EXPECT_EQ(r.classes[0].false_positives, 0);
  EXPECT_DOUBLE_EQ(r.classes[0].median_xy_error, 0.15);
  EXPECT_DOUBLE_EQ(r.classes[0].median_height_error, 0.35);  // of 0.5 and 0.2
  EXPECT_EQ(r.classes[1].true_positives, 0);   // the trees at (5, 0) are in different scans
  EXPECT_EQ(r.classes[1].false_positives, 2);
  EXPECT_EQ(r.classes[1].false_negatives, 1);
  EXPECT_EQ(r.ground_truth_considered, 3);
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_EQ(r.matches[0].pair, 0);
  EXPECT_EQ(r.matches[1].pair, 1);
  // One pair gives what the two-set call gives.
  const EvaluationReport one = EvaluateLandmarks({pairs[0]}, {});
  const EvaluationReport same = EvaluateLandmarks(pairs[0].detections, pairs[0].ground_truth, {});
  EXPECT_EQ(EvaluationToJson(one, {}), EvaluationToJson(same, {}));
}

TEST(Evaluation, MatchingIsOneToOneClosestFirst) {
  // Two detections near one pole: only one can claim it; the closer one wins.
  const LandmarkSet truth = Set({At(1, "pole", 0, 0), At(2, "pole", 1.2, 0)});
  const LandmarkSet dets = Set({At(7, "pole", 0.6, 0), At(8, "pole", 0.1, 0)});
  const EvaluationReport r = EvaluateLandmarks(dets, truth, {});
  EXPECT_EQ(r.classes[0].true_positives, 2);  // 8 -> 1 (0.1 m), then 7 -> 2 (0.6 m)
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_EQ(r.matches[0].detection_id, 8);
  EXPECT_EQ(r.matches[0].ground_truth_id, 1);
  EXPECT_EQ(r.matches[1].detection_id, 7);
  EXPECT_EQ(r.matches[1].ground_truth_id, 2);
  const EvaluationReport one = EvaluateLandmarks(Set({At(1, "pole", 0.5, 0), At(2, "pole", -0.5, 0)}),
                                                 Set({At(1, "pole", 0, 0)}), {});
  EXPECT_EQ(one.classes[0].true_positives, 1);
  EXPECT_EQ(one.classes[0].false_positives, 1);
}

TEST(Evaluation, RangeClassesAndAliases) {
  const LandmarkSet truth = Set({At(1, "pole", 1, 0), At(2, "pole", 40, 0), At(3, "pole", 5, 5)});
  const LandmarkSet dets = Set({At(1, "pole", 1, 0), At(2, "pole", 40, 0), At(3, "tree", 5, 5.2),
                                At(4, "car", 3, 3)});
  EvaluationOptions options;
  options.range = 25.0;
  options.classes = {"pole"};
  EvaluationReport r = EvaluateLandmarks(dets, truth, options);
  ASSERT_EQ(r.classes.size(), 1u);
  EXPECT_EQ(r.classes[0].true_positives, 1);
  EXPECT_EQ(r.classes[0].false_negatives, 1);  // the tree is not a pole
  EXPECT_EQ(r.ground_truth_considered, 2);
  options.aliases = {{"tree", "pole"}};
  r = EvaluateLandmarks(dets, truth, options);
  EXPECT_EQ(r.classes[0].true_positives, 2);
  EXPECT_EQ(r.classes[0].false_negatives, 0);
  options.center = {40, 0};
  options.range = 1.0;
  r = EvaluateLandmarks(dets, truth, options);
  EXPECT_EQ(r.classes[0].true_positives, 1);
  EXPECT_EQ(r.detections_considered, 1);
}

TEST(Evaluation, EmptySetsGiveZerosNotNans) {
  const EvaluationReport r = EvaluateLandmarks(Set({}), Set({At(1, "pole", 0, 0)}), {});
  ASSERT_EQ(r.classes.size(), 1u);
  EXPECT_EQ(r.classes[0].false_negatives, 1);
  EXPECT_EQ(r.classes[0].precision, 0.0);
  EXPECT_EQ(r.classes[0].f1, 0.0);
  EXPECT_TRUE(EvaluateLandmarks(Set({}), Set({}), {}).classes.empty());
}

TEST(Evaluation, TableAndJson) {
  const LandmarkSet truth = Set({At(1, "pole", 0, 0)});
  const LandmarkSet dets = Set({At(1, "pole", 0.2, 0)});
  EvaluationOptions options;
  const EvaluationReport r = EvaluateLandmarks(dets, truth, options);
  EXPECT_THAT(FormatEvaluationTable(r), ::testing::HasSubstr("pole"));
  const auto json = nlohmann::json::parse(EvaluationToJson(r, options));
  EXPECT_EQ(json["classes"][0]["tp"], 1);
  EXPECT_DOUBLE_EQ(json["classes"][0]["f1"].get<double>(), 1.0);
  EXPECT_TRUE(json["classes"][0]["median_height_error"].is_null());
  EXPECT_EQ(json["matches"][0]["ground_truth_id"], 1);
}

TEST(ObservedLandmarks, OnlyLandmarksWithPointsAboveTheGroundCount) {
  PointCloud map;
  test::AddPlane(map.points, -10, 10, -10, 10, 0.0, 0.05, 0.0, 1);  // ground everywhere
  test::AddCylinder(map.points, 2, 3, 0.1, 0.0, 3.0, 0.1, 8, 0.0, 2);  // one pole
  map.origin = {50.0, 0.0, 0.0};
  LandmarkSet truth;
  truth.landmarks = {At(7, "pole", 52, 3), At(8, "pole", 45, -5)};  // map frame
  const LandmarkSet observed = ObservedLandmarks(truth, map);
  ASSERT_EQ(observed.landmarks.size(), 1u);
  EXPECT_EQ(observed.landmarks[0].id, 7);  // the other stands on bare ground: not observed
  ObservedOptions strict;
  strict.min_points = 10000;
  EXPECT_TRUE(ObservedLandmarks(truth, map, strict).landmarks.empty());
  EXPECT_TRUE(ObservedLandmarks(truth, PointCloud{}).landmarks.empty());
}

// The map saw a tall pole only up to 3 m (its top was above the LiDAR's view) and a short one
// whole; seen heights score a detection against those parts, never above the true height.
TEST(ObservedLandmarks, SeenHeightsAreWhatTheLabelledMapSawOfEachLandmark) {
  PointCloud map;
  test::AddPlane(map.points, -10, 10, -10, 10, 0.2, 0.05, 0.0, 1);
  map.label.assign(map.size(), 40u);  // road, no landmark
  auto add_pole = [&](double x, double y, double z1, std::uint32_t id) {
    const std::size_t before = map.size();
    test::AddCylinder(map.points, x, y, 0.1, 0.2, z1, 0.1, 8, 0.0, 2);
    map.label.resize(map.size(), 80u | id << 16);
    return map.size() - before;
  };
  add_pole(2, 3, 3.2, 7);    // 8 m tall, seen to 3 m above its base
  add_pole(-4, 1, 2.7, 8);   // 2 m tall, but labelled points reach 2.5 m (a sign on top)
  add_pole(6, -2, 4.2, 0);   // no id: keeps its height
  LandmarkSet truth;
  truth.map_offset = {0.0, 0.0, 0.0};
  truth.landmarks = {At(7, "pole", 2, 3, 8.0), At(8, "pole", -4, 1, 2.0), At(9, "pole", 6, -2, 5.0)};
  for (Landmark& l : truth.landmarks) l.base = {l.centroid.x(), l.centroid.y(), 0.2};

  const LandmarkSet plain = ObservedLandmarks(truth, map);
  ASSERT_EQ(plain.landmarks.size(), 3u);
  EXPECT_DOUBLE_EQ(plain.landmarks[0].height, 8.0);  // off by default

  ObservedOptions seen;
  seen.seen_heights = true;
  const LandmarkSet cut = ObservedLandmarks(truth, map, seen);
  ASSERT_EQ(cut.landmarks.size(), 3u);
  EXPECT_NEAR(cut.landmarks[0].height, 3.0, 1e-4);
  EXPECT_DOUBLE_EQ(cut.landmarks[1].height, 2.0);  // never above the true height
  EXPECT_DOUBLE_EQ(cut.landmarks[2].height, 5.0);

  // The map's origin applies: the same map 100 m up, the ground truth with it.
  PointCloud lifted = map;
  lifted.origin = {0.0, 0.0, 100.0};
  LandmarkSet lifted_truth = truth;
  lifted_truth.map_offset = {0.0, 0.0, 100.0};
  EXPECT_NEAR(ObservedLandmarks(lifted_truth, lifted, seen).landmarks[0].height, 3.0, 1e-4);

  PointCloud unlabelled = map;
  unlabelled.label.clear();
  EXPECT_THROW(ObservedLandmarks(truth, unlabelled, seen), Error);
}

}  // namespace
}  // namespace landmarker
