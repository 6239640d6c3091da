#include "landmarker/segmentation/outliers.h"

#include "pcl_reference.h"
#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace landmarker {
namespace {

TEST(Outliers, RemovesIsolatedPoints) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, 0, 3, 0, 3, 0.0, 0.05, 0.0, 1);
  const std::size_t plane = points.size();
  points.emplace_back(1.5f, 1.5f, 2.0f);
  points.emplace_back(-3.0f, 1.0f, 0.5f);
  const OutlierResult result = RemoveOutliers(points, {});
  EXPECT_TRUE(std::is_sorted(result.kept.begin(), result.kept.end()));
  EXPECT_EQ(std::count_if(result.kept.begin(), result.kept.end(), [&](auto i) { return i >= plane; }), 0);
  EXPECT_GT(result.kept.size(), plane * 95 / 100);
}

TEST(Outliers, MatchesPclOnARealScan) {
  LANDMARKER_REQUIRE_DATA(scan, "semantickitti_seq07/velodyne/000000.bin");
  const auto points = test::ReadBinPoints(scan);
  OutlierOptions options;
  const OutlierResult ours = RemoveOutliers(points, options);
  const std::vector<int> pcl = test::PclOutlierInliers(points, options.mean_k, options.std_multiplier);
  std::vector<char> in_ours(points.size(), 0), in_pcl(points.size(), 0);
  for (auto i : ours.kept) in_ours[i] = 1;
  for (int i : pcl) in_pcl[static_cast<std::size_t>(i)] = 1;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < points.size(); ++i) differ += in_ours[i] != in_pcl[i];
  // Only float rounding of distances right at the threshold may differ.
  EXPECT_LE(differ, points.size() / 2000) << differ << " of " << points.size();
}

TEST(Outliers, DuplicatesCountLikePcl) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, 0, 2, 0, 2, 0.0, 0.05, 0.002, 1);
  points.insert(points.end(), 300, Eigen::Vector3f(1.0f, 1.0f, 0.0f));
  points.insert(points.end(), 40, Eigen::Vector3f(0.5f, 1.5f, 0.01f));
  const OutlierResult ours = RemoveOutliers(points, {});
  const std::vector<int> pcl = test::PclOutlierInliers(points, 20, 2.0);
  EXPECT_EQ(std::vector<int>(ours.kept.begin(), ours.kept.end()), pcl);
}

TEST(Outliers, ManyDuplicatesAreCountedNotSearched) {
  // 200k copies of one point (PCL's k-d tree takes minutes on this) plus a plane.
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, 0, 2, 0, 2, 0.0, 0.05, 0.0, 1);
  const std::size_t plane = points.size();
  points.insert(points.end(), 200000, Eigen::Vector3f(1.0f, 1.0f, 0.5f));
  const OutlierResult result = RemoveOutliers(points, {});
  // A copy's 20 nearest others are copies at distance 0; with the mean and sigma dominated by
  // them, every plane point is "far" (PCL's rule gives the same).
  EXPECT_FLOAT_EQ(result.mean_distance[plane + 5], 0.0f);
  EXPECT_GT(result.mean_distance[0], 0.04f);
  EXPECT_EQ(result.kept.size(), 200000u);
  EXPECT_EQ(result.kept.front(), plane);
}

TEST(Outliers, TinyCloudIsKeptWhole) {
  const std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {1, 0, 0}, {9, 9, 9}};
  EXPECT_EQ(RemoveOutliers(points, {}).kept.size(), 3u);
  EXPECT_TRUE(RemoveOutliers({}, {}).kept.empty());
}

}  // namespace
}  // namespace landmarker
