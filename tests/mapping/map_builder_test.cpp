#include "landmarker/mapping/map_builder.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/dataset/point_time.h"
#include "landmarker/geo/pose.h"
#include "landmarker/geo/trajectory.h"
#include "landmarker/io/cloud_io.h"
#include "test_support.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <set>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

// A moving rig written as rig.yaml + KITTI .bin scans + a pose file: 4 sweeps of fixed world
// points, each point measured when the (clockwise) head points at it.
class SyntheticDrive : public ::testing::Test {
 protected:
  static constexpr int kScans = 4;

  Eigen::Isometry3d TruePose(double t) const {  // map_from_lidar: 10 m/s, turning 0.2 rad/s
    return MakeIsometry(RotationFromRollPitchYaw(0, 0, 0.2 * t), {10.0 * t, 0.3 * t, 0.0});
  }

  void SetUp() override {
    dir_ = test::ScratchDir();
    fs::create_directories(dir_ / "scans");
    std::ofstream poses(dir_ / "poses.txt");
    Trajectory motion;
    for (int i = 0; i <= 14; ++i) {  // 20 Hz poses from 0.9 s to 1.6 s
      const double t = 0.9 + 0.05 * i;
      const auto ns = static_cast<std::int64_t>(std::llround(t * 1e9));
      const Eigen::Isometry3d pose = TruePose(t);
      const Eigen::Quaterniond q(pose.linear());
      poses << fmt::format("{} {:.12f} {:.12f} {:.12f} {:.15f} {:.15f} {:.15f} {:.15f}\n", ns,
                           pose.translation().x(), pose.translation().y(), pose.translation().z(),
                           q.x(), q.y(), q.z(), q.w());
      motion.Add(ns, pose);
    }
    std::ofstream times(dir_ / "times.txt");
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), range(4.0, 30.0), height(-1.5, 3.0);
    for (int s = 0; s < kScans; ++s) {
      const std::int64_t stamp = 1'000'000'000 + s * 100'000'000;
      const std::int64_t start = stamp - 50'000'000;  // 100 ms sweeps centred on the stamp
      times << stamp << "\n";
      PointCloud scan;
      for (int i = 0; i < 1500; ++i) {
        const double a = angle(rng), r = range(rng);
        const Eigen::Vector3d w =
            *motion.PoseAt(stamp) * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), height(rng));
        std::int64_t t = stamp;
        Eigen::Vector3d p;
        for (int k = 0; k < 8; ++k) {
          p = motion.PoseAt(t)->inverse() * w;
          t = start + std::llround(SweepFraction(p.x(), p.y(), LidarRotation::kClockwise) * 1e8);
        }
        if (std::abs(std::atan2(p.y(), p.x())) > M_PI - 0.05) continue;
        scan.points.push_back(p.cast<float>());
        scan.intensity.push_back(static_cast<float>(s));
        world_.push_back(w);
      }
      WriteCloud(dir_ / "scans" / fmt::format("{:06d}.bin", s), scan);
    }
    std::ofstream(dir_ / "rig.yaml")
        << "rig: 1\nname: synthetic_drive\nlidar:\n  format: bin\n  scans: scans\n"
           "  timestamps: times.txt\n  point_time: azimuth\n  rotation: clockwise\n"
           "trajectory:\n  format: poses\n  file: poses.txt\n";
  }

  // Largest distance from a map point to the nearest true world point.
  double MaxError(const PointCloud& map) const {
    double worst = 0;
    for (const auto& p : map.points) {
      const Eigen::Vector3d m = map.origin + p.cast<double>();
      double best = 1e9;
      for (const auto& w : world_) best = std::min(best, (m - w).squaredNorm());
      worst = std::max(worst, std::sqrt(best));
    }
    return worst;
  }

  fs::path dir_;
  std::vector<Eigen::Vector3d> world_;
};

TEST_F(SyntheticDrive, DeskewedMapLandsOnTheWorldPoints) {
  const Drive drive = OpenDrive(dir_ / "rig.yaml");
  ASSERT_EQ(drive.scans.size(), static_cast<std::size_t>(kScans));
  MappingOptions options;
  options.voxel_size = 0.0;
  const MapBuildResult on = BuildMap(drive, options);
  EXPECT_TRUE(on.deskewed);
  EXPECT_EQ(on.map.size(), world_.size());
  EXPECT_LT(MaxError(on.map), 1e-3);
  std::set<std::uint32_t> sources(on.map.source.begin(), on.map.source.end());
  EXPECT_EQ(sources, (std::set<std::uint32_t>{0, 1, 2, 3}));
  ASSERT_TRUE(on.consistency);

  options.deskew = "off";
  const MapBuildResult off = BuildMap(drive, options);
  EXPECT_FALSE(off.deskewed);
  EXPECT_GT(MaxError(off.map), 0.4);  // half a sweep at 10 m/s is 0.5 m
}

