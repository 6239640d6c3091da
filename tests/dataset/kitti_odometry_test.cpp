#include "landmarker/dataset/kitti_odometry.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/calib_file.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/geo/pose.h"
#include "test_support.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>

namespace landmarker {
namespace {

namespace fs = std::filesystem;

using test::ErrorOf;

// cam0 of frame i relative to frame 0: 1.2 m forward (cam z) per frame, turning about cam y.
Eigen::Isometry3d CamPose(int i) {
  const double a = 0.03 * i;
  Eigen::Matrix3d Ry;
  Ry << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return MakeIsometry(Ry, {0.1 * i, -0.02 * i, 1.2 * i});
}

// dataset/sequences/07 with the shared calib.txt, SemanticKITTI scans 0-3 and synthetic times
// and poses (dataset/poses/07.txt), as the official layout has it.
fs::path MakeSequence(int pose_lines = 4) {
  const fs::path root = test::ScratchDir() / "dataset";
  const fs::path seq = root / "sequences" / "07";
  fs::create_directories(seq / "velodyne");
  fs::create_directories(seq / "labels");
  fs::create_directories(root / "poses");
  fs::copy_file(test::DataPath("kitti_odometry/calib_00-02.txt"), seq / "calib.txt");
  std::ofstream times(seq / "times.txt");
  for (int i = 0; i < 4; ++i) {
    times << fmt::format("{:e}\n", 0.1036 * i);
    const std::string name = fmt::format("{:06d}", i);
    fs::create_symlink(test::DataPath("semantickitti_seq07/velodyne/" + name + ".bin"),
                       seq / "velodyne" / (name + ".bin"));
    fs::create_symlink(test::DataPath("semantickitti_seq07/labels/" + name + ".label"),
                       seq / "labels" / (name + ".label"));
  }
  std::ofstream poses(root / "poses" / "07.txt");
  for (int i = 0; i < pose_lines; ++i) {
    const Eigen::Matrix<double, 3, 4> M = CamPose(i).matrix().topRows<3>();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        poses << fmt::format("{:.12e}{}", M(r, c), r == 2 && c == 3 ? "\n" : " ");
    }
  }
  return seq;
}

class KittiOdometry : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(test::DataPath("kitti_odometry/calib_00-02.txt")) ||
        !fs::exists(test::DataPath("semantickitti_seq07/velodyne/000003.bin"))) {
      GTEST_SKIP() << "real data not found: kitti_odometry / semantickitti_seq07";
    }
  }
};

TEST_F(KittiOdometry, MapFrameIsTheFirstScansLidar) {
  const fs::path seq = MakeSequence();
  const Drive drive = OpenDrive(seq);
  EXPECT_EQ(drive.kind, "kitti_odometry");
  EXPECT_EQ(drive.map_frame, "first_lidar");
  EXPECT_FALSE(drive.origin);
  ASSERT_EQ(drive.scans.size(), 4u);
  const Eigen::Isometry3d Tr = CalibFile::Read(seq / "calib.txt").Transform3x4("Tr");
  for (const auto& scan : drive.scans) {
    const auto pose = MapFromLidarAt(drive, scan.stamp_ns);
    ASSERT_TRUE(pose);
    const Eigen::Isometry3d expected = Tr.inverse() * CamPose(scan.index) * Tr;
    EXPECT_TRUE(pose->isApprox(expected, 1e-9)) << scan.index;
  }
  EXPECT_TRUE(MapFromLidarAt(drive, drive.scans[0].stamp_ns)
                  ->isApprox(Eigen::Isometry3d::Identity(), 1e-9));
  // Forward in cam0 (z) is forward in the LiDAR (x).
  EXPECT_NEAR(MapFromLidarAt(drive, drive.scans[1].stamp_ns)->translation().x(), 1.2, 0.05);
  EXPECT_EQ(drive.scans[2].stamp_ns, 207200000);
  // Odometry scans are treated as already compensated: not timed.
  EXPECT_EQ(drive.scans[0].start_ns, drive.scans[0].stamp_ns);
}

TEST_F(KittiOdometry, FirstSelectedScanDefinesTheMap) {
  const fs::path seq = MakeSequence();
  DatasetOptions options;
  options.frames = "1:3";
  const Drive drive = OpenDrive(seq, options);
  ASSERT_EQ(drive.scans.size(), 3u);
  const Eigen::Isometry3d Tr = CalibFile::Read(seq / "calib.txt").Transform3x4("Tr");
  EXPECT_TRUE(MapFromLidarAt(drive, drive.scans[0].stamp_ns)
                  ->isApprox(Eigen::Isometry3d::Identity(), 1e-9));
  const Eigen::Isometry3d expected = Tr.inverse() * CamPose(1).inverse() * CamPose(3) * Tr;
  EXPECT_TRUE(MapFromLidarAt(drive, drive.scans[2].stamp_ns)->isApprox(expected, 1e-9));
}

