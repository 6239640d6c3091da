#include "landmarker/mapping/consistency.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

// A wall (y = 5, 10 m long, 3 m high, 5 cm grid) standing on a ground plane, seen by "scan" s.
void AddScene(PointCloud& cloud, std::uint32_t s, double wall_shift) {
  for (int i = 0; i <= 200; ++i) {
    for (int k = 0; k <= 60; ++k) {
      cloud.points.emplace_back(0.05f * i, static_cast<float>(5.0 + wall_shift), 0.05f * k);
      cloud.source.push_back(s);
    }
  }
  for (int i = -20; i <= 220; i += 2) {
    for (int j = -39; j <= 139; j += 2) {  // y never exactly 5
      cloud.points.emplace_back(0.05f * i, 0.05f * j, 0.0f);
      cloud.source.push_back(s);
    }
  }
}

TEST(Consistency, GroundMaskSeparatesGroundFromStructure) {
  PointCloud cloud;
  AddScene(cloud, 0, 0.0);
  const auto ground = GroundMask(cloud, 1.0, 0.3);
  std::size_t wall_ground = 0, floor_ground = 0, floor = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const bool on_floor = cloud.points[i].y() != 5.0f;
    floor += on_floor;
    floor_ground += on_floor && ground[i];
    wall_ground += !on_floor && ground[i];
  }
  EXPECT_EQ(floor_ground, floor);
  // Only the wall's lowest rows (z < 0.3 m: 6 of its 61 rows) count as ground.
  EXPECT_EQ(wall_ground, 201u * 6);
}

TEST(Consistency, MedianDistanceIsTheOffsetBetweenScans) {
  PointCloud cloud;
  AddScene(cloud, 3, 0.0);
  AddScene(cloud, 8, 0.04);  // the second scan sees the wall 4 cm further away
  ConsistencyOptions options;
  const ConsistencyResult r = MeasureCrossScanConsistency(cloud, options);
  EXPECT_EQ(r.scans, 2u);
  EXPECT_EQ(r.non_ground, 2u * 201 * 55);
  EXPECT_EQ(r.matched, r.queries);
  EXPECT_NEAR(r.median, 0.04, 1e-6);
  EXPECT_NEAR(r.plane_median, 0.04, 1e-5);
  EXPECT_GT(r.plane_matched, r.queries / 2);

  options.max_queries = 1000;  // subsampled: same answer, fewer queries
  const ConsistencyResult sub = MeasureCrossScanConsistency(cloud, options);
  EXPECT_LE(sub.queries, 1000u);
  EXPECT_NEAR(sub.median, 0.04, 1e-6);

  options.max_distance = 0.03;  // no overlap closer than that
  EXPECT_EQ(MeasureCrossScanConsistency(cloud, options).matched, 0u);
}

TEST(Consistency, NeedsTwoScans) {
  PointCloud cloud;
  AddScene(cloud, 1, 0.0);
  const ConsistencyResult r = MeasureCrossScanConsistency(cloud, {});
  EXPECT_EQ(r.scans, 1u);
  EXPECT_EQ(r.queries, 0u);
  PointCloud no_source;
  no_source.points = {{0, 0, 0}};
  EXPECT_THROW(MeasureCrossScanConsistency(no_source, {}), std::invalid_argument);
}

}  // namespace
}  // namespace landmarker
