// PCD reader on hand-made files with known contents: every encoding, odd field orders, types
// and counts, padding, organised clouds, NaN points, large coordinates and the origin comment.
#include "io_test_helpers.h"

#include <gmock/gmock.h>

#include <cmath>
#include <limits>

namespace landmarker {
namespace {

using test::Put;
using ::testing::HasSubstr;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::string Header(const std::string& fields, const std::string& sizes, const std::string& types,
                   const std::string& counts, int width, int height, const std::string& data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
         sizes + "\nTYPE " + types + "\nCOUNT " + counts + "\nWIDTH " + std::to_string(width) +
         "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(width * height) + "\nDATA " + data + "\n";
}

// An odd layout: x y z not first, doubles, a U1 intensity, a COUNT 3 field, padding, an
// integer time in nanoseconds, packed rgb.
const char* kFields = "intensity x y z rgb label normal _ t";
const char* kSizes = "1 8 8 8 4 4 4 2 4";
const char* kTypes = "U F F F F U F U U";
const char* kCounts = "1 1 1 1 1 1 3 1 1";

struct OddPoint {
  std::uint8_t intensity;
  double x, y, z;
  std::uint32_t rgb;
  std::uint32_t label;
  float normal[3];
  std::uint32_t t_ns;
};

const OddPoint kOdd[] = {
    {200, 1.5, -2.25, 3.125, 0xFF0000u, 7, {0.1f, 0.2f, 0.3f}, 1000000000u},
    {3, -100.0, 0.0, 1e-3, 0x00FF80u, 4000000000u, {-1.0f, 0.0f, 1.0f}, 250u},
};

std::string OddRecord(const OddPoint& p) {
  std::string r;
  Put(r, p.intensity);
  Put(r, p.x);
  Put(r, p.y);
  Put(r, p.z);
  Put(r, p.rgb);  // the bits of the float-typed rgb field
  Put(r, p.label);
  for (float n : p.normal) Put(r, n);
  Put(r, std::uint16_t{0xBEEF});  // padding
  Put(r, p.t_ns);
  return r;
}

void ExpectOddCloud(const CloudReadResult& r) {
  const PointCloud& c = r.cloud;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(r.points_in_file, 2u);
  EXPECT_EQ(r.invalid_points, 0u);
  ASSERT_EQ(r.fields.size(), 9u);
  EXPECT_EQ(r.fields[6].name, "normal");
  EXPECT_EQ(r.fields[6].count, 3);
  EXPECT_EQ(r.fields[0].type, 'U');
  EXPECT_EQ(r.fields[0].size, 1);
  for (std::size_t i = 0; i < 2; ++i) {
    const OddPoint& p = kOdd[i];
    EXPECT_EQ(c.points[i], Eigen::Vector3d(p.x, p.y, p.z).cast<float>());
    EXPECT_EQ(c.intensity[i], static_cast<float>(p.intensity));
    EXPECT_EQ(c.rgb[i], p.rgb);
    EXPECT_EQ(c.label[i], p.label);
    EXPECT_DOUBLE_EQ(c.time[i], p.t_ns * 1e-9);
  }
  ASSERT_EQ(c.extra.size(), 3u);  // normal_0..2; the padding is dropped
  EXPECT_EQ(c.extra[0].name, "normal_0");
  EXPECT_EQ(c.extra[2].name, "normal_2");
  EXPECT_EQ(c.extra[1].values[0], 0.2f);
  EXPECT_EQ(c.extra[2].values[1], 1.0f);
  EXPECT_FALSE(c.has_ring());
  EXPECT_EQ(c.origin, Eigen::Vector3d::Zero());
  EXPECT_FALSE(r.shifted);
}

TEST(PcdReader, AsciiOddLayout) {
  const auto path = test::ScratchDir() / "odd_ascii.pcd";
  std::string text = Header(kFields, kSizes, kTypes, kCounts, 2, 1, "ascii");
  text += "200 1.5 -2.25 3.125 16711680 7 0.1 0.2 0.3 0 1000000000\n";
  text += "\n";  // blank lines in the body are allowed
  text += "3\t-100 0 0.001 65408 4000000000 -1 0 1 48879 250\r\n";
  const auto r = ReadCloudFile(test::WriteBytes(path, text));
  EXPECT_EQ(r.encoding, "ascii");
  ExpectOddCloud(r);
}

TEST(PcdReader, BinaryOddLayout) {
  const auto path = test::ScratchDir() / "odd_binary.pcd";
  std::string bytes = Header(kFields, kSizes, kTypes, kCounts, 2, 1, "binary");
  for (const auto& p : kOdd) bytes += OddRecord(p);
  const auto r = ReadCloudFile(test::WriteBytes(path, bytes));
  EXPECT_EQ(r.encoding, "binary");
  ExpectOddCloud(r);
}

/// LZF made of literal runs only (control byte = length - 1): valid and easy to write by hand.
std::string LiteralLzf(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
    out += static_cast<char>(n - 1);
    out += raw.substr(i, n);
  }
  return out;
}

std::string OddFieldMajor() {
  // binary_compressed stores each field for all points, field after field.
  std::string raw;
  for (const auto& p : kOdd) Put(raw, p.intensity);
  for (const auto& p : kOdd) Put(raw, p.x);
  for (const auto& p : kOdd) Put(raw, p.y);
  for (const auto& p : kOdd) Put(raw, p.z);
  for (const auto& p : kOdd) Put(raw, p.rgb);
  for (const auto& p : kOdd) Put(raw, p.label);
  for (const auto& p : kOdd) {
    for (float n : p.normal) Put(raw, n);
  }
  for (std::size_t i = 0; i < 2; ++i) Put(raw, std::uint16_t{0});
  for (const auto& p : kOdd) Put(raw, p.t_ns);
  return raw;
}

TEST(PcdReader, BinaryCompressedOddLayout) {
  const auto path = test::ScratchDir() / "odd_compressed.pcd";
  const std::string raw = OddFieldMajor();
  const std::string packed = LiteralLzf(raw);
  std::string bytes = Header(kFields, kSizes, kTypes, kCounts, 2, 1, "binary_compressed");
  Put(bytes, static_cast<std::uint32_t>(packed.size()));
  Put(bytes, static_cast<std::uint32_t>(raw.size()));
  bytes += packed;
  const auto r = ReadCloudFile(test::WriteBytes(path, bytes));
  EXPECT_EQ(r.encoding, "binary_compressed");
  ExpectOddCloud(r);
}

TEST(PcdReader, OrganisedCloudDropsNaNPointsRowMajor) {
  const auto path = test::ScratchDir() / "organised.pcd";
  std::string bytes = Header("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 3, 2, "binary");
  const float values[6][4] = {{0, 0, 0, 1},
                              {kNaN, kNaN, kNaN, 2},
                              {1, 2, 3, 3},
                              {4, 5, 6, 4},
                              {7, std::numeric_limits<float>::infinity(), 8, 5},
                              {9, 10, 11, 6}};
  for (const auto& p : values) {
    for (float v : p) Put(bytes, v);
  }
  const auto r = ReadCloudFile(test::WriteBytes(path, bytes));
  EXPECT_EQ(r.width, 3u);
  EXPECT_EQ(r.height, 2u);
  EXPECT_EQ(r.points_in_file, 6u);
  EXPECT_EQ(r.invalid_points, 2u);
  ASSERT_EQ(r.cloud.size(), 4u);
  EXPECT_EQ(r.cloud.intensity, (std::vector<float>{1, 3, 4, 6}));
  EXPECT_EQ(r.cloud.points[3], Eigen::Vector3f(9, 10, 11));
  EXPECT_EQ(r.bounds_min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(r.bounds_max, Eigen::Vector3d(9, 10, 11));
}

TEST(PcdReader, LargeDoubleCoordinatesAreShiftedInDouble) {
  const auto path = test::ScratchDir() / "utm.pcd";
  std::string bytes = Header("x y z", "8 8 8", "F F F", "1 1 1", 3, 1, "binary");
  const double pts[3][3] = {{512345.678, 5403210.123, 101.5},
                            {512355.679, 5403220.124, 103.5},
                            {512350.001, 5403215.002, 102.0}};
  for (const auto& p : pts) {
    for (double v : p) Put(bytes, v);
  }
  const auto r = ReadCloudFile(test::WriteBytes(path, bytes));
  ASSERT_EQ(r.cloud.size(), 3u);
  EXPECT_TRUE(r.shifted);
  // The rounded centre of the bounding box, computed in double.
  const Eigen::Vector3d centre(std::round((512345.678 + 512355.679) / 2),
                               std::round((5403210.123 + 5403220.124) / 2), std::round(102.5));
  EXPECT_EQ(r.cloud.origin, centre);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d world(pts[i][0], pts[i][1], pts[i][2]);
    EXPECT_EQ(r.cloud.points[static_cast<std::size_t>(i)], (world - centre).cast<float>());
    // Millimetres survive (they would not in float32 world coordinates).
    EXPECT_NEAR(
        (r.cloud.origin + r.cloud.points[static_cast<std::size_t>(i)].cast<double>() - world)
            .norm(),
        0, 1e-5);
  }
  EXPECT_EQ(r.bounds_min, Eigen::Vector3d(512345.678, 5403210.123, 101.5));
  EXPECT_EQ(r.bounds_max, Eigen::Vector3d(512355.679, 5403220.124, 103.5));
}

TEST(PcdReader, SmallCoordinatesAreNotShiftedAndThresholdIsConfigurable) {
  const auto path = test::ScratchDir() / "small.pcd";
  std::string bytes = Header("x y z", "4 4 4", "F F F", "1 1 1", 2, 1, "binary");
  for (float v : {100.0f, 200.0f, 3.0f, 110.0f, 220.0f, 5.0f}) Put(bytes, v);
  test::WriteBytes(path, bytes);
  EXPECT_FALSE(ReadCloudFile(path).shifted);
  CloudReadOptions options;
  options.shift_threshold = 150.0;
  const auto r = ReadCloudFile(path, options);
  EXPECT_TRUE(r.shifted);
  EXPECT_EQ(r.cloud.origin, Eigen::Vector3d(105, 210, 4));
  EXPECT_EQ(r.cloud.points[1], Eigen::Vector3f(5, 10, 1));
}

TEST(PcdReader, OriginCommentIsRestored) {
  const auto path = test::ScratchDir() / "origin.pcd";
  std::string text =
      "# .PCD v0.7 - Point Cloud Data file format\n# landmarker origin 691234.125 5336789.5 -12\n"
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1.5 2.5 -3.5\n";
  const auto r = ReadCloudFile(test::WriteBytes(path, text));
  EXPECT_EQ(r.cloud.origin, Eigen::Vector3d(691234.125, 5336789.5, -12));
  EXPECT_FALSE(r.shifted);
  EXPECT_EQ(r.cloud.points[0], Eigen::Vector3f(1.5f, 2.5f, -3.5f));
  EXPECT_EQ(r.bounds_min, Eigen::Vector3d(691235.625, 5336792.0, -15.5));
}

TEST(PcdReader, AsciiNanPointsAreDroppedAndCounted) {
  const auto path = test::ScratchDir() / "nan_ascii.pcd";
  const auto r = ReadCloudFile(
      test::WriteBytes(path, Header("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, "ascii") +
                                 "nan nan nan\n1 2 3\n4 -inf 6\n"));
  EXPECT_EQ(r.invalid_points, 2u);
  ASSERT_EQ(r.cloud.size(), 1u);
  EXPECT_EQ(r.cloud.points[0], Eigen::Vector3f(1, 2, 3));
}

TEST(PcdReader, OptionalKeywordsMayBeMissing) {
  // No VERSION, COUNT, HEIGHT, VIEWPOINT or POINTS (old files): defaults 1 and WIDTH x HEIGHT.
  const auto path = test::ScratchDir() / "minimal.pcd";
  const auto r = ReadCloudFile(test::WriteBytes(
      path, "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nDATA ascii\n1 2 3\n4 5 6\n"));
  ASSERT_EQ(r.cloud.size(), 2u);
  EXPECT_EQ(r.cloud.points[1], Eigen::Vector3f(4, 5, 6));
}

TEST(PcdReader, ZeroPointsIsAnEmptyCloudNotAnError) {
  const auto dir = test::ScratchDir();
  for (const std::string data : {"ascii", "binary"}) {
    const auto path = dir / ("empty_" + data + ".pcd");
    const auto r = ReadCloudFile(
        test::WriteBytes(path, Header("x y z", "4 4 4", "F F F", "1 1 1", 0, 1, data)));
    EXPECT_TRUE(r.cloud.empty());
    EXPECT_EQ(r.points_in_file, 0u);
  }
  std::string bytes = Header("x y z", "4 4 4", "F F F", "1 1 1", 0, 1, "binary_compressed");
  Put(bytes, std::uint32_t{0});
  Put(bytes, std::uint32_t{0});
  EXPECT_TRUE(ReadCloudFile(test::WriteBytes(dir / "empty_c.pcd", bytes)).cloud.empty());
}

TEST(PcdReader, SecondIntensityFieldBecomesAnExtra) {
  const auto path = test::ScratchDir() / "two_intensity.pcd";
  const auto r =
      ReadCloudFile(test::WriteBytes(path, Header("x y z intensity intensity", "4 4 4 4 4",
                                                  "F F F F F", "1 1 1 1 1", 1, 1, "ascii") +
                                               "0 0 0 5 6\n"));
  EXPECT_EQ(r.cloud.intensity, std::vector<float>{5});
  ASSERT_EQ(r.cloud.extra.size(), 1u);
  EXPECT_EQ(r.cloud.extra[0].name, "intensity_2");
  EXPECT_EQ(r.cloud.extra[0].values, std::vector<float>{6});
}

TEST(PcdReader, FloatTimestampAndRingChannels) {
  const auto path = test::ScratchDir() / "ring_time.pcd";
  std::string bytes = Header("x y z intensity ring timestamp", "4 4 4 4 2 8", "F F F F U F",
                             "1 1 1 1 1 1", 1, 1, "binary");
  for (float v : {1.0f, 2.0f, 3.0f, 42.0f}) Put(bytes, v);
  Put(bytes, std::uint16_t{31});
  Put(bytes, 1635236489.468123456);
  const auto r = ReadCloudFile(test::WriteBytes(path, bytes));
  EXPECT_EQ(r.cloud.ring, std::vector<std::uint16_t>{31});
  EXPECT_EQ(r.cloud.time, std::vector<double>{1635236489.468123456});
  EXPECT_EQ(r.cloud.intensity, std::vector<float>{42});
}

}  // namespace
}  // namespace landmarker
