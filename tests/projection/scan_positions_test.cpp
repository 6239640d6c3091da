// Where the LiDAR stood for a map's scans: the poses of the scans the map holds points of (all
// scans for a map without a source channel), LiDAR mounting applied, in the map's local
// coordinates; scans without a pose are left out; a frame selection does not hide scans the
// map holds. By index: every scan of the drive at its index, NaN where it has no pose.
#include "landmarker/projection/scan_positions.h"

#include "sim_cache.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

constexpr std::int64_t kTenthSecond = 100'000'000;

// The body drives along x at 10 m/s; the LiDAR sits 0.5 m ahead of it and 1.7 m up. Scans 10-12
// have poses, scan 13 comes long after the last pose sample.
Drive DriveAlongX() {
  Drive drive;
  for (int k = 0; k < 3; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(k, 0, 0);
    drive.trajectory.Add(k * kTenthSecond, pose);
  }
  drive.body_from_lidar.translation() = Eigen::Vector3d(0.5, 0, 1.7);
  for (int k = 0; k < 4; ++k) {
    ScanFrame scan;
    scan.index = 10 + k;
    scan.stamp_ns = k < 3 ? k * kTenthSecond : 20 * kTenthSecond;
    drive.scans.push_back(scan);
  }
  return drive;
}

TEST(ScanPositions, AreThePosesOfTheScansTheMapHoldsInItsLocalCoordinates) {
  PointCloud map;
  map.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  map.source = {12, 10, 12};
  map.origin = Eigen::Vector3d(1, 0, 0);
  const auto positions = ScanPositions(DriveAlongX(), map);
  ASSERT_EQ(positions.size(), 2u);
  EXPECT_TRUE(positions[0].isApprox(Eigen::Vector3d(-0.5, 0, 1.7)));
  EXPECT_TRUE(positions[1].isApprox(Eigen::Vector3d(1.5, 0, 1.7)));
}

TEST(ScanPositions, AMapWithoutSourcesTakesEveryScanWithAPose) {
  PointCloud map;
  map.points = {{0, 0, 0}};
  const auto positions = ScanPositions(DriveAlongX(), map);
  ASSERT_EQ(positions.size(), 3u);  // scan 13 has no pose
  EXPECT_TRUE(positions[2].isApprox(Eigen::Vector3d(2.5, 0, 1.7)));
}

TEST(ScanPositions, NoScansGiveNoPositions) {
  PointCloud map;
  map.points = {{0, 0, 0}};
  map.source = {0};
  EXPECT_TRUE(ScanPositions(Drive{}, map).empty());
  EXPECT_TRUE(ScanPositions(DriveAlongX(), map).empty());  // scan 0 is not the drive's
}

TEST(ScanPositions, ByIndexEveryScanOfTheDriveAtItsIndexNaNWithoutAPose) {
  PointCloud map;
  map.points = {{0, 0, 0}};
  map.source = {12};
  map.origin = Eigen::Vector3d(1, 0, 0);
  const auto by_index = ScanPositionsByIndex(DriveAlongX(), map);
  ASSERT_EQ(by_index.size(), 14u);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(by_index[k].allFinite()) << "no scan " << k;
  EXPECT_TRUE(by_index[10].isApprox(Eigen::Vector3d(-0.5, 0, 1.7)));
  EXPECT_TRUE(by_index[11].isApprox(Eigen::Vector3d(0.5, 0, 1.7))) << "not in the map, still a scan";
  EXPECT_TRUE(by_index[12].isApprox(Eigen::Vector3d(1.5, 0, 1.7)));
  EXPECT_FALSE(by_index[13].allFinite()) << "scan 13 has no pose";
  EXPECT_TRUE(ScanPositionsByIndex(Drive{}, map).empty());
}

TEST(ScanPositions, AFrameSelectionDoesNotHideTheScansOfTheMap) {
  // `label --frames 1:2` with a map built from all frames: scan 0 stood where it stood.
  const test::SimDrive sim = test::CachedSimDrive(3, test::FastSimSettings());
  ASSERT_FALSE(sim.drive.empty());
  PointCloud map;
  map.points = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  map.source = {0, 1, 2};
  DatasetOptions some;
  some.frames = "1:2";
  const Drive selected = OpenDrive(sim.drive, some);
  const auto in_selection = ScanPositions(selected, map);
  const Drive whole = OpenWholeDrive(sim.drive, selected, some, PoseOptions{});
  const auto all = ScanPositions(whole, map);
  ASSERT_EQ(in_selection.size(), 2u);
  ASSERT_EQ(all.size(), 3u);
  // In the selection's map frame (its ENU plane starts at frame 1's fix).
  EXPECT_TRUE(all[1].isApprox(in_selection[0], 1e-9));
  EXPECT_TRUE(all[2].isApprox(in_selection[1], 1e-9));
  EXPECT_GT((all[0] - all[1]).norm(), 0.5);  // the car moved between scans 0 and 1
  const auto by_index = ScanPositionsByIndex(whole, map);
  ASSERT_EQ(by_index.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(by_index[k].isApprox(all[k], 1e-9)) << "scan " << k;
}

}  // namespace
}  // namespace landmarker
