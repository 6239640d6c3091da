#include "landmarker/segmentation/clustering.h"

#include "pcl_reference.h"
#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <set>

namespace landmarker {
namespace {

using Partition = std::set<std::vector<std::uint32_t>>;

Partition Normalise(const std::vector<std::vector<int>>& clusters) {
  Partition out;
  for (const auto& c : clusters) {
    std::vector<std::uint32_t> sorted(c.begin(), c.end());
    std::sort(sorted.begin(), sorted.end());
    out.insert(sorted);
  }
  return out;
}

TEST(Clustering, SeparatesBlobsAndAppliesSizeLimits) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, 0, 1, 0, 1, 0.0, 0.05, 0.0, 1);
  const std::size_t first = points.size();
  test::AddPlane(points, 3, 4, 0, 1, 0.0, 0.05, 0.0, 2);  // 2 m away
  const std::size_t second = points.size() - first;
  test::AddPlane(points, 0, 0.2, 3, 3.2, 0.0, 0.05, 0.0, 3);  // a small one
  ASSERT_LT(points.size() - first - second, 30u);
  ClusteringOptions options;
  options.tolerance = 0.1;
  options.min_points = 30;
  const auto clusters = EuclideanClusters(points, options);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].size(), first);
  EXPECT_EQ(clusters[1].size(), second);
  EXPECT_EQ(clusters[0].front(), 0u);
  EXPECT_EQ(clusters[1].front(), first);
  options.max_points = static_cast<int>(std::min(first, second)) - 1;
  EXPECT_TRUE(EuclideanClusters(points, options).empty());
}

TEST(Clustering, UsesOnlyTheSubset) {
  std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {0.1f, 0, 0}, {0.2f, 0, 0}, {0.3f, 0, 0}};
  ClusteringOptions options;
  options.tolerance = 0.15;
  options.min_points = 1;
  const auto clusters = EuclideanClusters(points, {0, 1, 3}, options);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0], (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(clusters[1], (std::vector<std::uint32_t>{3}));
}

TEST(Clustering, MatchesPclOnARealScan) {
  LANDMARKER_REQUIRE_DATA(scan, "semantickitti_seq07/velodyne/000000.bin");
  auto points = test::ReadBinPoints(scan);
  // Above the ground only, so that clusters are objects rather than one road.
  std::erase_if(points, [](const auto& p) { return p.z() < -1.2f; });
  ClusteringOptions options;
  options.tolerance = 0.3;
  options.min_points = 20;
  options.max_points = 1000000;
  const auto ours = EuclideanClusters(points, options);
  const auto pcl = test::PclClusters(points, options.tolerance, options.min_points, options.max_points);
  Partition a;
  for (const auto& c : ours) a.insert(c);
  const Partition b = Normalise(pcl);
  EXPECT_GT(a.size(), 20u);
  // PCL's radius search excludes points at exactly the tolerance; float rounding can split or
  // join a handful of borderline pairs.
  std::size_t same = 0;
  for (const auto& c : a) same += b.count(c);
  EXPECT_GE(static_cast<double>(same), 0.97 * static_cast<double>(std::max(a.size(), b.size())));
}

TEST(Clustering, ResultDoesNotDependOnThreadCount) {
  std::vector<Eigen::Vector3f> points;
  for (int k = 0; k < 30; ++k) test::AddCylinder(points, k * 0.7, (k % 3) * 0.4, 0.1, 0, 2, 0.1, 8, 0.02, k);
  ClusteringOptions options;
  options.tolerance = 0.25;
  options.min_points = 1;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = EuclideanClusters(points, options);
  omp_set_num_threads(std::max(2, threads));
  const auto many = EuclideanClusters(points, options);
  omp_set_num_threads(threads);
  EXPECT_EQ(one, many);
}

}  // namespace
}  // namespace landmarker
