// KITTI .bin (and nuScenes .pcd.bin) and ASCII XYZ text on hand-made files.
#include "io_test_helpers.h"

#include <limits>

namespace landmarker {
namespace {

using test::Put;

TEST(KittiBinReader, FourFloatsPerPoint) {
  std::string bytes;
  const float values[] = {1, 2, 3, 0.5f, -4, -5, -6, 0.25f, std::numeric_limits<float>::quiet_NaN(),
                          0, 0, 1};
  for (float v : values) Put(bytes, v);
  const auto r = ReadCloudFile(test::WriteBytes(test::ScratchDir() / "000000.bin", bytes));
  EXPECT_EQ(r.format, CloudFormat::kKittiBin);
  EXPECT_EQ(r.points_in_file, 3u);
  EXPECT_EQ(r.invalid_points, 1u);
  ASSERT_EQ(r.cloud.size(), 2u);
  EXPECT_EQ(r.cloud.points[1], Eigen::Vector3f(-4, -5, -6));
  EXPECT_EQ(r.cloud.intensity, (std::vector<float>{0.5f, 0.25f}));
}

TEST(KittiBinReader, NuscenesPcdBinHasFiveFloats) {
  // 40 floats: 10 KITTI records or 8 nuScenes records; the name decides.
  std::string bytes;
  for (int i = 0; i < 40; ++i) Put(bytes, static_cast<float>(i % 5 == 4 ? i / 5 : i));
  const auto dir = test::ScratchDir();
  const auto r = ReadCloudFile(test::WriteBytes(dir / "n015__LIDAR_TOP__1.pcd.bin", bytes));
  EXPECT_EQ(r.points_in_file, 8u);
  EXPECT_EQ(r.encoding, "float32 x5 (nuScenes .pcd.bin)");
  EXPECT_EQ(r.cloud.points[1], Eigen::Vector3f(5, 6, 7));
  EXPECT_EQ(r.cloud.intensity[1], 8.0f);
  EXPECT_EQ(r.cloud.ring, (std::vector<std::uint16_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(ReadCloudFile(test::WriteBytes(dir / "same.bin", bytes)).points_in_file, 10u);
}

TEST(KittiBinReader, EmptyFileIsAnEmptyCloud) {
  EXPECT_TRUE(ReadCloudFile(test::WriteBytes(test::ScratchDir() / "empty.bin", "")).cloud.empty());
}

TEST(XyzReader, WhitespaceCommasCommentsAndIntensity) {
  const auto path = test::ScratchDir() / "points.xyz";
  const std::string text =
      "# exported by hand\n"
      "1.5 2.5 3.5 10\n"
      "\n"
      "  -1e2,\t0.25 , 7 , 20   # trailing comment\r\n"
      "+4 5 6 nan\n";
  const auto r = ReadCloudFile(test::WriteBytes(path, text));
  EXPECT_EQ(r.format, CloudFormat::kXyzText);
  ASSERT_EQ(r.cloud.size(), 3u);
  EXPECT_EQ(r.cloud.points[1], Eigen::Vector3f(-100, 0.25f, 7));
  EXPECT_EQ(r.cloud.intensity[1], 20.0f);
  EXPECT_TRUE(std::isnan(r.cloud.intensity[2]));  // only x y z decide validity
  EXPECT_EQ(r.fields.size(), 4u);
}

TEST(XyzReader, HeaderLineNamesColumns) {
  const auto path = test::ScratchDir() / "points.csv";
  const auto r =
      ReadCloudFile(test::WriteBytes(path, "X,Y,Z,label,height\n1,2,3,40,0.5\n4,5,6,50,1.5\n"));
  ASSERT_EQ(r.cloud.size(), 2u);
  EXPECT_EQ(r.cloud.label, (std::vector<std::uint32_t>{40, 50}));
  ASSERT_EQ(r.cloud.extra.size(), 1u);
  EXPECT_EQ(r.cloud.extra[0].name, "height");
  EXPECT_FALSE(r.cloud.has_intensity());
}

TEST(XyzReader, LargeCoordinatesKeepMillimetres) {
  const auto path = test::ScratchDir() / "utm.xyz";
  const auto r = ReadCloudFile(
      test::WriteBytes(path, "512345.678 5403210.123 101.5\n512345.679 5403210.124 101.5\n"));
  EXPECT_TRUE(r.shifted);
  const Eigen::Vector3d origin(512346, 5403210, 102);
  EXPECT_EQ(r.cloud.origin, origin);
  EXPECT_EQ(r.cloud.points[0],
            (Eigen::Vector3d(512345.678, 5403210.123, 101.5) - origin).cast<float>());
  EXPECT_NEAR(r.cloud.points[1].x() - r.cloud.points[0].x(), 0.001f, 1e-5f);
}

TEST(XyzReader, ExtraColumnsAreKept) {
  const auto r = ReadCloudFile(test::WriteBytes(test::ScratchDir() / "six.txt", "1 2 3 4 5 6\n"));
  EXPECT_EQ(r.cloud.intensity, std::vector<float>{4});
  ASSERT_EQ(r.cloud.extra.size(), 2u);
  EXPECT_EQ(r.cloud.extra[0].name, "column_5");
  EXPECT_EQ(r.cloud.extra[1].values, std::vector<float>{6});
}

}  // namespace
}  // namespace landmarker
