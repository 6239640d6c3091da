// Whether the LiDAR saw a landmark's top: the LiDAR's reach estimated from a map whose points
// lie at known elevations in the LiDAR's own frame (also when the vehicle is pitched), and the
// seen/unseen decision on a post whose top lies at a known elevation from known scan poses.
#include "landmarker/projection/top_seen.h"

#include <gtest/gtest.h>

#include <cmath>

namespace landmarker {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr std::int64_t kTenthSecond = 100'000'000;

Eigen::Isometry3d LidarAt(const Eigen::Vector3d& position, double pitch_deg = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

// Points every 0.1 deg of elevation from -20 to +2 deg, in 36 azimuths, at 20-40 m in the
// LiDAR's frame of `pose`, with `source` set to `scan`.
void AddSweep(PointCloud& map, const Eigen::Isometry3d& pose, std::uint32_t scan) {
  for (int e = -200; e <= 20; ++e) {
    for (int a = 0; a < 36; ++a) {
      const double el = e * 0.1 * kDeg, az = a * 10.0 * kDeg, r = 20.0 + (a % 5) * 5.0;
      const Eigen::Vector3d in_lidar(r * std::cos(el) * std::cos(az), r * std::cos(el) * std::sin(az),
                                     r * std::sin(el));
      map.points.push_back((pose * in_lidar).cast<float>());
      map.source.push_back(scan);
    }
  }
}

TEST(LidarReach, IsTheHighestElevationAndRangeInTheLidarsOwnFrame) {
  const Eigen::Isometry3d level = LidarAt({0, 0, 1.7}), pitched = LidarAt({10, 0, 2.0}, 5.0);
  PointCloud map;
  AddSweep(map, level, 0);
  AddSweep(map, pitched, 2);
  const auto reach = EstimateLidarReach(map, {level, std::nullopt, pitched});
  ASSERT_TRUE(reach.has_value());
  EXPECT_NEAR(reach->up_rad / kDeg, 2.0, 0.05);  // the pitched sweep reaches 7 deg in the map frame
  EXPECT_NEAR(reach->range_m, 40.0, 1e-3);
}

TEST(LidarReach, IsUnknownWithoutSourcesOrPoses) {
  PointCloud map;
  AddSweep(map, LidarAt({0, 0, 1.7}), 1);
  EXPECT_FALSE(EstimateLidarReach(map, {std::nullopt}).has_value());  // scan 1 has no pose
  map.source.clear();
  EXPECT_FALSE(EstimateLidarReach(map, {LidarAt({0, 0, 1.7})}).has_value());
}

// A post at x = 30 m whose top is `top_elevation_deg` above a LiDAR at 1.7 m at the origin.
std::vector<Eigen::Vector3f> Post(double top_elevation_deg) {
  const float top = static_cast<float>(1.7 + 30.0 * std::tan(top_elevation_deg * kDeg));
  std::vector<Eigen::Vector3f> points;
  for (float z = 0.0f; z < top; z += 0.05f) points.emplace_back(30.0f, 0.0f, z);
  points.emplace_back(30.0f, 0.0f, top);
  return points;
}

TEST(LandmarkTopSeen, BeamsPassedAboveTheTopWhereItLayInsideTheReachByTheMargin) {
  const LidarReach reach{2.0 * kDeg, 50.0};
  const TopSeenMargin margin{0.4, 2.0};
  const std::vector<Eigen::Isometry3d> here = {LidarAt({0, 0, 1.7})};
  EXPECT_TRUE(LandmarkTopSeen(Post(1.5), here, reach, margin));
  EXPECT_FALSE(LandmarkTopSeen(Post(1.7), here, reach, margin));  // within the margin of the edge
  EXPECT_FALSE(LandmarkTopSeen(Post(4.0), here, reach, margin));  // above the view
  // From 15 m further back the 4 deg top lies at 2.67 deg: still out of view; from 40 m back
  // at 1.72 deg: still within the margin, and 70 m away.
  const std::vector<Eigen::Isometry3d> farther = {LidarAt({-15, 0, 1.7}), LidarAt({-40, 0, 1.7})};
  EXPECT_FALSE(LandmarkTopSeen(Post(4.0), farther, reach, margin));
  // The 2.5 deg top (1.31 m above the LiDAR) from 20 m further back: 1.5 deg, 50.02 m away,
  // beyond the 50 m reach less the 2 m margin, but inside a 60 m reach.
  const std::vector<Eigen::Isometry3d> back = {LidarAt({-20, 0, 1.7})};
  EXPECT_FALSE(LandmarkTopSeen(Post(2.5), back, reach, margin));
  EXPECT_TRUE(LandmarkTopSeen(Post(2.5), back, LidarReach{2.0 * kDeg, 60.0}, margin));
  // The same scan with the LiDAR pitched nose down by 2 deg sees the top 2 deg higher in its
  // own frame: out of view.
  EXPECT_FALSE(LandmarkTopSeen(Post(2.5), {LidarAt({-20, 0, 1.7}, 2.0)}, LidarReach{2.0 * kDeg, 60.0}, margin));
}

// The body drives along x at 10 m/s, the LiDAR 1.7 m up; the map holds the post of
// LandmarkTopSeen's test twice (a short one and a tall one) and a sweep for the reach.
TEST(MarkTopsSeen, FlagsEachLandmarkAndLeavesThoseWithoutPointsUnknown) {
  Drive drive;
  for (int k = 0; k < 3; ++k) {
    drive.trajectory.Add(k * kTenthSecond, LidarAt({static_cast<double>(k), 0, 0}));
    ScanFrame scan;
    scan.index = k;
    scan.stamp_ns = k * kTenthSecond;
    drive.scans.push_back(scan);
  }
  drive.body_from_lidar.translation() = Eigen::Vector3d(0, 0, 1.7);
  PointCloud map;
  AddSweep(map, LidarAt({0, 0, 1.7}), 0);
  LandmarkScene scene;
  scene.landmarks.resize(3);
  scene.clouds.resize(3);
  scene.clouds[0].points = Post(1.0);
  scene.clouds[1].points = Post(6.0);
  const auto reach = MarkTopsSeen(scene, map, drive, TopSeenMargin{});
  ASSERT_TRUE(reach.has_value());
  EXPECT_NEAR(reach->up_rad / kDeg, 2.0, 0.05);
  EXPECT_EQ(scene.top_seen, (std::vector<std::int8_t>{1, 0, -1}));

  map.source.clear();  // no sources: no reach, every landmark unknown
  EXPECT_FALSE(MarkTopsSeen(scene, map, drive, TopSeenMargin{}).has_value());
  EXPECT_EQ(scene.top_seen, (std::vector<std::int8_t>{-1, -1, -1}));
}

}  // namespace
}  // namespace landmarker
