#include "landmarker/dataset/kitti_raw.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/calib_file.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/geo/pose.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <GeographicLib/LocalCartesian.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
constexpr const char* kDrive = "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync";

std::vector<int> ScanIndices(const Drive& drive) {
  std::vector<int> out;
  for (const auto& s : drive.scans) out.push_back(s.index);
  return out;
}

bool Skipped(const Drive& drive, const std::string& stream, int index, const std::string& reason) {
  return std::any_of(drive.skipped.begin(), drive.skipped.end(), [&](const SkippedFrame& s) {
    return s.stream == stream && s.index == index && s.reason.find(reason) != std::string::npos;
  });
}

// lat lon alt roll pitch yaw of an OXTS file, read independently of the reader.
std::vector<double> Oxts(const fs::path& file) {
  std::ifstream in(file);
  std::vector<double> v(6);
  for (double& x : v) in >> x;
  return v;
}

using test::ErrorOf;

// A writable copy of the drive's date folder: calibration files copied (editable), streams linked.
fs::path CopyDrive(const fs::path& real_drive) {
  const fs::path date = test::ScratchDir() / "2011_09_26";
  const fs::path drive = date / real_drive.filename();
  fs::create_directories(drive);
  for (const char* f : {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"}) {
    fs::copy_file(real_drive.parent_path() / f, date / f);
  }
  for (const char* s : {"image_00", "image_01", "image_02", "image_03", "velodyne_points"}) {
    fs::create_directory_symlink(real_drive / s, drive / s);
  }
  fs::create_directories(drive / "oxts" / "data");
  fs::copy_file(real_drive / "oxts" / "timestamps.txt", drive / "oxts" / "timestamps.txt");
  for (const auto& e : fs::directory_iterator(real_drive / "oxts" / "data")) {
    fs::copy_file(e.path(), drive / "oxts" / "data" / e.path().filename());
  }
  return drive;
}

void ReplaceInFile(const fs::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto pos = s.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  s.replace(pos, from.size(), to);
  fs::permissions(file, fs::perms::owner_write, fs::perm_options::add);
  std::ofstream(file) << s;
}

TEST(KittiRaw, UsableFramesAreThoseWithScansAndOxts) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const Drive drive = OpenDrive(path);
  EXPECT_EQ(drive.kind, "kitti_raw");
  EXPECT_EQ(drive.name, "2011_09_26_drive_0001_sync");
  EXPECT_EQ(drive.map_frame, "enu");
  EXPECT_EQ(ScanIndices(drive), (std::vector<int>{0, 1, 2, 3, 4}));
  for (int missing : {5, 25, 45, 65, 85}) {
    EXPECT_TRUE(Skipped(drive, "velodyne_points", missing, "no OXTS file")) << missing;
    EXPECT_TRUE(Skipped(drive, "image_02", missing, "no OXTS file")) << missing;
  }
  EXPECT_TRUE(Skipped(drive, "velodyne_points", 6, "no scan file"));
  EXPECT_TRUE(Skipped(drive, "image_03", 107, "no image file"));
  const auto summary = SummarizeSkipped(drive.skipped);
  EXPECT_NE(std::find(summary.begin(), summary.end(),
                      "velodyne_points frames 5, 25, 45, 65, 85 (5): no OXTS file in oxts/data"),
            summary.end());
  ASSERT_EQ(drive.cameras.size(), 4u);
  for (const auto& camera : drive.cameras) {
    EXPECT_EQ(camera.model.width, 1242);
    EXPECT_EQ(camera.model.height, 375);
    ASSERT_EQ(camera.frames.size(), 5u) << camera.model.name;
    EXPECT_EQ(camera.frames.back().index, 4);
  }
  EXPECT_EQ(drive.cameras[0].model.name, "image_00");
  EXPECT_EQ(drive.cameras[3].model.name, "image_03");
  // Sweep stamps: start < stamp < end, about 100 ms per sweep.
  for (const auto& s : drive.scans) {
    EXPECT_LT(s.start_ns, s.stamp_ns);
    EXPECT_LT(s.stamp_ns, s.end_ns);
    EXPECT_NEAR(static_cast<double>(s.end_ns - s.start_ns) * 1e-9, 0.103, 0.01);
  }
}

