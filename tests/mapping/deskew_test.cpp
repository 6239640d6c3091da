#include "landmarker/mapping/deskew.h"
#include "landmarker/dataset/point_time.h"
#include "landmarker/geo/pose.h"
#include "landmarker/geo/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace landmarker {
namespace {

constexpr std::int64_t kStart = 1'000'000'000;  // sweep 1.00 s .. 1.10 s, stamp 1.05 s
constexpr std::int64_t kEnd = 1'100'000'000;
constexpr std::int64_t kStamp = 1'050'000'000;

// 12 m/s forward while turning at 0.3 rad/s: map_from_lidar at t.
Trajectory Motion() {
  Trajectory t;
  for (int i = 0; i <= 4; ++i) {
    const double s = 0.95 + 0.05 * i;
    t.Add(static_cast<std::int64_t>(std::llround(s * 1e9)),
          MakeIsometry(RotationFromRollPitchYaw(0, 0, 0.3 * s), {12.0 * s, 0.5 * s * s, 0}));
  }
  return t;
}

struct Sweep {
  PointCloud scan;                     // as measured (LiDAR frame)
  std::vector<Eigen::Vector3d> world;  // where the points really are
};

// Measures fixed world points with a moving, spinning LiDAR: each point is seen when the head
// points at it, so its time depends on its azimuth in the moving frame (a fixed-point iteration
// that converges in a few steps since the motion per sweep is small).
Sweep Measure(const Trajectory& motion, LidarRotation rotation, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), range(3.0, 40.0), height(-1.5, 3.0);
  const Eigen::Isometry3d at_stamp = *motion.PoseAt(kStamp);
  Sweep sweep;
  for (int i = 0; i < 2000; ++i) {
    const double a = angle(rng), r = range(rng);
    const Eigen::Vector3d w =
        at_stamp * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), height(rng));
    std::int64_t t = kStamp;
    Eigen::Vector3d p;
    for (int k = 0; k < 8; ++k) {
      p = motion.PoseAt(t)->inverse() * w;
      t = kStart +
          std::llround(SweepFraction(p.x(), p.y(), rotation) * static_cast<double>(kEnd - kStart));
    }
    if (std::abs(std::atan2(p.y(), p.x())) > M_PI - 0.05) continue;  // the seam is ambiguous
    sweep.scan.points.push_back(p.cast<float>());
    sweep.world.push_back(w);
  }
  return sweep;
}

double MaxError(const PointCloud& cloud, const std::vector<Eigen::Vector3d>& world) {
  double worst = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    worst = std::max(worst, (cloud.origin + cloud.points[i].cast<double>() - world[i]).norm());
  }
  return worst;
}

TEST(Deskew, RestoresASweepTakenWhileMoving) {
  const Trajectory motion = Motion();
  const PoseAtTime pose_at = [&](std::int64_t t) { return motion.PoseAt(t); };
  for (const LidarRotation rotation :
       {LidarRotation::kClockwise, LidarRotation::kCounterClockwise}) {
    Sweep sweep = Measure(motion, rotation, 11);
    ASSERT_GT(sweep.scan.size(), 1800u);
    StampPointsByAzimuth(sweep.scan, kStart, kEnd, kStamp, rotation);
    const auto on = TransformSweep(sweep.scan, kStamp, pose_at, Eigen::Vector3d::Zero(), true);
    EXPECT_TRUE(on.deskewed);
    EXPECT_EQ(on.dropped, 0u);
    EXPECT_LT(MaxError(on.cloud, sweep.world), 2e-4);  // float32 points, ns times
    const auto off = TransformSweep(sweep.scan, kStamp, pose_at, Eigen::Vector3d::Zero(), false);
    EXPECT_FALSE(off.deskewed);
    // Half a sweep at 12 m/s is 0.6 m; the rotation adds more at range.
    EXPECT_GT(MaxError(off.cloud, sweep.world), 0.5);
    // Timing the sweep the wrong way round is worse than not deskewing at all.
    Sweep wrong = sweep;
    StampPointsByAzimuth(wrong.scan, kStart, kEnd, kStamp,
                         rotation == LidarRotation::kClockwise ? LidarRotation::kCounterClockwise
                                                               : LidarRotation::kClockwise);
    const auto bad = TransformSweep(wrong.scan, kStamp, pose_at, Eigen::Vector3d::Zero(), true);
    EXPECT_GT(MaxError(bad.cloud, sweep.world), MaxError(off.cloud, sweep.world));
  }
}

TEST(Deskew, KeepsChannelsAndMovesToTheTargetOrigin) {
  const Trajectory motion = Motion();
  const PoseAtTime pose_at = [&](std::int64_t t) { return motion.PoseAt(t); };
  PointCloud scan;
  scan.points = {{10, 0, 0}, {0, 5, 1}};
  scan.intensity = {0.25f, 0.75f};
  scan.time = {0.0, 0.0};
  const Eigen::Vector3d origin(12.0, 0.0, 0.0);
  const auto result = TransformSweep(scan, kStamp, pose_at, origin, true);
  ASSERT_EQ(result.cloud.size(), 2u);
  EXPECT_EQ(result.cloud.origin, origin);
  EXPECT_EQ(result.cloud.intensity, scan.intensity);
  const Eigen::Vector3d expected = *motion.PoseAt(kStamp) * Eigen::Vector3d(10, 0, 0);
  EXPECT_LT((result.cloud.points[0].cast<double>() + origin - expected).norm(), 1e-5);
}

TEST(Deskew, PointsWithoutPoseAreDropped) {
  Trajectory motion;
  motion.set_limits({200'000'000, 10'000'000});
  motion.Add(kStart, Eigen::Isometry3d::Identity());
  motion.Add(kStamp, Eigen::Isometry3d::Identity());
  const PoseAtTime pose_at = [&](std::int64_t t) { return motion.PoseAt(t); };
  PointCloud scan;
  scan.points = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  scan.time = {-0.04, 0.0, 0.045};  // the last one is 45 ms after the last pose
  const auto result = TransformSweep(scan, kStamp, pose_at, Eigen::Vector3d::Zero(), true);
  EXPECT_EQ(result.dropped, 1u);
  ASSERT_EQ(result.cloud.size(), 2u);
  EXPECT_EQ(result.cloud.points[1].x(), 2.0f);
  EXPECT_EQ(result.cloud.time.size(), 2u);
}

}  // namespace
}  // namespace landmarker
