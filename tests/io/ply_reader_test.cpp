// PLY reader on hand-made files: ascii, big endian, elements before the vertex element (with
// list properties) that must be skipped, list properties inside the vertex element, colour.
#include "io_test_helpers.h"

namespace landmarker {
namespace {

using test::Put;

TEST(PlyReader, AsciiWithFacesBeforeVerticesAndColour) {
  const auto path = test::ScratchDir() / "ascii.ply";
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nobj_info nothing\r\n"
      "element face 2\r\nproperty list uchar int vertex_indices\r\nproperty uchar flags\r\n"
      "element vertex 3\r\nproperty double x\r\nproperty double y\r\nproperty float z\r\n"
      "property uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\nproperty ushort "
      "laser_number\r\n"
      "property float nx\r\nelement edge 1\r\nproperty int a\r\nend_header\r\n"
      "3 0 1 2 9\r\n4 0 1 2 0\r\n7\r\n"  // two faces (the second spread over two lines)
      "1.25 -2 3 255 128 0 5 0.5\r\n"
      "4 5 6 1 2 3 6 -0.5\r\n"
      "-7.5 8e-2 9 0 0 255 7 1\r\n"
      "17\r\n";
  const auto r = ReadCloudFile(test::WriteBytes(path, text));
  EXPECT_EQ(r.encoding, "ascii");
  ASSERT_EQ(r.cloud.size(), 3u);
  EXPECT_EQ(r.cloud.points[0], Eigen::Vector3f(1.25f, -2, 3));
  EXPECT_EQ(r.cloud.points[2], Eigen::Vector3f(-7.5f, 0.08f, 9));
  EXPECT_EQ(r.cloud.rgb, (std::vector<std::uint32_t>{0xFF8000u, 0x010203u, 0x0000FFu}));
  EXPECT_EQ(r.cloud.ring, (std::vector<std::uint16_t>{5, 6, 7}));
  ASSERT_EQ(r.cloud.extra.size(), 1u);
  EXPECT_EQ(r.cloud.extra[0].name, "nx");
  EXPECT_EQ(r.cloud.extra[0].values, (std::vector<float>{0.5f, -0.5f, 1.0f}));
  ASSERT_EQ(r.fields.size(), 8u);
  EXPECT_EQ(r.fields[0].type, 'F');
  EXPECT_EQ(r.fields[0].size, 8);
}

TEST(PlyReader, BigEndianBinary) {
  const auto path = test::ScratchDir() / "big.ply";
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nproperty short intensity\nproperty uint label\nproperty double "
      "time\nend_header\n";
  const float xyz[2][3] = {{1.5f, -2.5f, 1e-3f}, {-100.0f, 200.25f, 3.0f}};
  const std::int16_t intensity[2] = {-7, 300};
  const std::uint32_t label[2] = {0xDEADBEEFu, 40};
  const double time[2] = {0.125, 1e9 + 0.5};
  for (int i = 0; i < 2; ++i) {
    for (float v : xyz[i]) Put(bytes, v, /*big=*/true);
    Put(bytes, intensity[i], true);
    Put(bytes, label[i], true);
    Put(bytes, time[i], true);
  }
  const auto r = ReadCloudFile(test::WriteBytes(path, bytes));
  EXPECT_EQ(r.encoding, "binary_big_endian");
  ASSERT_EQ(r.cloud.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.cloud.points[i], Eigen::Vector3f(xyz[i][0], xyz[i][1], xyz[i][2]));
    EXPECT_EQ(r.cloud.intensity[i], static_cast<float>(intensity[i]));
    EXPECT_EQ(r.cloud.label[i], label[i]);
    EXPECT_EQ(r.cloud.time[i], time[i]);
  }
}

TEST(PlyReader, LittleEndianWithListsInsideAndBeforeTheVertexElement) {
  const auto path = test::ScratchDir() / "lists.ply";
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\ncomment landmarker origin 500000 4000000.5 0\n"
      "element camera 1\nproperty list ushort float params\nproperty uchar id\n"
      "element vertex 2\nproperty float x\nproperty list uchar uint neighbours\nproperty float y\n"
      "property float z\nproperty float intensity\nend_header\n";
  Put(bytes, std::uint16_t{3});
  for (float v : {1.0f, 2.0f, 3.0f}) Put(bytes, v);
  Put(bytes, std::uint8_t{9});
  // vertex 0: x, 2 neighbours, y z intensity
  Put(bytes, 1.0f);
  Put(bytes, std::uint8_t{2});
  Put(bytes, std::uint32_t{1});
  Put(bytes, std::uint32_t{5});
  for (float v : {2.0f, 3.0f, 0.25f}) Put(bytes, v);
  // vertex 1: no neighbours
  Put(bytes, -4.0f);
  Put(bytes, std::uint8_t{0});
  for (float v : {5.0f, -6.0f, 0.75f}) Put(bytes, v);
  const auto r = ReadCloudFile(test::WriteBytes(path, bytes));
  ASSERT_EQ(r.cloud.size(), 2u);
  EXPECT_EQ(r.cloud.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(r.cloud.points[1], Eigen::Vector3f(-4, 5, -6));
  EXPECT_EQ(r.cloud.intensity, (std::vector<float>{0.25f, 0.75f}));
  EXPECT_EQ(r.cloud.origin, Eigen::Vector3d(500000, 4000000.5, 0));
  EXPECT_TRUE(r.cloud.extra.empty());
  ASSERT_EQ(r.fields.size(), 5u);
  EXPECT_TRUE(r.fields[1].list);
}

TEST(PlyReader, SixteenBitColourIsReducedToEightBits) {
  const auto path = test::ScratchDir() / "rgb16.ply";
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "property ushort red\nproperty ushort green\nproperty ushort blue\nend_header\n"
      "0 0 0 65535 32768 0\n1 1 1 256 512 1024\n";
  const auto r = ReadCloudFile(test::WriteBytes(path, text));
  EXPECT_EQ(r.cloud.rgb, (std::vector<std::uint32_t>{0xFF8000u, 0x010204u}));
}

}  // namespace
}  // namespace landmarker