TEST(KittiRaw, DateFolderWithOneDriveOpensIt) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const Drive drive = OpenDrive(path.parent_path());
  EXPECT_EQ(drive.name, "2011_09_26_drive_0001_sync");
  DatasetOptions options;
  options.drive = "0001";
  EXPECT_EQ(OpenDrive(path.parent_path(), options).scans.size(), 5u);
  options.drive = "0002";
  EXPECT_NE(
      ErrorOf([&] { OpenDrive(path.parent_path(), options); }).find("no KITTI raw drive '0002'"),
      std::string::npos);
}

TEST(KittiRaw, CamerasProjectLikePrectRrectVeloToCam) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const Drive drive = OpenDrive(path);
  const fs::path date = path.parent_path();
  // Independent chain from the raw numbers: P_rect_xx * R_rect_00 * [R|T]_velo_to_cam.
  const auto cam = CalibFile::Read(date / "calib_cam_to_cam.txt");
  const auto velo = CalibFile::Read(date / "calib_velo_to_cam.txt");
  Eigen::Matrix4d rect = Eigen::Matrix4d::Identity();
  rect.topLeftCorner<3, 3>() = cam.Matrix3x3("R_rect_00");
  Eigen::Matrix4d velo_to_cam = Eigen::Matrix4d::Identity();
  velo_to_cam.topLeftCorner<3, 3>() = velo.Matrix3x3("R");
  velo_to_cam.topRightCorner<3, 1>() = velo.Vector3("T");
  const std::vector<Eigen::Vector3d> points = {{10, 1, -0.5}, {25, -4, 1.5}, {6, 3, -1.6}};
  for (int i = 0; i < 4; ++i) {
    const auto& model = drive.cameras[static_cast<std::size_t>(i)].model;
    const Eigen::Matrix<double, 3, 4> P = cam.Matrix3x4("P_rect_0" + std::to_string(i));
    for (const auto& X : points) {
      const Eigen::Vector3d h = P * rect * velo_to_cam * X.homogeneous();
      const Eigen::Vector2d expected = h.hnormalized();
      const auto got = model.Project(model.cam_from_lidar * X);
      ASSERT_TRUE(got);
      EXPECT_LT((*got - expected).norm(), 1e-3) << model.name;  // rotations snapped to exact
    }
  }
}

TEST(KittiRaw, EnuPosesAreGeographicLibAtTheFirstFix) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const Drive drive = OpenDrive(path);
  const auto f0 = Oxts(path / "oxts/data/0000000000.txt");
  const auto f1 = Oxts(path / "oxts/data/0000000001.txt");
  ASSERT_TRUE(drive.origin);
  EXPECT_EQ(drive.origin->latitude, f0[0]);
  EXPECT_EQ(drive.origin->longitude, f0[1]);
  const auto& samples = drive.trajectory.samples();
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_LT(samples[0].pose.translation().norm(), 1e-9);
  const GeographicLib::LocalCartesian frame(f0[0], f0[1], f0[2]);
  Eigen::Vector3d t;
  frame.Forward(f1[0], f1[1], f1[2], t.x(), t.y(), t.z());
  EXPECT_LT((samples[1].pose.translation() - t).norm(), 1e-9);
  EXPECT_GT(t.norm(), 0.5);  // the car moves ~1.3 m per frame
  const Eigen::Matrix3d R1 = RotationFromRollPitchYaw(f1[3], f1[4], f1[5]);
  EXPECT_LT((samples[1].pose.linear() - R1).cwiseAbs().maxCoeff(), 1e-6);  // convergence ~1e-8 here
}

TEST(KittiRaw, MercatorPosesReproducePykitti) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  PoseOptions poses;
  poses.convention = "kitti_mercator";
  const Drive drive = OpenDrive(path, {}, poses);
  EXPECT_EQ(drive.map_frame, "kitti_mercator");
  const auto f0 = Oxts(path / "oxts/data/0000000000.txt");
  const auto f1 = Oxts(path / "oxts/data/0000000001.txt");
  // pykitti.utils.poses_from_oxts, by hand: T_w_imu = [R(roll, pitch, yaw) | t - t_origin].
  const double er = 6378137.0;
  const double scale = std::cos(f0[0] * M_PI / 180.0);
  auto mercator = [&](const std::vector<double>& f) {
    return Eigen::Vector3d(scale * f[1] * M_PI * er / 180.0,
                           scale * er * std::log(std::tan((90.0 + f[0]) * M_PI / 360.0)), f[2]);
  };
  const Eigen::Vector3d t = mercator(f1) - mercator(f0);
  const auto& pose = drive.trajectory.samples()[1].pose;
  EXPECT_LT((pose.translation() - t).norm(), 1e-6);
  Eigen::Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, std::cos(f1[3]), -std::sin(f1[3]), 0, std::sin(f1[3]), std::cos(f1[3]);
  Ry << std::cos(f1[4]), 0, std::sin(f1[4]), 0, 1, 0, -std::sin(f1[4]), 0, std::cos(f1[4]);
  Rz << std::cos(f1[5]), -std::sin(f1[5]), 0, std::sin(f1[5]), std::cos(f1[5]), 0, 0, 0, 1;
  EXPECT_LT((pose.linear() - Rz * Ry * Rx).cwiseAbs().maxCoeff(), 1e-12);
  // The two conventions differ by millimetres over a metre (scale error ~1e-3).
  const Drive enu = OpenDrive(path);
  EXPECT_LT((enu.trajectory.samples()[4].pose.translation() -
             drive.trajectory.samples()[4].pose.translation())
                .norm(),
            0.02);
}

