// Detection quality on the real SemanticKITTI seq 07 scans: ground truth from the labels within
// 25 m of the sensor (only what the scan observed), and PRBonn's pole ground truth for scan 0.
#include "../segmentation/scenes.h"
#include "landmarker/classify/forest.h"
#include "landmarker/core/log.h"
#include "landmarker/pipeline/detect.h"
#include "landmarker/pipeline/evaluation.h"
#include "landmarker/pipeline/ground_truth.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace landmarker {
namespace {

struct Scan {
  PointCloud cloud;
  LandmarkSet truth;
};

Scan LoadScan(int index) {
  const auto name = std::to_string(1000000 + index).substr(1);
  Scan scan;
  scan.cloud.points = test::ReadBinPoints(test::DataPath("semantickitti_seq07/velodyne/" + name + ".bin"));
  scan.cloud.label = test::ReadLabelWords(test::DataPath("semantickitti_seq07/labels/" + name + ".label"));
  LabelGroundTruthOptions options;
  options.range = 25.0;
  scan.truth = GroundTruthFromLabels(scan.cloud, options);
  return scan;
}

TEST(RealData, RuleDetectorOnSemanticKittiScans) {
  LANDMARKER_REQUIRE_DATA(labels, "semantickitti_seq07/labels/000003.label");
  SetLogLevel(LogLevel::kWarn);
  DetectionOptions options;
  options.detect.method = "rules";
  EvaluationOptions eval;
  eval.range = 25.0;
  eval.classes = {"pole"};
  int tp = 0, fp = 0, fn = 0;
  for (int i = 0; i < 4; ++i) {
    const Scan scan = LoadScan(i);
    const EvaluationReport r = EvaluateLandmarks(DetectLandmarks(scan.cloud, options, nullptr).landmarks,
                                                 scan.truth, eval);
    tp += r.classes[0].true_positives;
    fp += r.classes[0].false_positives;
    fn += r.classes[0].false_negatives;
  }
  const double precision = tp / std::max(1.0, static_cast<double>(tp + fp));
  const double recall = tp / std::max(1.0, static_cast<double>(tp + fn));
  const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
  std::printf("rules, seq07 scans 0-3, label ground truth within 25 m: pole TP %d FP %d FN %d  "
              "P %.2f R %.2f F1 %.2f\n", tp, fp, fn, precision, recall, f1);
  EXPECT_GE(precision, 0.7);
  EXPECT_GE(recall, 0.5);
}

TEST(RealData, RuleDetectorAgainstPrbonnPoles) {
  LANDMARKER_REQUIRE_DATA(prbonn, "semantickitti_seq07/poles_gt_prbonn.json");
  SetLogLevel(LogLevel::kWarn);
  const Scan scan = LoadScan(0);
  DetectionOptions options;
  options.detect.method = "rules";
  EvaluationOptions eval;
  eval.range = 25.0;
  eval.classes = {"pole"};
  eval.aliases = {{"tree", "pole"}};  // PRBonn's poles are pole-like landmarks, trunks included
  const EvaluationReport r = EvaluateLandmarks(DetectLandmarks(scan.cloud, options, nullptr).landmarks,
                                               ReadLandmarksJson(prbonn), eval);
  const ClassEvaluation& e = r.classes[0];
  std::printf("rules, seq07 scan 0 vs PRBonn poles within 25 m: TP %d FP %d FN %d  P %.2f R %.2f "
              "F1 %.2f\n", e.true_positives, e.false_positives, e.false_negatives, e.precision,
              e.recall, e.f1);
  EXPECT_EQ(e.true_positives + e.false_negatives, 11);
  // 3 of the 11 are on nothing the scan saw; the naive pipeline found 0 (1-2 when relaxed).
  EXPECT_GE(e.true_positives, 3);
  EXPECT_GE(e.precision, 0.6);
}

TEST(RealData, ForestOnSemanticKittiScans) {
  LANDMARKER_REQUIRE_DATA(labels, "semantickitti_seq07/labels/000003.label");
  const std::filesystem::path model_path = DefaultForestModelPath();
  if (!std::filesystem::exists(model_path)) GTEST_SKIP() << "no shipped model at " << model_path;
  SetLogLevel(LogLevel::kWarn);
  const ForestModel model = LoadForestModel(model_path);
  DetectionOptions options;
  EvaluationOptions eval;
  eval.range = 25.0;
  eval.classes = {"pole", "tree"};
  std::vector<int> tp(2, 0), fp(2, 0), fn(2, 0);
  for (int i = 0; i < 4; ++i) {
    const Scan scan = LoadScan(i);
    const EvaluationReport r = EvaluateLandmarks(DetectLandmarks(scan.cloud, options, &model).landmarks,
                                                 scan.truth, eval);
    for (std::size_t c = 0; c < 2; ++c) {
      tp[c] += r.classes[c].true_positives;
      fp[c] += r.classes[c].false_positives;
      fn[c] += r.classes[c].false_negatives;
    }
  }
  for (std::size_t c = 0; c < 2; ++c) {
    const double p = tp[c] / std::max(1.0, static_cast<double>(tp[c] + fp[c]));
    const double r = tp[c] / std::max(1.0, static_cast<double>(tp[c] + fn[c]));
    const double f1 = p + r > 0 ? 2 * p * r / (p + r) : 0.0;
    std::printf("forest (%s), seq07 scans 0-3 within 25 m: %s TP %d FP %d FN %d  P %.2f R %.2f F1 "
                "%.2f\n", model_path.filename().c_str(), eval.classes[c].c_str(), tp[c], fp[c],
                fn[c], p, r, f1);
    // A sanity floor; the targets (pole 0.80, tree 0.75) are reported, not enforced,
    // because the shipped model may have been trained on these very scans.
    EXPECT_GT(f1, 0.3) << eval.classes[c];
  }
}

}  // namespace
}  // namespace landmarker
