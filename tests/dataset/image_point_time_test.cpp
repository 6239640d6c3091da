#include "landmarker/core/error.h"
#include "landmarker/dataset/image_size.h"
#include "landmarker/dataset/point_time.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>

namespace landmarker {
namespace {

TEST(ImageSize, ReadsPngAndJpegHeaders) {
  const auto dir = test::ScratchDir();
  const cv::Mat grey(21, 37, CV_8UC1, cv::Scalar(7));
  const cv::Mat colour(45, 64, CV_8UC3, cv::Scalar(1, 2, 3));
  ASSERT_TRUE(cv::imwrite((dir / "a.png").string(), grey));
  ASSERT_TRUE(cv::imwrite((dir / "b.jpg").string(), colour));
  ASSERT_TRUE(cv::imwrite((dir / "c.bmp").string(), colour));
  EXPECT_EQ(ReadImageSize(dir / "a.png").width, 37);
  EXPECT_EQ(ReadImageSize(dir / "a.png").height, 21);
  EXPECT_EQ(ReadImageSize(dir / "b.jpg").width, 64);
  EXPECT_EQ(ReadImageSize(dir / "b.jpg").height, 45);
  EXPECT_EQ(ReadImageSize(dir / "c.bmp").width, 64);  // through OpenCV
  std::ofstream(dir / "junk.png") << "not an image";
  EXPECT_THROW(ReadImageSize(dir / "junk.png"), Error);
  std::ofstream(dir / "cut.jpg", std::ios::binary) << "\xFF\xD8\xFF\xE0";
  EXPECT_THROW(ReadImageSize(dir / "cut.jpg"), Error);
  EXPECT_THROW(ReadImageSize(dir / "absent.png"), Error);
}

TEST(ImageSize, RealImages) {
  LANDMARKER_REQUIRE_DATA(
      kitti, "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync/image_02/data/0000000000.png");
  EXPECT_EQ(ReadImageSize(kitti).width, 1242);
  EXPECT_EQ(ReadImageSize(kitti).height, 375);
  LANDMARKER_REQUIRE_DATA(pjlab, "pjlab_manual/0.png");
  EXPECT_EQ(ReadImageSize(pjlab).height, 1200);  // its intrinsic json claims 1080
  LANDMARKER_REQUIRE_DATA(
      nus, "nuscenes_sample/n015-2018-07-24-11-22-45+0800__CAM_FRONT__1532402927612460.jpg");
  EXPECT_EQ(ReadImageSize(nus).width, 1600);
  EXPECT_EQ(ReadImageSize(nus).height, 900);
}

TEST(PointTime, SweepFractionFollowsTheAzimuthModel) {
  const auto ccw = LidarRotation::kCounterClockwise;
  const auto cw = LidarRotation::kClockwise;
  EXPECT_NEAR(SweepFraction(1, 0, ccw), 0.5, 1e-12);  // forward: half-way
  EXPECT_NEAR(SweepFraction(1, 0, cw), 0.5, 1e-12);
  EXPECT_NEAR(SweepFraction(0, 1, ccw), 0.75, 1e-12);   // left comes after forward when CCW
  EXPECT_NEAR(SweepFraction(0, -1, ccw), 0.25, 1e-12);  // right before it
  EXPECT_NEAR(SweepFraction(0, 1, cw), 0.25, 1e-12);
  EXPECT_NEAR(SweepFraction(-1, -1e-9, ccw), 0.0, 1e-6);  // just right of the rear: the start
  EXPECT_NEAR(SweepFraction(-1, 1e-9, ccw), 1.0, 1e-6);   // just left of it: the end
  EXPECT_NEAR(SweepFraction(-1, 1e-9, cw), 0.0, 1e-6);
}

TEST(PointTime, StampsAreRelativeToTheScanStamp) {
  PointCloud scan;
  scan.points = {{1, 0, 0}, {0, 1, 0}, {-1, -1e-6f, 0}};
  // A 100 ms sweep from 1.00 s to 1.10 s, stamp (facing forward) at 1.05 s.
  StampPointsByAzimuth(scan, 1'000'000'000, 1'100'000'000, 1'050'000'000,
                       LidarRotation::kCounterClockwise);
  ASSERT_EQ(scan.time.size(), 3u);
  EXPECT_NEAR(scan.time[0], 0.0, 1e-9);
  EXPECT_NEAR(scan.time[1], 0.025, 1e-9);
  EXPECT_NEAR(scan.time[2], -0.05, 1e-6);
  EXPECT_EQ(ParseLidarRotation("clockwise"), LidarRotation::kClockwise);
  EXPECT_THROW(ParseLidarRotation("ccw"), Error);
}

}  // namespace
}  // namespace landmarker