TEST(KittiRaw, CalibrationChainAndCameraPoses) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const Drive drive = OpenDrive(path);
  const auto imu = CalibFile::Read(path.parent_path() / "calib_imu_to_velo.txt");
  const Eigen::Isometry3d velo_from_imu = imu.Transform("R", "T");
  EXPECT_TRUE(drive.body_from_lidar.isApprox(velo_from_imu.inverse(), 1e-12));
  const std::int64_t t0 = drive.trajectory.samples()[0].stamp_ns;
  const auto map_from_lidar = MapFromLidarAt(drive, t0);
  ASSERT_TRUE(map_from_lidar);
  EXPECT_TRUE(map_from_lidar->isApprox(drive.trajectory.samples()[0].pose * velo_from_imu.inverse(),
                                       1e-12));
  // The LiDAR sits about 1.73 m above the road, i.e. ~0.8 m above the IMU.
  EXPECT_NEAR(map_from_lidar->translation().z(), 0.80, 0.05);
  const CameraStream& camera = *drive.FindCamera("image_02");
  const ImageFrame& image = camera.frames[2];
  const auto cam_from_map = CamFromMapAt(drive, camera, image);
  ASSERT_TRUE(cam_from_map);
  const auto lidar_at_image = MapFromLidarAt(drive, image.stamp_ns);
  EXPECT_TRUE(
      cam_from_map->isApprox(camera.model.cam_from_lidar * lidar_at_image->inverse(), 1e-12));
  EXPECT_EQ(drive.FindCamera("image_07"), nullptr);
}

TEST(KittiRaw, FrameSelectionMovesTheOrigin) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  DatasetOptions options;
  options.frames = "2:4";
  const Drive drive = OpenDrive(path, options);
  EXPECT_EQ(ScanIndices(drive), (std::vector<int>{2, 3, 4}));
  const auto f2 = Oxts(path / "oxts/data/0000000002.txt");
  EXPECT_EQ(drive.origin->latitude, f2[0]);
  EXPECT_EQ(drive.cameras[2].frames.front().index, 2);
  PoseOptions poses;
  poses.origin = {49.0, 8.4, 100.0};
  const Drive configured = OpenDrive(path, {}, poses);
  EXPECT_EQ(configured.origin->latitude, 49.0);
  EXPECT_GT(configured.trajectory.samples()[0].pose.translation().norm(), 1000.0);
}

TEST(KittiRaw, LoadScanTimesPointsByAzimuth) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const Drive drive = OpenDrive(path);
  const ScanFrame& frame = drive.scans[0];
  const PointCloud scan = LoadScan(drive, frame);
  EXPECT_EQ(scan.size(), fs::file_size(frame.path) / 16);
  ASSERT_EQ(scan.time.size(), scan.size());
  ASSERT_TRUE(scan.has_intensity());
  const double lo = static_cast<double>(frame.start_ns - frame.stamp_ns) * 1e-9;
  const double hi = static_cast<double>(frame.end_ns - frame.stamp_ns) * 1e-9;
  for (double t : scan.time) {
    ASSERT_GE(t, lo - 1e-9);
    ASSERT_LE(t, hi + 1e-9);
  }
  DatasetOptions untimed;
  untimed.point_time = "none";
  EXPECT_TRUE(LoadScan(OpenDrive(path, untimed), frame).time.empty());
}

