#include "landmarker/segmentation/segment.h"

#include "landmarker/segmentation/outliers.h"

#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

namespace landmarker {
namespace {

/// A street corner: ground, a wall, and a 5 m pole of 0.2 m diameter at (-2, 1).
PointCloud PoleScene(double gap_from = 0.0, double gap_to = 0.0) {
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);
  test::AddWall(map.points, 4.0, -8, 8, 0.0, 4.0, 0.08, 0.01, 2);
  std::vector<Eigen::Vector3f> pole;
  test::AddCylinder(pole, -2, 1, 0.1, 0.05, 5.0, 0.05, 16, 0.003, 3);
  for (const auto& p : pole) {
    if (p.z() < gap_from || p.z() > gap_to) map.points.push_back(p);
  }
  return map;
}

const Cluster* ClusterNear(const SegmentationResult& r, double x, double y) {
  for (const auto& c : r.clusters) {
    if (std::hypot(c.geometry.centroid.x() - x, c.geometry.centroid.y() - y) < 0.3) return &c;
  }
  return nullptr;
}

TEST(Segment, PoleOnGroundIsOneClusterWithItsGeometry) {
  const PointCloud map = PoleScene();
  const SegmentationResult result = Segment(map, {});
  const Cluster* pole = ClusterNear(result, -2, 1);
  ASSERT_NE(pole, nullptr);
  const ClusterGeometry& g = pole->geometry;
  EXPECT_NEAR(g.centroid.x(), -2.0, 0.03);
  EXPECT_NEAR(g.centroid.y(), 1.0, 0.03);
  EXPECT_NEAR(g.height, 5.0, 0.15);
  EXPECT_NEAR(g.diameter, 0.2, 0.03);
  EXPECT_TRUE(g.ground_found);
  EXPECT_NEAR(g.ground_z, 0.0, 0.05);
  EXPECT_NEAR(g.base.x(), -2.0, 0.05);
  EXPECT_NEAR(g.base.z(), 0.0, 0.05);
  EXPECT_LT(g.base_gap, 0.3);
  EXPECT_LT(g.tilt_deg, 3.0);
  EXPECT_LT(g.xy_extent, 0.3);
  // Nothing of the ground or the wall forms a pole-sized cluster elsewhere.
  for (const auto& c : result.clusters) {
    if (&c != pole) {
      EXPECT_LT(c.geometry.height, 2.0) << c.geometry.centroid.transpose();
    }
  }
  ASSERT_EQ(result.don_magnitude.size(), map.size());
}

// A pole whose lowest 1.2 m the sensor never saw floats above the ground. A parked car next to
// it, as tall as where the pole starts, explains the gap (foot_occluded); open ground does not.
TEST(Segment, FloatingPoleFootIsOccludedOnlyNextToSomethingThatHidesIt) {
  // Open ground: nothing within geometry.occluder_radius (8 m) of the pole but the ground (the
  // street-corner wall of PoleScene would count as an occluder).
  PointCloud open;
  test::AddPlane(open.points, -12, 12, -12, 12, 0.0, 0.08, 0.01, 1);
  test::AddCylinder(open.points, -2, 1, 0.1, 1.2, 5.0, 0.05, 16, 0.003, 3);
  PointCloud behind_car = open;
  test::AddWall(behind_car.points, 0.0, -1.0, 3.0, 0.0, 1.4, 0.08, 0.01, 4);   // car's side
  test::AddPlane(behind_car.points, 0.0, 1.6, -1.0, 3.0, 1.4, 0.08, 0.01, 5);   // and roof
  for (const PointCloud* map : {&open, &behind_car}) {
    const SegmentationResult result = Segment(*map, {});
    const Cluster* pole = ClusterNear(result, -2, 1);
    ASSERT_NE(pole, nullptr);
    const ClusterGeometry& g = pole->geometry;
    EXPECT_NEAR(g.base_gap, 1.2, 0.1);
    const bool hidden = map == &behind_car;
    EXPECT_EQ(g.foot_occluded, hidden);
    EXPECT_FALSE(StandsOnGround(g, 0.5, 0.5));
    EXPECT_EQ(StandsOnGround(g, 0.5, 2.0), hidden);
    EXPECT_TRUE(StandsOnGround(g, 1.5, 0.0));
  }
}

// Far from the sensor the ground is sparse: outlier removal drops it, while a pole there and a
// low arm of it (a branch, a sign's bracket) are dense enough to stay. The pole's ground must
// still come from that sparse ground, not from the arm, the only thing left around it.
TEST(Segment, SparseFarGroundThatOutlierRemovalDropsStillGivesTheGround) {
  PointCloud map;
  test::AddPlane(map.points, -8, 8, -8, 8, 0.0, 0.08, 0.01, 1);     // near the sensor: dense
  test::AddPlane(map.points, 24, 36, -6, 6, 0.0, 0.6, 0.01, 2);     // far: a point per 0.6 m
  test::AddCylinder(map.points, 30, 0, 0.1, 0.0, 5.0, 0.05, 16, 0.003, 3);
  for (double x = 30.2; x <= 32.0; x += 0.02) {                     // the arm, 1.5 m up
    for (double dz : {0.0, 0.03, 0.06}) map.points.emplace_back(x, 0.1, 1.5 + dz);
  }
  // The premise: outlier removal keeps none of the far ground.
  const OutlierResult outliers = RemoveOutliers(map.points, OutlierOptions{});
  const auto far_ground_kept = std::count_if(outliers.kept.begin(), outliers.kept.end(), [&](auto i) {
    const Eigen::Vector3f& p = map.points[i];
    return p.x() > 24 && std::abs(p.x() - 30) > 0.3 && p.z() < 0.1;
  });
  EXPECT_EQ(far_ground_kept, 0);

  const SegmentationResult result = Segment(map, {});
  const Cluster* pole = ClusterNear(result, 30, 0);
  ASSERT_NE(pole, nullptr);
  const ClusterGeometry& g = pole->geometry;
  EXPECT_TRUE(g.ground_found);
  EXPECT_NEAR(g.ground_z, 0.0, 0.05);   // 1.5 (the arm) when the ground came from the inliers
  EXPECT_NEAR(g.height, 5.0, 0.15);
  EXPECT_LT(g.base_gap, 0.3);
}

TEST(Segment, FragmentedPoleIsStitched) {
  // The pole is hidden between 1.2 m and 2.2 m (a van in front of it).
  const PointCloud map = PoleScene(1.2, 2.2);
  SegmentationOptions options;
  const SegmentationResult stitched = Segment(map, options);
  const Cluster* pole = ClusterNear(stitched, -2, 1);
  ASSERT_NE(pole, nullptr);
  EXPECT_NEAR(pole->geometry.height, 5.0, 0.15);
  EXPECT_NEAR(pole->geometry.z_min, 0.05, 0.1);

  options.stitching.enabled = false;
  const SegmentationResult apart = Segment(map, options);
  int pieces = 0;
  for (const auto& c : apart.clusters) {
    pieces += std::hypot(c.geometry.base.x() + 2, c.geometry.base.y() - 1) < 0.3;
  }
  EXPECT_EQ(pieces, 2);
}

TEST(Segment, IdenticalForAnyThreadCount) {
  PointCloud map = PoleScene();
  test::AddCylinder(map.points, 1, -3, 0.15, 0.05, 3.0, 0.05, 20, 0.003, 9);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const SegmentationResult one = Segment(map, {});
  omp_set_num_threads(std::max(2, threads));
  const SegmentationResult many = Segment(map, {});
  omp_set_num_threads(threads);
  ASSERT_EQ(one.clusters.size(), many.clusters.size());
  for (std::size_t c = 0; c < one.clusters.size(); ++c) {
    EXPECT_EQ(one.clusters[c].indices, many.clusters[c].indices);
    EXPECT_EQ(one.clusters[c].geometry.centroid, many.clusters[c].geometry.centroid);
  }
  EXPECT_EQ(one.don_magnitude, many.don_magnitude);
}

TEST(Segment, EmptyAndInvalidMapsGiveNoClusters) {
  EXPECT_TRUE(Segment(PointCloud{}, {}).clusters.empty());
  PointCloud nan;
  nan.points.assign(100, Eigen::Vector3f::Constant(NAN));
  const SegmentationResult result = Segment(nan, {});
  EXPECT_TRUE(result.clusters.empty());
  EXPECT_EQ(result.invalid_points, 100u);
}

TEST(Segment, FlatGroundGivesNoClusters) {
  PointCloud flat;
  test::AddPlane(flat.points, 0, 10, 0, 10, 0.0, 0.1, 0.0, 1);
  EXPECT_TRUE(Segment(flat, {}).clusters.empty());
}

TEST(Segment, NanPointsAreIgnoredNotFatal) {
  PointCloud map = PoleScene();
  const std::size_t n = map.size();
  for (int k = 0; k < 50; ++k) map.points.emplace_back(NAN, 0.0f, INFINITY);
  const SegmentationResult result = Segment(map, {});
  EXPECT_EQ(result.invalid_points, 50u);
  ASSERT_NE(ClusterNear(result, -2, 1), nullptr);
  for (const auto& c : result.clusters) {
    for (auto i : c.indices) ASSERT_LT(i, n);
  }
}

}  // namespace
}  // namespace landmarker