TEST_F(SyntheticDrive, CropsAndDownsamples) {
  const Drive drive = OpenDrive(dir_ / "rig.yaml");
  MappingOptions options;
  options.voxel_size = 0.0;
  options.max_range = 15.0;
  options.ego_box = {-100, 100, -100, 0, -100, 100};  // everything right of the LiDAR
  const MapBuildResult cropped = BuildMap(drive, options);
  std::size_t expected = 0;
  for (const auto& frame : drive.scans) {
    for (const auto& p : LoadScan(drive, frame).points)
      expected += p.norm() <= 15.0f && p.y() > 0.0f;
  }
  EXPECT_EQ(cropped.map.size(), expected);
  options = MappingOptions();
  options.voxel_size = 2.0;
  const MapBuildResult coarse = BuildMap(drive, options);
  EXPECT_LT(coarse.map.size(), world_.size());
  EXPECT_EQ(coarse.points_accumulated, world_.size());
  EXPECT_EQ(coarse.map.source.size(), coarse.map.size());
  EXPECT_EQ(coarse.map.intensity.size(), coarse.map.size());
}

TEST_F(SyntheticDrive, MapJsonDescribesTheMap) {
  const Drive drive = OpenDrive(dir_ / "rig.yaml");
  const MappingOptions options;
  const MapBuildResult result = BuildMap(drive, options);
  const auto j = nlohmann::json::parse(MapJson(drive, result, options, "map.pcd"));
  EXPECT_EQ(j["map"], "map.pcd");
  EXPECT_EQ(j["frame"], "rig");
  EXPECT_TRUE(j["origin"].is_null());
  EXPECT_EQ(j["point_count"].get<std::size_t>(), result.map.size());
  EXPECT_EQ(j["scans_used"].get<int>(), kScans);
  EXPECT_EQ(j["scans"][2]["index"].get<int>(), 2);
  EXPECT_EQ(j["scans"][2]["stamp_ns"].get<std::int64_t>(), 1'200'000'000);
  EXPECT_TRUE(j["deskew"].get<bool>());
  EXPECT_EQ(j["voxel_point"], "centroid");
  EXPECT_TRUE(j["consistency"].contains("median_nn_m"));
}

TEST_F(SyntheticDrive, OptionErrors) {
  DatasetOptions untimed;
  untimed.point_time = "none";
  const Drive drive = OpenDrive(dir_ / "rig.yaml", untimed);
  MappingOptions options;
  options.deskew = "on";
  EXPECT_THROW(BuildMap(drive, options), Error);  // cannot deskew untimed points
  options.deskew = "auto";
  EXPECT_FALSE(BuildMap(drive, options).deskewed);
  options.ego_box = {1, 0, 0, 1, 0, 1};
  EXPECT_THROW(BuildMap(drive, options), Error);
  Drive empty = drive;
  empty.scans.clear();
  EXPECT_THROW(BuildMap(empty, {}), Error);
}

TEST(MapBuilder, KittiDriveIsConsistentWithinSixCentimetres) {
  LANDMARKER_REQUIRE_DATA(path, "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync");
  const Drive drive = OpenDrive(path);  // frames 0-4 have OXTS
  const MappingOptions options;
  const MapBuildResult result = BuildMap(drive, options);
  ASSERT_EQ(result.scans.size(), 5u);
  EXPECT_TRUE(result.deskewed);
  ASSERT_TRUE(result.consistency);
  const auto& c = *result.consistency;
  std::cout << fmt::format(
      "KITTI 2011_09_26_drive_0001 frames 0-4: median NN {:.4f} m, point-to-plane {:.4f} m, "
      "{} of {} queries matched, map {} points from {} accumulated\n",
      c.median, c.plane_median, c.matched, c.queries, result.map.size(), result.points_accumulated);
  EXPECT_LE(c.median, 0.06);  // the accuracy target
  EXPECT_GT(c.matched, c.queries * 9 / 10);
  EXPECT_EQ(c.scans, 5u);
  ASSERT_TRUE(result.map.has_intensity());
  for (std::uint32_t s : result.map.source) ASSERT_LE(s, 4u);
  // Map in ENU at the first fix: the drive heads about south-west (yaw -2.6 rad), ~13 m/s.
  const Eigen::Vector3d last = MapFromLidarAt(drive, drive.scans.back().stamp_ns)->translation();
  EXPECT_LT(last.x(), -2.0);
  EXPECT_LT(last.y(), -2.0);
  EXPECT_LT(result.map.size(), result.points_accumulated);
}

}  // namespace
}  // namespace landmarker
