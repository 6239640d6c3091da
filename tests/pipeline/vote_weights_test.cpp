// detect.vote_weights: the forest's votes weighted before its decision.
#include "landmarker/classify/forest.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/pipeline/detect.h"

#include "../segmentation/scenes.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::HasSubstr;

TEST(VoteWeights, MalformedEntriesAreConfigProblemsNamingTheKey) {
  for (const std::string bad : {"pole", "pole=", "=2", "pole=x", "pole=0", "pole=-1", "pole=2x"}) {
    DetectionOptions options;
    options.detect.vote_weights = {bad};
    EXPECT_THAT(options.Check(), Contains(HasSubstr("detect.vote_weights: '" + bad + "'"))) << bad;
  }
  DetectionOptions twice;
  twice.detect.vote_weights = {"pole=2", "pole=3"};
  EXPECT_THAT(twice.Check(), Contains(HasSubstr("class 'pole' is given twice")));
  DetectionOptions good;
  good.detect.vote_weights = {"pole=2", "tree=0.5"};
  EXPECT_TRUE(good.Check().empty());
}

TEST(VoteWeights, AClassTheModelLacksIsAnErrorNamingTheKey) {
  const fs::path model_path = DefaultForestModelPath();
  if (!fs::exists(model_path)) GTEST_SKIP() << "no shipped model at " << model_path;
  const ForestModel model = LoadForestModel(model_path);
  DetectionOptions options;
  options.detect.vote_weights = {"hydrant=2"};
  try {
    PointCloud map;  // a pole on the ground: one forest candidate
    test::AddPlane(map.points, -6, 6, -6, 6, 0.0, 0.08, 0.01, 1);
    test::AddCylinder(map.points, 0, 0, 0.1, 0.05, 4.0, 0.05, 16, 0.003, 2);
    DetectLandmarks(map, options, &model);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("detect.vote_weights: the model has no class 'hydrant'"));
  }
}

// On a real scan whose candidates the forest is unsure of (the PJLab intersection), each
// decision is the class with the largest weighted vote, its score the unweighted vote, and
// weights of 1 change nothing.
TEST(RealData, VoteWeightsDecideByTheWeightedVotes) {
  const fs::path cloud = test::DataPath("pjlab_manual/0.pcd");
  if (!fs::exists(cloud)) GTEST_SKIP() << cloud << " not found";
  const fs::path model_path = DefaultForestModelPath();
  if (!fs::exists(model_path)) GTEST_SKIP() << "no shipped model at " << model_path;
  SetLogLevel(LogLevel::kWarn);
  const ForestModel model = LoadForestModel(model_path);
  const PointCloud map = ReadCloudFile(cloud).cloud;
  const DetectionResult plain = DetectLandmarks(map, DetectionOptions{}, &model);
  DetectionOptions ones;
  ones.detect.vote_weights = {"pole=1"};
  DetectionOptions doubled;
  doubled.detect.vote_weights = {"pole=2"};
  const DetectionResult same = DetectLandmarks(map, ones, &model);
  const DetectionResult weighted = DetectLandmarks(map, doubled, &model);
  ASSERT_EQ(plain.model_classes, (std::vector<std::string>{"none", "pole", "tree"}));
  ASSERT_EQ(weighted.decisions.size(), plain.decisions.size());
  int plain_poles = 0, weighted_poles = 0;
  for (std::size_t c = 0; c < plain.decisions.size(); ++c) {
    const ClusterDecision& p = plain.decisions[c];
    const ClusterDecision& w = weighted.decisions[c];
    EXPECT_EQ(same.decisions[c].class_name, p.class_name);
    EXPECT_EQ(same.decisions[c].score, p.score);
    if (p.per_class.empty()) continue;
    ASSERT_EQ(w.per_class, p.per_class);
    const std::vector<double> v = {p.per_class[0], 2.0 * p.per_class[1], p.per_class[2]};
    const auto best = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
    EXPECT_EQ(w.class_name, plain.model_classes[best]) << "cluster " << p.cluster_id;
    EXPECT_DOUBLE_EQ(w.score, p.per_class[best]);
    plain_poles += p.class_name == "pole";
    weighted_poles += w.class_name == "pole";
  }
  EXPECT_GT(weighted_poles, plain_poles);  // measured: 3 -> 7
}

}  // namespace
}  // namespace landmarker
