#include "landmarker/dataset/rig.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/geo/pose.h"
#include "landmarker/io/cloud_io.h"
#include "test_support.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <GeographicLib/LocalCartesian.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <fstream>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

using test::ErrorOf;

Eigen::Matrix4d Matrix4(const nlohmann::json& j) {
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) M(r, c) = j[r][c].get<double>();
  }
  return M;
}

fs::path CalibDir() {
  return test::SourceDir() / "calib";
}

TEST(Rig, NuscenesSampleMatchesItsCalibrationJson) {
  LANDMARKER_REQUIRE_DATA(json_path, "nuscenes_sample/calib_extracted_from_pkl.json");
  const nlohmann::json info = nlohmann::json::parse(std::ifstream(json_path));
  const Drive drive = OpenDrive(CalibDir() / "nuscenes_sample" / "rig.yaml");
  EXPECT_EQ(drive.kind, "rig");
  EXPECT_EQ(drive.map_frame, "body");
  ASSERT_EQ(drive.scans.size(), 1u);
  EXPECT_EQ(drive.scans[0].stamp_ns, 1532402927647951000);
  EXPECT_TRUE(drive.trajectory.is_static());
  EXPECT_LT((drive.body_from_lidar.matrix() - Matrix4(info["lidar_points"]["lidar2ego"]))
                .cwiseAbs()
                .maxCoeff(),
            1e-6);
  ASSERT_EQ(drive.cameras.size(), 6u);
  for (const auto& camera : drive.cameras) {
    const auto& c = info["images"][camera.model.name];
    ASSERT_FALSE(c.is_null()) << camera.model.name;
    EXPECT_EQ(camera.model.width, 1600);
    EXPECT_EQ(camera.model.height, 900);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k)
        EXPECT_DOUBLE_EQ(camera.model.K(r, k), c["cam2img"][r][k].get<double>());
    }
    EXPECT_LT(
        (camera.model.cam_from_lidar.matrix() - Matrix4(c["lidar2cam"])).cwiseAbs().maxCoeff(),
        1e-6);
    ASSERT_EQ(camera.frames.size(), 1u);
    EXPECT_EQ(camera.frames[0].path.filename().string(), c["img_path"].get<std::string>());
    EXPECT_EQ(camera.frames[0].stamp_ns,
              static_cast<std::int64_t>(std::llround(c["timestamp"].get<double>() * 1e6)) * 1000);
  }
  const PointCloud scan = LoadScan(drive, drive.scans[0]);
  EXPECT_EQ(scan.size(), fs::file_size(drive.scans[0].path) / 20);
  EXPECT_TRUE(scan.has_ring());
  // A static rig: the camera pose is the calibration itself.
  const auto& front = *drive.FindCamera("CAM_FRONT");
  const auto cam_from_map = CamFromMapAt(drive, front, front.frames[0]);
  ASSERT_TRUE(cam_from_map);
  EXPECT_TRUE(
      cam_from_map->isApprox(front.model.cam_from_lidar * drive.body_from_lidar.inverse(), 1e-12));
}

TEST(Rig, PjlabSampleHasTheTrueImageSize) {
  LANDMARKER_REQUIRE_DATA(intrinsic_path, "pjlab_manual/center_camera-intrinsic.json");
  const nlohmann::json intrinsic = nlohmann::json::parse(std::ifstream(intrinsic_path));
  const auto& param = intrinsic["center_camera-intrinsic"]["param"];
  const Drive drive = OpenDrive(CalibDir() / "pjlab_manual");  // a folder holding rig.yaml
  ASSERT_EQ(drive.cameras.size(), 1u);
  const auto& model = drive.cameras[0].model;
  EXPECT_EQ(model.width, 1920);
  EXPECT_EQ(model.height, 1200);
  EXPECT_EQ(param["img_dist_h"].get<int>(), 1080);  // the json is wrong, the rig is right
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k)
      EXPECT_DOUBLE_EQ(model.K(r, k), param["cam_K"]["data"][r][k].get<double>());
  }
  ASSERT_EQ(model.distortion.size(), 4u);
  EXPECT_DOUBLE_EQ(model.distortion[0], param["cam_dist"]["data"][0][0].get<double>());
  const PointCloud scan = LoadScan(drive, drive.scans[0]);
  EXPECT_EQ(scan.size(), 78238u);
  // Points ahead of the LiDAR (x forward) are in front of the camera (z forward).
  EXPECT_GT((model.cam_from_lidar * Eigen::Vector3d(20, 0, 0)).z(), 19.0);
}