TEST(KittiRaw, BrokenCalibrationNamesFileAndKey) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const fs::path copy = CopyDrive(path);
  EXPECT_EQ(OpenDrive(copy).scans.size(), 5u);  // the copy itself is fine
  ReplaceInFile(copy.parent_path() / "calib_velo_to_cam.txt", "R: 7.533745e-03", "R: 7.533745e-01");
  const std::string error = ErrorOf([&] { OpenDrive(copy); });
  EXPECT_NE(error.find("calib_velo_to_cam.txt: R: rotation is not orthonormal"), std::string::npos)
      << error;
  fs::remove(copy.parent_path() / "calib_imu_to_velo.txt");
  EXPECT_NE(ErrorOf([&] { OpenDrive(copy); }).find("calib_imu_to_velo.txt"), std::string::npos);
}

TEST(KittiRaw, WrongImageSizeAndBadOxtsAreReported) {
  LANDMARKER_REQUIRE_DATA(path, kDrive);
  const fs::path copy = CopyDrive(path);
  ReplaceInFile(copy.parent_path() / "calib_cam_to_cam.txt", "S_rect_02: 1.242000e+03",
                "S_rect_02: 1.240000e+03");
  std::string error = ErrorOf([&] { OpenDrive(copy); });
  EXPECT_NE(error.find("image is 1242x375 but camera 'image_02' is calibrated for 1240x375"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("S_rect_02"), std::string::npos) << error;
  DatasetOptions unchecked;
  unchecked.check_image_size = false;
  EXPECT_NO_THROW(OpenDrive(copy, unchecked));
  std::ofstream(copy / "oxts/data/0000000003.txt") << "49.01 8.43 116.4 0.03\n";
  error = ErrorOf([&] { OpenDrive(copy, unchecked); });
  EXPECT_NE(error.find("0000000003.txt: expected 30 OXTS values, got 4"), std::string::npos)
      << error;
  fs::remove(copy / "oxts/data/0000000003.txt");
  // Frame 3 is never interpolated; sweeps 2 and 4 reach into the 0.2 s hole it leaves, which
  // is refused with a 0.15 s max gap and bridged with 0.3 s.
  PoseOptions strict;
  strict.max_gap = 0.15;
  const Drive drive = OpenDrive(copy, unchecked, strict);
  EXPECT_EQ(ScanIndices(drive), (std::vector<int>{0, 1}));
  EXPECT_TRUE(Skipped(drive, "velodyne_points", 3, "no OXTS file"));
  EXPECT_TRUE(Skipped(drive, "velodyne_points", 2, "no pose for the whole sweep: in a"));
  EXPECT_TRUE(Skipped(drive, "image_02", 3, "no OXTS file"));
  PoseOptions lenient;
  lenient.max_gap = 0.3;
  EXPECT_EQ(ScanIndices(OpenDrive(copy, unchecked, lenient)), (std::vector<int>{0, 1, 2, 4}));
}

// A drive folder name over NAME_MAX (with the kind given, so no detection step looks first):
// looking up its streams threw std::filesystem::filesystem_error out of the reader.
TEST(KittiRaw, APathTooLongToLookUpIsAnInputError) {
  const fs::path input = test::ScratchDir() / std::string(300, 'd');
  std::string error;
  try {
    OpenKittiRaw(input, {}, {});
  } catch (const Error& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("a path it names cannot be read"), std::string::npos) << error;
  EXPECT_EQ(error.rfind(input.string(), 0), 0u) << error;
}

// The same path given to OpenDrive to detect its kind said "no such file or folder", which is
// not what is wrong with it.
TEST(KittiRaw, DriveKindOfAPathTooLongToLookUpSaysWhy) {
  const fs::path input = test::ScratchDir() / std::string(300, 'd');
  std::string error;
  try {
    OpenDrive(input);
  } catch (const Error& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("cannot be looked up: File name too long"), std::string::npos) << error;
  EXPECT_EQ(error.rfind(input.string(), 0), 0u) << error;
}

TEST(KittiRaw, OxtsLineParser) {
  std::string line = "49.0 8.4 110.0 0.1 0.2 0.3";
  for (int i = 6; i < 30; ++i) line += " 0";
  const InsFix fix = ParseOxtsLine(line, "x.txt");
  EXPECT_EQ(fix.position.altitude, 110.0);
  EXPECT_EQ(fix.yaw, 0.3);
  EXPECT_THROW(ParseOxtsLine("49.0 8.4 nan", "x.txt"), Error);
  std::string north_of_pole = "95.0 8.4 110.0 0.1 0.2 0.3";
  for (int i = 6; i < 30; ++i) north_of_pole += " 0";
  EXPECT_THROW(ParseOxtsLine(north_of_pole, "x.txt"), Error);
}

}  // namespace
}  // namespace landmarker
