// The hand-labelled real scans of datasets/real_labels (KITTI object and raw scans, the PJLab
// intersection, the nuScenes sweep): none of them is training data, so they are the fair real-data check of the
// shipped model. The labels sit on the front end's candidates; if the front end changes, this
// test says which labels no longer have one.
#include "landmarker/classify/forest.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/pipeline/detect.h"
#include "landmarker/pipeline/evaluation.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

struct LabelledScan {
  std::string name;
  fs::path truth_path;
  fs::path cloud_path;
};

// The labelled scans whose cloud is in the data folder.
std::vector<LabelledScan> AvailableScans() {
  std::vector<LabelledScan> scans;
  const fs::path dir = test::SourceDir() / "datasets" / "real_labels";
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const nlohmann::json root = nlohmann::json::parse(in);
    const fs::path cloud = test::DataPath(root.at("cloud").get<std::string>());
    if (fs::exists(cloud)) scans.push_back({entry.path().stem().string(), entry.path(), cloud});
  }
  std::sort(scans.begin(), scans.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return scans;
}

TEST(RealData, HandLabelledScansScoreTheShippedForest) {
  const std::vector<LabelledScan> scans = AvailableScans();
  if (scans.empty()) GTEST_SKIP() << "none of the labelled scans' clouds is under " << test::DataDir();
  const fs::path model_path = DefaultForestModelPath();
  if (!fs::exists(model_path)) GTEST_SKIP() << "no shipped model at " << model_path;
  SetLogLevel(LogLevel::kWarn);
  const ForestModel model = LoadForestModel(model_path);
  const DetectionOptions options;
  std::vector<EvaluationPair> pairs;
  int labels = 0;
  for (const LabelledScan& scan : scans) {
    const LandmarkSet truth = ReadLandmarksJson(scan.truth_path);
    const DetectionResult result = DetectLandmarks(ReadCloudFile(scan.cloud_path).cloud, options, &model);
    // Every label (pole, tree or ignore) names a candidate of today's front end.
    for (const Landmark& l : truth.landmarks) {
      bool found = false;
      for (const ClusterDecision& d : result.decisions) {
        const ClusterGeometry& g =
            result.segmentation.clusters[static_cast<std::size_t>(d.cluster_id - 1)].geometry;
        found = found || (d.candidate && (g.centroid.head<2>() - l.centroid.head<2>()).norm() < 0.3);
      }
      EXPECT_TRUE(found) << scan.name << " label " << l.id << " (" << l.class_name
                         << ") has no candidate within 0.3 m: relabel the scan";
      ++labels;
    }
    pairs.push_back({result.landmarks, truth});
  }
  EvaluationOptions eval;
  eval.classes = {"pole", "tree"};
  const EvaluationReport report = EvaluateLandmarks(pairs, eval);
  std::printf("shipped forest on %zu hand-labelled real scans (%d labels):\n%s", scans.size(), labels,
              FormatEvaluationTable(report).c_str());
  if (scans.size() < 10) return;  // the floors below are for the full set
  // Measured 0.55 / 0.78 (README); floors well below, to catch a broken model or front end.
  EXPECT_GE(report.classes[0].f1, 0.35) << "pole";
  EXPECT_GE(report.classes[1].f1, 0.5) << "tree";
}

}  // namespace
}  // namespace landmarker