TEST(Rig, PjlabWithTheJsonsImageHeightIsRejectedClearly) {
  LANDMARKER_REQUIRE_DATA(data, "pjlab_manual/0.png");
  std::ifstream in(CalibDir() / "pjlab_manual" / "rig.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("height: 1200"), 12, "height: 1080");
  text.replace(text.find("${LANDMARKER_DATA:-../../../shared/data}"), 40, test::DataDir().string());
  const fs::path rig = test::ScratchDir() / "rig.yaml";
  std::ofstream(rig) << text;
  const std::string error = ErrorOf([&] { OpenDrive(rig); });
  EXPECT_NE(error.find(
                "0.png: image is 1920x1200 but camera 'center_camera' is calibrated for 1920x1080"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("cameras[0].width/height"), std::string::npos) << error;
}

TEST(Rig, KittiPointerRigOpensTheKittiReader) {
  LANDMARKER_REQUIRE_DATA(data, "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync");
  const Drive drive = OpenDrive(CalibDir() / "kitti_raw_2011_09_26_drive_0001" / "rig.yaml");
  EXPECT_EQ(drive.kind, "kitti_raw");
  EXPECT_EQ(drive.scans.size(), 5u);
  EXPECT_EQ(drive.cameras.size(), 4u);
}

TEST(Rig, EveryExampleInCalibLoads) {
  if (!fs::exists(test::DataDir())) GTEST_SKIP() << "real data not found: " << test::DataDir();
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(CalibDir())) {
    const fs::path rig = entry.path() / "rig.yaml";
    if (!fs::exists(rig)) continue;
    SCOPED_TRACE(rig.string());
    const Drive drive = OpenDrive(rig);
    EXPECT_FALSE(drive.scans.empty());
    EXPECT_FALSE(drive.cameras.empty());
    for (const auto& c : drive.cameras) EXPECT_FALSE(c.frames.empty()) << c.model.name;
    EXPECT_FALSE(LoadScan(drive, drive.scans.front()).empty());
    ++loaded;
  }
  EXPECT_GE(loaded, 3);
}

// A synthetic moving rig: 3 scans and 3 images with a pose or GNSS trajectory.
class SyntheticRig : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir();
    fs::create_directories(dir_ / "scans");
    fs::create_directories(dir_ / "cam");
    for (int i = 0; i < 3; ++i) {
      PointCloud cloud;
      cloud.points = {{5.0f + i, 0, 0}, {0, 3, 1}};
      cloud.intensity = {0.5f, 0.25f};
      WriteCloud(dir_ / "scans" / fmt::format("{}.pcd", 1000 + i), cloud);
      ASSERT_TRUE(cv::imwrite((dir_ / "cam" / fmt::format("img_{}.png", 1000 + i)).string(),
                              cv::Mat(48, 64, CV_8UC1, cv::Scalar(0))));
    }
    // Stamps 1.0, 1.1, 1.2 s (the image of frame 2 at 1.45 s, beyond the trajectory).
    std::ofstream(dir_ / "scan_times.txt") << "1000000000\n1100000000\n1200000000\n";
    std::ofstream(dir_ / "image_times.txt") << "1.0\n1.1\n1.45\n";
  }
  fs::path WriteRig(const std::string& trajectory, const std::string& camera_extra = "") {
    const fs::path rig = dir_ / "rig.yaml";
    std::ofstream(rig)
        << "rig: 1\nname: synthetic\nlidar:\n  scans: scans\n  timestamps: scan_times.txt\n"
           "  body_from_lidar: {rotation: [1,0,0, 0,1,0, 0,0,1], translation: [1, 0, 0]}\n"
           "cameras:\n  - name: cam\n    width: 64\n    height: 48\n"
           "    K: [[50, 0, 32], [0, 50, 24], [0, 0, 1]]\n"
           "    cam_from_lidar: {quaternion: [0.5, -0.5, 0.5, 0.5], translation: [0, 0, 0]}\n"
           "    time_offset_ns: 5000000\n    images: cam/*.png\n    timestamps: image_times.txt\n"
        << camera_extra << trajectory;
    return rig;
  }
  fs::path dir_;
};