TEST_F(KittiOdometry, LabelsAreAttached) {
  const Drive drive = OpenDrive(MakeSequence());
  const PointCloud scan = LoadScan(drive, drive.scans[0]);
  ASSERT_EQ(scan.label.size(), scan.size());
  EXPECT_EQ(scan.size(), fs::file_size(drive.scans[0].path) / 16);
  // SemanticKITTI seq 07 scan 0 has road (40) and pole (80) points.
  EXPECT_GT(std::count_if(scan.label.begin(), scan.label.end(),
                          [](std::uint32_t l) { return (l & 0xFFFF) == 40; }),
            1000);
  EXPECT_GT(std::count_if(scan.label.begin(), scan.label.end(),
                          [](std::uint32_t l) { return (l & 0xFFFF) == 80; }),
            10);
}

TEST_F(KittiOdometry, MissingPosesAreReported) {
  const fs::path seq = MakeSequence(/*pose_lines=*/2);
  const Drive drive = OpenDrive(seq);
  ASSERT_EQ(drive.scans.size(), 2u);
  ASSERT_FALSE(drive.skipped.empty());
  EXPECT_EQ(drive.skipped.back().index, 3);
  EXPECT_NE(drive.skipped.back().reason.find("no line in 07.txt"), std::string::npos);

  fs::remove(seq.parent_path().parent_path() / "poses" / "07.txt");
  const std::string error = ErrorOf([&] { OpenDrive(seq); });
  EXPECT_NE(error.find("no poses: expected"), std::string::npos) << error;
  EXPECT_NE(error.find("poses/07.txt"), std::string::npos) << error;

  // --poses FILE (dataset.poses_file) wins.
  const fs::path other = seq.parent_path() / "mine.txt";
  std::ofstream(other) << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 2\n";
  DatasetOptions options;
  options.poses_file = other.string();
  EXPECT_EQ(OpenDrive(seq, options).scans.size(), 2u);
  std::ofstream(other) << "1 0 0 0 0 1 0 0 0 0 1\n";
  EXPECT_NE(ErrorOf([&] { OpenDrive(seq, options); }).find("line 1: expected 12 numbers"),
            std::string::npos);
  std::ofstream(other) << "1 0 0 0 0 2 0 0 0 0 1 0\n";
  EXPECT_NE(ErrorOf([&] { OpenDrive(seq, options); }).find("not orthonormal"), std::string::npos);
}

// A sequence folder named with 254 characters exists, but the pose file named after it
// (poses/<id>.txt) is over NAME_MAX: looking it up threw std::filesystem::filesystem_error, which
// is no landmarker::Error, out of the reader.
TEST(KittiOdometryPaths, APathTooLongToLookUpIsAnInputError) {
  const fs::path seq = test::ScratchDir() / "dataset" / "sequences" / std::string(254, '7');
  fs::create_directories(seq);
  fs::create_directories(seq.parent_path().parent_path() / "poses");
  std::ofstream(seq / "calib.txt") << "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n";
  std::ofstream(seq / "times.txt") << "0.0\n0.1\n";
  const std::string error = ErrorOf([&] { OpenKittiOdometry(seq, {}, {}); });
  EXPECT_NE(error.find("a path it names cannot be read"), std::string::npos) << error;
  EXPECT_EQ(error.rfind(seq.string(), 0), 0u) << error;  // names the sequence
}

TEST_F(KittiOdometry, CamerasFromProjectionMatrices) {
  const fs::path seq = MakeSequence();
  fs::create_directories(seq / "image_2");
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(cv::imwrite((seq / "image_2" / fmt::format("{:06d}.png", i)).string(),
                            cv::Mat(376, 1241, CV_8UC3, cv::Scalar(0))));
  }
  const Drive drive = OpenDrive(seq);
  ASSERT_EQ(drive.cameras.size(), 1u);
  const auto& model = drive.cameras[0].model;
  EXPECT_EQ(model.name, "image_2");
  EXPECT_EQ(model.width, 1241);
  EXPECT_EQ(model.height, 376);
  const auto calib = CalibFile::Read(seq / "calib.txt");
  const Eigen::Matrix<double, 3, 4> P2 = calib.Matrix3x4("P2");
  Eigen::Matrix4d Tr = Eigen::Matrix4d::Identity();
  Tr.topRows<3>() = calib.Matrix3x4("Tr");
  const Eigen::Vector3d X(12, -2, 0.5);
  const Eigen::Vector2d expected = (P2 * Tr * X.homogeneous()).hnormalized();
  EXPECT_LT((*model.Project(model.cam_from_lidar * X) - expected).norm(), 1e-3);
  ASSERT_TRUE(cv::imwrite((seq / "image_2" / "000003.png").string(),
                          cv::Mat(370, 1226, CV_8UC3, cv::Scalar(0))));
  EXPECT_NE(ErrorOf([&] { OpenDrive(seq); }).find("image is 1226x370"), std::string::npos);
}

}  // namespace
}  // namespace landmarker
