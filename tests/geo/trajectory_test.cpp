#include "landmarker/geo/trajectory.h"
#include "landmarker/geo/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace landmarker {
namespace {

constexpr std::int64_t kMs = 1'000'000;

Eigen::Isometry3d Yaw(double yaw, Eigen::Vector3d t) {
  return MakeIsometry(RotationFromRollPitchYaw(0, 0, yaw), t);
}

// 10 Hz samples: x = 10 m/s * t, yaw = 0.2 rad/s * t.
Trajectory Straight(int samples) {
  Trajectory trajectory;
  for (int i = 0; i < samples; ++i) {
    const double t = 0.1 * i;
    trajectory.Add(i * 100 * kMs, Yaw(0.2 * t, {10.0 * t, 0, 0}));
  }
  return trajectory;
}

TEST(Trajectory, InterpolatesBetweenSamples) {
  const Trajectory trajectory = Straight(5);
  const auto pose = trajectory.PoseAt(125 * kMs);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->translation().x(), 1.25, 1e-12);
  EXPECT_NEAR(RotationAngle(*pose), 0.2 * 0.125, 1e-12);
  const auto exact = trajectory.PoseAt(300 * kMs);
  ASSERT_TRUE(exact);
  EXPECT_NEAR(exact->translation().x(), 3.0, 1e-12);
}

TEST(Trajectory, ExtrapolatesOnlyWithinTheLimit) {
  Trajectory trajectory = Straight(5);  // 0 .. 400 ms
  trajectory.set_limits({200 * kMs, 50 * kMs});
  const auto after = trajectory.PoseAt(440 * kMs);
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->translation().x(), 4.4, 1e-9);  // constant velocity of the last segment
  const auto before = trajectory.PoseAt(-30 * kMs);
  ASSERT_TRUE(before);
  EXPECT_NEAR(before->translation().x(), -0.3, 1e-9);
  EXPECT_FALSE(trajectory.PoseAt(451 * kMs));
  EXPECT_FALSE(trajectory.PoseAt(-51 * kMs));
  EXPECT_NE(trajectory.WhyNoPose(451 * kMs).find("after the last pose sample"), std::string::npos);
  EXPECT_NE(trajectory.WhyNoPose(-51 * kMs).find("before the first"), std::string::npos);
  EXPECT_EQ(trajectory.WhyNoPose(200 * kMs), "");
}

TEST(Trajectory, RefusesToBridgeAGap) {
  Trajectory trajectory;
  trajectory.set_limits({150 * kMs, 50 * kMs});
  trajectory.Add(0, Yaw(0, {0, 0, 0}));
  trajectory.Add(100 * kMs, Yaw(0, {1, 0, 0}));
  trajectory.Add(500 * kMs, Yaw(0, {5, 0, 0}));  // 400 ms hole
  trajectory.Add(600 * kMs, Yaw(0, {6, 0, 0}));
  EXPECT_TRUE(trajectory.PoseAt(50 * kMs));
  EXPECT_FALSE(trajectory.PoseAt(300 * kMs));
  EXPECT_NE(trajectory.WhyNoPose(300 * kMs).find("gap"), std::string::npos);
  ASSERT_TRUE(trajectory.PoseAt(500 * kMs));  // the sample itself is fine
  EXPECT_TRUE(trajectory.Covers(10 * kMs, 90 * kMs));
  EXPECT_TRUE(trajectory.Covers(510 * kMs, 640 * kMs));
  EXPECT_FALSE(trajectory.Covers(90 * kMs, 510 * kMs));  // both ends have poses, the middle not
}

TEST(Trajectory, LoneSampleIsHeldWithinTheExtrapolationLimit) {
  Trajectory trajectory;
  trajectory.set_limits({200 * kMs, 50 * kMs});
  trajectory.Add(1000 * kMs, Yaw(0.5, {1, 2, 3}));
  ASSERT_TRUE(trajectory.PoseAt(1040 * kMs));
  EXPECT_TRUE(trajectory.PoseAt(1040 * kMs)->isApprox(Yaw(0.5, {1, 2, 3})));
  EXPECT_FALSE(trajectory.PoseAt(1100 * kMs));
}

TEST(Trajectory, StaticHasOnePoseForAllTimes) {
  const Trajectory trajectory = Trajectory::Static(Yaw(1.0, {1, 0, 0}));
  EXPECT_TRUE(trajectory.is_static());
  EXPECT_FALSE(trajectory.empty());
  ASSERT_TRUE(trajectory.PoseAt(-1'000'000 * kMs));
  EXPECT_TRUE(trajectory.PoseAt(123456789 * kMs)->isApprox(Yaw(1.0, {1, 0, 0})));
  EXPECT_TRUE(trajectory.Covers(0, 1'000'000 * kMs));
}

TEST(Trajectory, EmptyHasNoPose) {
  const Trajectory trajectory;
  EXPECT_TRUE(trajectory.empty());
  EXPECT_FALSE(trajectory.PoseAt(0));
  EXPECT_EQ(trajectory.WhyNoPose(0), "no pose samples");
}

TEST(Trajectory, RejectsNonIncreasingStamps) {
  Trajectory trajectory;
  trajectory.Add(10, Eigen::Isometry3d::Identity());
  EXPECT_THROW(trajectory.Add(10, Eigen::Isometry3d::Identity()), std::invalid_argument);
  EXPECT_THROW(trajectory.Add(5, Eigen::Isometry3d::Identity()), std::invalid_argument);
}

TEST(Trajectory, ComposesIntoACalibrationChain) {
  // map_from_lidar(t) = map_from_body(t) * body_from_lidar: a point 1 m ahead of a LiDAR that
  // sits 2 m ahead of the body lands 3 m ahead of the body's interpolated position.
  const Trajectory trajectory = Straight(3);
  const Eigen::Isometry3d body_from_lidar = MakeIsometry(Eigen::Matrix3d::Identity(), {2, 0, 0});
  const auto map_from_body = trajectory.PoseAt(50 * kMs);
  ASSERT_TRUE(map_from_body);
  const Eigen::Vector3d p = *map_from_body * body_from_lidar * Eigen::Vector3d(1, 0, 0);
  const double yaw = 0.2 * 0.05;
  EXPECT_LT((p - Eigen::Vector3d(0.5 + 3 * std::cos(yaw), 3 * std::sin(yaw), 0)).norm(), 1e-9);
}

}  // namespace
}  // namespace landmarker