TEST_F(SyntheticRig, PosesTrajectoryIsInterpolated) {
  // 10 m/s along x from 0.95 s to 1.25 s.
  std::ofstream(dir_ / "poses.txt") << "# t x y z qx qy qz qw\n950000000 0 0 0 0 0 0 1\n"
                                       "1250000000 3 0 0 0 0 0 1\n";
  PoseOptions poses;
  poses.max_gap = 0.5;
  const Drive drive =
      OpenDrive(WriteRig("trajectory:\n  format: poses\n  file: poses.txt\n"), {}, poses);
  EXPECT_EQ(drive.map_frame, "rig");
  ASSERT_EQ(drive.scans.size(), 3u);
  EXPECT_EQ(drive.scans[1].stamp_ns, 1100000000);
  const auto map_from_lidar = MapFromLidarAt(drive, drive.scans[1].stamp_ns);
  ASSERT_TRUE(map_from_lidar);
  EXPECT_NEAR(map_from_lidar->translation().x(), 1.5 + 1.0,
              1e-9);  // body at 1.5 m, LiDAR 1 m ahead
  const auto& camera = drive.cameras[0];
  ASSERT_EQ(camera.frames.size(), 2u);  // the 1.45 s image has no pose
  EXPECT_EQ(ExposureTime(camera, camera.frames[1]), 1105000000);
  ASSERT_FALSE(drive.skipped.empty());
  EXPECT_EQ(drive.skipped[0].stream, "cam");
  EXPECT_NE(drive.skipped[0].reason.find("after the last pose sample"), std::string::npos);
  // The camera looks along the LiDAR's x axis: a map point 10 m ahead is on the optical axis.
  const auto cam_from_map = CamFromMapAt(drive, camera, camera.frames[0]);
  ASSERT_TRUE(cam_from_map);
  const Eigen::Vector3d p = *cam_from_map * Eigen::Vector3d(12.0, 0, 0);
  EXPECT_NEAR(p.x(), 0.0, 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.z(), 12.0 - (0.55 + 1.0), 1e-9);  // exposure 1.005 s: body at 0.55 m
}

TEST_F(SyntheticRig, GnssTrajectoryIsEnuAtTheFirstFixUsed) {
  std::ofstream(dir_ / "gnss.txt")
      << "900000000 49.0 8.4 100.0 0 0 0\n1000000000 49.00001 8.4 100.0 0 0 0\n"
         "1100000000 49.00002 8.4 100.0 0 0 0\n1200000000 49.00003 8.4 100.0 0 0 90\n"
         "1300000000 49.00004 8.4 100.0 0 0 90\n";
  const Drive drive =
      OpenDrive(WriteRig("trajectory:\n  format: gnss\n  file: gnss.txt\n  angles: deg\n"));
  EXPECT_EQ(drive.map_frame, "enu");
  ASSERT_TRUE(drive.origin);
  EXPECT_DOUBLE_EQ(drive.origin->latitude, 49.00001);  // the fix at the first scan's sweep start
  const GeographicLib::LocalCartesian frame(49.00001, 8.4, 100.0);
  double x, y, z;
  frame.Forward(49.00002, 8.4, 100.0, x, y, z);
  const auto& sample = drive.trajectory.samples()[2];
  EXPECT_LT((sample.pose.translation() - Eigen::Vector3d(x, y, z)).norm(), 1e-9);
  EXPECT_NEAR(RotationAngle(drive.trajectory.samples()[3].pose), M_PI / 2, 1e-6);
}

