#include "landmarker/mapping/voxel_grid.h"
#include "landmarker/core/error.h"

#include <gtest/gtest.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <array>
#include <cmath>
#include <map>
#include <random>

namespace landmarker {
namespace {

using Key = std::array<std::int64_t, 3>;

struct Reference {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
};

// Brute force: floor(world / size) per axis in double, sums in a std::map.
std::map<Key, Reference> BruteForce(const PointCloud& cloud, double size) {
  std::map<Key, Reference> voxels;
  for (const auto& p : cloud.points) {
    const Eigen::Vector3d w = cloud.origin + p.cast<double>();
    const Key k{static_cast<std::int64_t>(std::floor(w.x() / size)),
                static_cast<std::int64_t>(std::floor(w.y() / size)),
                static_cast<std::int64_t>(std::floor(w.z() / size))};
    voxels[k].sum += w;
    ++voxels[k].count;
  }
  return voxels;
}

Key KeyOf(const Eigen::Vector3d& w, double size) {
  return {static_cast<std::int64_t>(std::floor(w.x() / size)),
          static_cast<std::int64_t>(std::floor(w.y() / size)),
          static_cast<std::int64_t>(std::floor(w.z() / size))};
}

PointCloud RandomCloud(std::size_t n, double extent, std::uint64_t seed,
                       Eigen::Vector3d origin = Eigen::Vector3d::Zero()) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(static_cast<float>(-extent), static_cast<float>(extent));
  PointCloud cloud;
  cloud.origin = origin;
  for (std::size_t i = 0; i < n; ++i) cloud.points.emplace_back(u(rng), u(rng), u(rng));
  return cloud;
}

void ExpectMatchesBruteForce(const PointCloud& cloud, double size, double tolerance) {
  const auto reference = BruteForce(cloud, size);
  const PointCloud out = VoxelDownsample(cloud, size);
  ASSERT_EQ(out.size(), reference.size());
  std::map<Key, Eigen::Vector3d> got;
  for (const auto& p : out.points) {
    const Eigen::Vector3d w = out.origin + p.cast<double>();
    EXPECT_TRUE(got.emplace(KeyOf(w, size), w).second) << "two centroids in one voxel";
  }
  for (const auto& [key, ref] : reference) {
    const auto it = got.find(key);
    ASSERT_NE(it, got.end());
    EXPECT_LT((it->second - ref.sum / ref.count).norm(), tolerance);
  }
}

TEST(VoxelGrid, MatchesBruteForce) {
  ExpectMatchesBruteForce(RandomCloud(20000, 20.0, 1), 0.37, 1e-5);
  ExpectMatchesBruteForce(RandomCloud(20000, 2.0, 2), 0.05, 1e-6);  // many points per voxel
}

TEST(VoxelGrid, MatchesPclVoxelGrid) {
  const PointCloud cloud = RandomCloud(30000, 10.0, 3);
  pcl::PointCloud<pcl::PointXYZ>::Ptr in(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : cloud.points) in->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::VoxelGrid<pcl::PointXYZ> filter;
  filter.setInputCloud(in);
  filter.setLeafSize(0.25f, 0.25f, 0.25f);
  pcl::PointCloud<pcl::PointXYZ> expected;
  filter.filter(expected);
  const PointCloud out = VoxelDownsample(cloud, 0.25);
  ASSERT_EQ(out.size(), expected.size());
  std::map<Key, Eigen::Vector3d> got;
  for (const auto& p : out.points) got[KeyOf(p.cast<double>(), 0.25)] = p.cast<double>();
  for (const auto& p : expected.points) {
    const Eigen::Vector3d e = p.getVector3fMap().cast<double>();
    const auto it = got.find(KeyOf(e, 0.25));
    ASSERT_NE(it, got.end());
    EXPECT_LT((it->second - e).norm(), 1e-4);
  }
}

TEST(VoxelGrid, HugeCoordinatesKeepCentimetres) {
  // UTM-like world coordinates (PCL's int32 indices overflow here at 5 cm voxels).
  const Eigen::Vector3d utm(4.5e6, 5.5e6, 310.0);
  const PointCloud cloud = RandomCloud(20000, 500.0, 4, utm);
  ExpectMatchesBruteForce(cloud, 0.05, 1e-4);
  EXPECT_EQ(VoxelDownsample(cloud, 0.05).origin, utm);
}

TEST(VoxelGrid, KeyRangeIsCheckedNotWrapped) {
  const VoxelIndex anchor(-5, 10, 1'000'000'000'000);
  const std::int64_t max = (std::int64_t{1} << 20) - 1;
  for (const VoxelIndex& rel :
       {VoxelIndex(max, -max, 0), VoxelIndex(-max, max, max), VoxelIndex(0, 0, -max)}) {
    const auto key = PackVoxelKey(anchor + rel, anchor);
    ASSERT_TRUE(key);
    EXPECT_EQ(UnpackVoxelKey(*key, anchor), anchor + rel);
  }
  EXPECT_FALSE(PackVoxelKey(anchor + VoxelIndex(max + 1, 0, 0), anchor));
  EXPECT_FALSE(PackVoxelKey(anchor + VoxelIndex(0, 0, -max - 1), anchor));
  // Distinct voxels never share a key inside the range.
  EXPECT_NE(*PackVoxelKey(VoxelIndex(1, 0, 0), VoxelIndex::Zero()),
            *PackVoxelKey(VoxelIndex(0, 1, 0), VoxelIndex::Zero()));

  PointCloud wide;
  wide.points = {{0, 0, 0}, {60000.0f, 0, 0}};  // 60 km at 5 cm: 1.2 M voxels > 2^20
  EXPECT_THROW(VoxelDownsample(wide, 0.05), Error);
  EXPECT_EQ(VoxelDownsample(wide, 0.1).size(), 2u);  // 0.6 M voxels: fine
}

TEST(VoxelGrid, SourceIsTheScanWithMostPointsAndIntensityIsAveraged) {
  VoxelAccumulator grid(1.0);
  PointCloud a;
  a.points = {{0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}, {0.3f, 0.3f, 0.3f}, {5.5f, 0.5f, 0.5f}};
  a.intensity = {1, 2, 3, 4};
  PointCloud b;
  b.points = {{0.4f, 0.4f, 0.4f},
              {0.5f, 0.5f, 0.5f},
              {0.6f, 0.6f, 0.6f},
              {0.7f, 0.7f, 0.7f},
              {5.6f, 0.6f, 0.6f}};
  b.intensity = {5, 6, 7, 8, 9};
  grid.Add(a, 7);
  grid.Add(b, 9);
  EXPECT_EQ(grid.voxel_count(), 2u);
  EXPECT_EQ(grid.point_count(), 9u);
  const PointCloud out = grid.Centroids();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out.source[0], 9u);  // 4 points from scan 9 vs 3 from scan 7
  EXPECT_EQ(out.source[1], 7u);  // a tie (1 each): the earlier scan
  EXPECT_NEAR(out.intensity[0], (1 + 2 + 3 + 5 + 6 + 7 + 8) / 7.0, 1e-6);
  EXPECT_LT((out.points[0] - Eigen::Vector3f(0.4f, 0.4f, 0.4f)).norm(), 1e-6);
  // Output order is first-touch order: deterministic for the same input.
  VoxelAccumulator again(1.0);
  again.Add(a, 7);
  again.Add(b, 9);
  EXPECT_EQ(again.Centroids().points, out.points);
  EXPECT_THROW(VoxelAccumulator(0.0), Error);
}

}  // namespace
}  // namespace landmarker
