// Write -> read must give back the same cloud, bit for bit, for every writer and encoding,
// with every channel in use and with a large origin; PCL must read what we write.
#include "io_test_helpers.h"

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

namespace landmarker {
namespace {

class RoundTrip : public ::testing::TestWithParam<std::tuple<std::string, std::string, bool>> {};

TEST_P(RoundTrip, EveryChannelIsExact) {
  const auto& [extension, encoding, with_origin] = GetParam();
  const PointCloud cloud = test::CloudWithEveryChannel(1000, with_origin);
  const auto path = test::ScratchDir() / ("cloud" + extension);
  CloudWriteOptions options;
  options.pcd_encoding = encoding;
  WriteCloud(path, cloud, options);
  const CloudReadResult r = ReadCloudFile(path);
  EXPECT_FALSE(r.shifted);  // the origin comes back from the header, the points are already local
  test::ExpectSameCloud(cloud, r.cloud);
  if (extension == ".pcd") {
    EXPECT_EQ(r.encoding, encoding);
  }
}

INSTANTIATE_TEST_SUITE_P(AllWriters, RoundTrip,
                         ::testing::Combine(::testing::Values(".pcd"),
                                            ::testing::Values("binary", "binary_compressed",
                                                              "ascii"),
                                            ::testing::Bool()));
INSTANTIATE_TEST_SUITE_P(Ply, RoundTrip,
                         ::testing::Combine(::testing::Values(".ply"), ::testing::Values("binary"),
                                            ::testing::Bool()));

TEST(RoundTripBin, KittiAndNuscenesBinKeepXyzIntensityRing) {
  PointCloud cloud = test::CloudWithEveryChannel(100, false);
  const auto dir = test::ScratchDir();
  WriteCloud(dir / "scan.bin", cloud);
  const auto kitti = ReadCloudFile(dir / "scan.bin");
  EXPECT_EQ(kitti.cloud.points, cloud.points);
  EXPECT_EQ(kitti.cloud.intensity, cloud.intensity);
  EXPECT_EQ(std::filesystem::file_size(dir / "scan.bin"), 100u * 16u);
  WriteCloud(dir / "scan.pcd.bin", cloud);
  const auto nu = ReadCloudFile(dir / "scan.pcd.bin");
  EXPECT_EQ(nu.cloud.points, cloud.points);
  EXPECT_EQ(nu.cloud.ring, cloud.ring);
  EXPECT_EQ(std::filesystem::file_size(dir / "scan.pcd.bin"), 100u * 20u);
}

TEST(RoundTripBin, ShiftedCloudIsWrittenInWorldCoordinates) {
  PointCloud cloud;
  cloud.origin = Eigen::Vector3d(1000, 2000, 0);
  cloud.points = {Eigen::Vector3f(1, 2, 3)};
  const auto path = test::ScratchDir() / "world.bin";
  WriteCloud(path, cloud);
  EXPECT_EQ(ReadCloudFile(path).cloud.points[0], Eigen::Vector3f(1001, 2002, 3));
}

TEST(RoundTripEmpty, EmptyCloudWritesValidFiles) {
  const auto dir = test::ScratchDir();
  for (const std::string name : {"e.pcd", "e.ply", "e.bin"}) {
    WriteCloud(dir / name, PointCloud());
    EXPECT_TRUE(ReadCloudFile(dir / name).cloud.empty()) << name;
  }
  CloudWriteOptions compressed;
  compressed.pcd_encoding = "binary_compressed";
  WriteCloud(dir / "c.pcd", PointCloud(), compressed);
  EXPECT_TRUE(ReadCloudFile(dir / "c.pcd").cloud.empty());
}

TEST(RoundTripNames, ExtraNamesStayClearOfChannelNames) {
  PointCloud cloud;
  cloud.points = {Eigen::Vector3f(0, 0, 0)};
  cloud.extra = {{"timestamp", {1}}, {"my field", {2}}, {"my_field", {3}}};
  const auto path = test::ScratchDir() / "names.pcd";
  WriteCloud(path, cloud);
  const auto r = ReadCloudFile(path);
  EXPECT_FALSE(r.cloud.has_time());  // "timestamp" would read back as the time channel
  ASSERT_EQ(r.cloud.extra.size(), 3u);
  EXPECT_EQ(r.cloud.extra[0].name, "timestamp_2");
  EXPECT_EQ(r.cloud.extra[1].name, "my_field");
  EXPECT_EQ(r.cloud.extra[2].name, "my_field_2");
  EXPECT_EQ(r.cloud.extra[2].values, std::vector<float>{3});
}

TEST(RoundTripWrite, UnknownExtensionIsAUsageError) {
  try {
    WriteCloud(test::ScratchDir() / "cloud.xyz", PointCloud());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
  }
}

TEST(RoundTripWrite, FailedWriteLeavesNoFile) {
  const auto dir = test::ScratchDir();
  // A folder where the file should go: the rename fails, nothing partial is left behind.
  std::filesystem::create_directories(dir / "taken.pcd" / "inside");
  EXPECT_THROW(WriteCloud(dir / "taken.pcd", test::CloudWithEveryChannel(10, false)), Error);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 0u);
}

// PCL reads our files: an independent check of the layout, the compression and the colour.
class PclReadsOurs : public ::testing::TestWithParam<std::string> {};

TEST_P(PclReadsOurs, Pcd) {
  const PointCloud cloud = test::CloudWithEveryChannel(500, true);
  const auto path = test::ScratchDir() / "for_pcl.pcd";
  CloudWriteOptions options;
  options.pcd_encoding = GetParam();
  WriteCloud(path, cloud, options);
  pcl::PointCloud<pcl::PointXYZI> xyzi;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), xyzi), 0);
  pcl::PointCloud<pcl::PointXYZRGBL> rgbl;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), rgbl), 0);
  ASSERT_EQ(xyzi.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(xyzi[i].getVector3fMap(), cloud.points[i]);
    EXPECT_EQ(xyzi[i].intensity, cloud.intensity[i]);
    EXPECT_EQ(rgbl[i].label, cloud.label[i]);
    EXPECT_EQ(rgbl[i].rgba & 0x00FFFFFFu, cloud.rgb[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, PclReadsOurs,
                         ::testing::Values("binary", "binary_compressed", "ascii"));

TEST(PclReadsOursPly, BinaryLittleEndian) {
  const PointCloud cloud = test::CloudWithEveryChannel(300, false);
  const auto path = test::ScratchDir() / "for_pcl.ply";
  WriteCloud(path, cloud);
  pcl::PointCloud<pcl::PointXYZRGB> rgb;
  pcl::PLYReader reader;
  ASSERT_EQ(reader.read(path.string(), rgb), 0);
  ASSERT_EQ(rgb.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(rgb[i].getVector3fMap(), cloud.points[i]);
    EXPECT_EQ(rgb[i].rgba & 0x00FFFFFFu, cloud.rgb[i]);
  }
}

// We read what PCL writes, including its binary_compressed.
TEST(WeReadPcl, BinaryCompressedFromPcl) {
  pcl::PointCloud<pcl::PointXYZRGBL> pc;
  for (int i = 0; i < 2000; ++i) {
    pcl::PointXYZRGBL p;
    p.x = 0.01f * static_cast<float>(i);
    p.y = -static_cast<float>(i % 17);
    p.z = 3.0f;
    p.rgba = 0xFF000000u | static_cast<std::uint32_t>(i * 977);
    p.label = static_cast<std::uint32_t>(i % 5);
    pc.push_back(p);
  }
  const auto path = test::ScratchDir() / "from_pcl.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path.string(), pc), 0);
  const auto r = ReadCloudFile(path);
  ASSERT_EQ(r.cloud.size(), pc.size());
  for (std::size_t i = 0; i < pc.size(); ++i) {
    EXPECT_EQ(r.cloud.points[i], pc[i].getVector3fMap());
    EXPECT_EQ(r.cloud.rgb[i], pc[i].rgba & 0x00FFFFFFu);
    EXPECT_EQ(r.cloud.label[i], pc[i].label);
  }
}

}  // namespace
}  // namespace landmarker