TEST_F(SyntheticRig, ValidationErrorsNameFileAndKey) {
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"    K: [[50, 0, 32], [0, 50, 24], [0, 0, 1]]\n", "    K: [50, 0, 32, 0, 50, 24]\n",
       "cameras[0].K: expected a 3x3 matrix (9 numbers), got 6 numbers"},
      {"    K: [[50, 0, 32], [0, 50, 24], [0, 0, 1]]\n", "",
       "cameras[0].K: required key is missing"},
      {"    width: 64\n", "    width: -64\n", "cameras[0].width/height: image size -64x48"},
      {"quaternion: [0.5, -0.5, 0.5, 0.5]", "quaternion: [0.5, -0.5, 0.5, 0.7]",
       "not a unit quaternion"},
      {"rotation: [1,0,0, 0,1,0, 0,0,1]", "rotation: [1,0,0, 0,1,0.1, 0,0,1]",
       "lidar.body_from_lidar: rotation is not orthonormal"},
      {"    images: cam/*.png\n", "    imgs: cam/*.png\n", "cameras[0].imgs: unknown key"},
      {"  scans: scans\n", "  scans: nowhere/x.pcd\n", "lidar.scans: file not found"},
      {"  scans: scans\n", "  scans: ${LANDMARKER_TEST_UNSET_VARIABLE}/x.pcd\n",
       "LANDMARKER_TEST_UNSET_VARIABLE is not set"},
      {"rig: 1\n", "rig: 2\n", "rig: required schema version"},
      // Names longer than a file name may be (found by fuzz_rig: they threw filesystem_error
      // out of OpenRig instead of an InputError).
      {"  scans: scans\n", "  scans: " + std::string(300, 'a') + "/x.pcd\n",
       "a path it names cannot be read"},
      {"rig: 1\n", "rig: 1\ndataset: {kind: kitti_raw, path: " + std::string(300, 'b') + "}\n",
       "a path it names cannot be read"},
      {"    time_offset_ns: 5000000\n", "    distortion: {model: fisheye, coeffs: [0, 0, 0, 0]}\n",
       "'fisheye' is not supported"},
      {"    time_offset_ns: 5000000\n", "    distortion: {model: radtan, coeffs: [0, 0, 0]}\n",
       "cameras[0].distortion.coeffs: expected 4 or 5 numbers"},
      {"  timestamps: scan_times.txt\n", "  timestamps: image_times.txt\n", ""},  // fine: 3 lines
  };
  for (const auto& c : cases) {
    std::ofstream(dir_ / "poses.txt") << "900000000 0 0 0 0 0 0 1\n1300000000 3 0 0 0 0 0 1\n";
    fs::path rig = WriteRig("trajectory:\n  format: poses\n  file: poses.txt\n");
    std::ifstream in(rig);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    const auto pos = text.find(c.from);
    ASSERT_NE(pos, std::string::npos) << c.from;
    text.replace(pos, c.from.size(), c.to);
    std::ofstream(rig) << text;
    PoseOptions poses;
    poses.max_gap = 1.0;
    const std::string error = ErrorOf([&] { OpenDrive(rig, {}, poses); });
    if (c.expect.empty()) {
      EXPECT_EQ(error, "");
      continue;
    }
    EXPECT_NE(error.find(rig.string() + ": "), std::string::npos) << error;
    EXPECT_NE(error.find(c.expect), std::string::npos)
        << "expected '" << c.expect << "' in: " << error;
  }
}

TEST_F(SyntheticRig, WithoutTrajectoryEverythingIsOneStaticFrame) {
  const Drive drive = OpenDrive(WriteRig(""));
  EXPECT_TRUE(drive.trajectory.is_static());
  EXPECT_EQ(drive.map_frame, "body");  // body_from_lidar is not the identity here
  EXPECT_EQ(drive.scans.size(), 3u);
  EXPECT_EQ(drive.cameras[0].frames.size(), 3u);  // no pose needed: every image is usable
  const auto pose = MapFromLidarAt(drive, 123);
  ASSERT_TRUE(pose);
  EXPECT_TRUE(pose->isApprox(drive.body_from_lidar));
}

TEST(Rig, ExpandsVariables) {
  ::setenv("LANDMARKER_TEST_RIG_VAR", "/data/here", 1);
  EXPECT_EQ(ExpandVariables("${LANDMARKER_TEST_RIG_VAR}/x", "f", "k"), "/data/here/x");
  EXPECT_EQ(ExpandVariables("${LANDMARKER_TEST_RIG_VAR:-../d}/x", "f", "k"), "/data/here/x");
  ::unsetenv("LANDMARKER_TEST_RIG_VAR");
  EXPECT_EQ(ExpandVariables("${LANDMARKER_TEST_RIG_VAR:-../d}/x", "f", "k"), "../d/x");
  EXPECT_EQ(ExpandVariables("plain/path", "f", "k"), "plain/path");
  EXPECT_NE(ErrorOf([] {
              ExpandVariables("${LANDMARKER_TEST_RIG_VAR}/x", "rig.yaml", "data_root");
            }).find("rig.yaml: data_root: environment variable LANDMARKER_TEST_RIG_VAR is not set"),
            std::string::npos);
  EXPECT_THROW(ExpandVariables("${OPEN", "f", "k"), Error);
}

TEST(Drive, DetectsTheKindOrSaysWhatItExpected) {
  const fs::path dir = test::ScratchDir();
  const std::string error = ErrorOf([&] { DetectDriveKind(dir); });
  EXPECT_NE(error.find("cannot tell the drive kind"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { DetectDriveKind(dir / "absent"); }).find("no such file"),
            std::string::npos);
  std::ofstream(dir / "rig.yaml") << "rig: 1\n";
  EXPECT_EQ(DetectDriveKind(dir), "rig");
  DatasetOptions options;
  options.frames = "3:1";
  EXPECT_THROW(OpenDrive(dir, options), Error);
}

}  // namespace
}  // namespace landmarker
