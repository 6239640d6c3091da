#include "landmarker/dataset/calib_file.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/frame_range.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

using test::ErrorOf;

TEST(CalibFile, ParsesKeysAndSkipsText) {
  const auto file = CalibFile::Parse(
      "calib_time: 09-Jan-2012 13:57:47\nR: 1 0 0 0 1 0 0 0 1\nT: 0.5 -1 2\nno colon here\n",
      "velo.txt");
  EXPECT_FALSE(file.Has("calib_time"));
  EXPECT_TRUE(file.Has("R"));
  const Eigen::Isometry3d T = file.Transform("R", "T");
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.5, -1, 2)).norm(), 1e-12);
}

TEST(CalibFile, ErrorsNameFileAndKey) {
  const auto file = CalibFile::Parse(
      "R: 1 0 0 0 1 0 0 0\nS: 1 0 0 0 2 0 0 0 1\nM: -1 0 0 0 1 0 0 0 1\n", "calib_velo_to_cam.txt");
  EXPECT_NE(ErrorOf([&] {
              file.Rotation("R");
            }).find("calib_velo_to_cam.txt: key 'R': expected 9 numbers, got 8"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { file.Vector3("T"); }).find("calib_velo_to_cam.txt: missing key 'T'"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { file.Rotation("S"); }).find("S: rotation is not orthonormal"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { file.Rotation("M"); }).find("reflection"), std::string::npos);
}

TEST(CalibFile, RealKittiCalibrationFilesValidate) {
  LANDMARKER_REQUIRE_DATA(date, "kitti_raw/2011_09_26");
  const auto cam = CalibFile::Read(date / "calib_cam_to_cam.txt");
  for (const char* key : {"R_rect_00", "R_rect_01", "R_rect_02", "R_rect_03", "R_02"}) {
    EXPECT_NO_THROW(cam.Rotation(key)) << key;
  }
  EXPECT_EQ(cam.Numbers("P_rect_02", 12)[0], 7.215377e+02);
  EXPECT_NO_THROW(CalibFile::Read(date / "calib_velo_to_cam.txt").Transform("R", "T"));
  EXPECT_NO_THROW(CalibFile::Read(date / "calib_imu_to_velo.txt").Transform("R", "T"));
  LANDMARKER_REQUIRE_DATA(odometry, "kitti_odometry/calib_00-02.txt");
  const auto calib = CalibFile::Read(odometry);
  EXPECT_NO_THROW(calib.Transform3x4("Tr"));
  for (const char* key : {"P0", "P1", "P2", "P3"}) EXPECT_NO_THROW(calib.Matrix3x4(key)) << key;
}

TEST(FrameRange, ParsesInclusiveRangesWithSteps) {
  const FrameRange r = ParseFrameRange("2:10:4");
  EXPECT_TRUE(r.Contains(2));
  EXPECT_TRUE(r.Contains(6));
  EXPECT_TRUE(r.Contains(10));
  EXPECT_FALSE(r.Contains(3));
  EXPECT_FALSE(r.Contains(14));
  EXPECT_TRUE(ParseFrameRange("").Contains(123456));
  EXPECT_TRUE(ParseFrameRange("5:").Contains(99));
  EXPECT_FALSE(ParseFrameRange("5:").Contains(4));
  EXPECT_TRUE(ParseFrameRange(":3").Contains(0));
  EXPECT_TRUE(ParseFrameRange("7").Contains(7));
  EXPECT_FALSE(ParseFrameRange("7").Contains(8));
  EXPECT_EQ(ParseFrameRange("0:4").ToString(), "0:4");
  EXPECT_EQ(ParseFrameRange("").ToString(), "all");
  for (const char* bad : {"a:b", "4:2", "1:2:0", "1:2:3:4", "-1:3", "1.5:3"}) {
    EXPECT_THROW(ParseFrameRange(bad, "--frames"), Error) << bad;
  }
  EXPECT_NE(ErrorOf([] { ParseFrameRange("4:2", "--frames"); }).find("--frames: '4:2'"),
            std::string::npos);
}

}  // namespace
}  // namespace landmarker
