// LAS reader on hand-made files: 1.2 point format 1 (behind a VLR), 1.4 formats 6 and 7 with a
// large offset (world coordinates in double, then the local shift) and 16-bit colour.
#include "io_test_helpers.h"

#include <cmath>

namespace landmarker {
namespace {

using test::LasFile;
using test::LasSpec;
using test::Put;

TEST(LasReader, Version12PointFormat1) {
  LasSpec spec;
  spec.offset[0] = 1000.0;
  spec.legacy_count = 2;
  spec.vlr = std::string(54 + 10, 'v');  // a VLR header and 10 bytes of payload to skip
  std::string records;
  const std::int32_t xyz[2][3] = {{12345, -200, 7}, {-1, 0, 99999}};
  const std::uint16_t intensity[2] = {1000, 65535};
  const std::uint8_t class_byte[2] = {0x22, 0x06};  // class 2 with the synthetic flag; class 6
  const double gps[2] = {123456.789, 123456.790};
  for (int i = 0; i < 2; ++i) {
    for (std::int32_t v : xyz[i]) Put(records, v);
    Put(records, intensity[i]);
    Put(records, std::uint8_t{0x09});  // return bits
    Put(records, class_byte[i]);
    Put(records, std::int8_t{-5});    // scan angle
    Put(records, std::uint8_t{0});    // user data
    Put(records, std::uint16_t{17});  // point source
    Put(records, gps[i]);
  }
  const auto path = test::WriteBytes(test::ScratchDir() / "f1.las", LasFile(spec, records));
  const auto r = ReadCloudFile(path);
  EXPECT_EQ(r.format, CloudFormat::kLas);
  EXPECT_EQ(r.encoding, "LAS 1.2 point format 1");
  ASSERT_EQ(r.cloud.size(), 2u);
  EXPECT_EQ(r.cloud.points[0],
            Eigen::Vector3d(12345 * 0.01 + 1000.0, -200 * 0.01, 7 * 0.01).cast<float>());
  EXPECT_EQ(r.cloud.points[1],
            Eigen::Vector3d(-1 * 0.01 + 1000.0, 0.0, 99999 * 0.01).cast<float>());
  EXPECT_EQ(r.cloud.intensity, (std::vector<float>{1000, 65535}));
  EXPECT_EQ(r.cloud.label, (std::vector<std::uint32_t>{2, 6}));
  EXPECT_EQ(r.cloud.time, (std::vector<double>{gps[0], gps[1]}));
  EXPECT_FALSE(r.cloud.has_rgb());
  EXPECT_FALSE(r.shifted);
}

std::string Format6Record(std::int32_t x, std::int32_t y, std::int32_t z, std::uint16_t intensity,
                          std::uint8_t cls, double gps) {
  std::string r;
  Put(r, x);
  Put(r, y);
  Put(r, z);
  Put(r, intensity);
  Put(r, std::uint8_t{0x11});  // return number / count
  Put(r, std::uint8_t{0x00});  // flags, scanner channel
  Put(r, cls);                 // full 8-bit class in 1.4 formats
  Put(r, std::uint8_t{0});     // user data
  Put(r, std::int16_t{100});   // scan angle
  Put(r, std::uint16_t{3});    // point source
  Put(r, gps);
  return r;
}

TEST(LasReader, Version14Format6LargeOffsetIsShiftedFromDoubleWorldCoordinates) {
  LasSpec spec;
  spec.minor = 4;
  spec.format = 6;
  spec.record_length = 30;
  spec.scale[0] = spec.scale[1] = spec.scale[2] = 0.001;
  spec.offset[0] = 500000.0;
  spec.offset[1] = 5400000.0;
  spec.offset[2] = 0.0;
  spec.legacy_count = 0;  // 1.4 files may leave the legacy count at 0
  spec.count64 = 3;
  const std::int32_t xyz[3][3] = {
      {1234567, 7654321, 100000}, {1234568, 7654322, 100001}, {1230000, 7650000, 50000}};
  std::string records;
  for (int i = 0; i < 3; ++i) {
    records += Format6Record(xyz[i][0], xyz[i][1], xyz[i][2], 7, static_cast<std::uint8_t>(64 + i),
                             1e9 + i);
  }
  const auto r =
      ReadCloudFile(test::WriteBytes(test::ScratchDir() / "f6.las", LasFile(spec, records)));
  ASSERT_EQ(r.cloud.size(), 3u);
  EXPECT_TRUE(r.shifted);
  Eigen::Vector3d world[3];
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) world[i][k] = xyz[i][k] * 0.001 + spec.offset[k];
    lo = lo.cwiseMin(world[i]);
    hi = hi.cwiseMax(world[i]);
  }
  const Eigen::Vector3d origin = ((lo + hi) / 2).array().round().matrix();
  EXPECT_EQ(r.cloud.origin, origin);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.cloud.points[static_cast<std::size_t>(i)], (world[i] - origin).cast<float>());
  }
  // A millimetre step between points 0 and 1 survives (float32 world coordinates lose it).
  const Eigen::Vector3f step = r.cloud.points[1] - r.cloud.points[0];
  EXPECT_NEAR(step.x(), 0.001f, 1e-5f);
  EXPECT_EQ(r.bounds_min, lo);
  EXPECT_EQ(r.bounds_max, hi);
  EXPECT_EQ(r.cloud.label, (std::vector<std::uint32_t>{64, 65, 66}));
  EXPECT_EQ(r.cloud.time[2], 1e9 + 2);
  EXPECT_EQ(r.points_in_file, 3u);
}

TEST(LasReader, Version14Format7SixteenBitColour) {
  LasSpec spec;
  spec.minor = 4;
  spec.format = 7;
  spec.record_length = 36 + 4;  // 4 extra bytes per record must be stepped over
  spec.legacy_count = 2;
  spec.count64 = 2;
  std::string records;
  const std::uint16_t rgb[2][3] = {{65535, 32768, 0}, {256, 512, 1024}};
  for (int i = 0; i < 2; ++i) {
    records += Format6Record(100 * i, 200 * i, 300 * i, 1, 2, 0.5 * i);
    for (std::uint16_t c : rgb[i]) Put(records, c);
    records += "XXXX";
  }
  const auto r =
      ReadCloudFile(test::WriteBytes(test::ScratchDir() / "f7.las", LasFile(spec, records)));
  ASSERT_EQ(r.cloud.size(), 2u);
  EXPECT_EQ(r.cloud.points[1], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(r.cloud.rgb, (std::vector<std::uint32_t>{0xFF8000u, 0x010204u}));
  EXPECT_EQ(r.encoding, "LAS 1.4 point format 7");
}

TEST(LasReader, ContradictingPointCountsAreAnError) {
  LasSpec spec;
  spec.minor = 4;
  spec.format = 6;
  spec.record_length = 30;
  spec.legacy_count = 1;
  spec.count64 = 2;
  const std::string records = Format6Record(0, 0, 0, 0, 0, 0) + Format6Record(1, 1, 1, 0, 0, 0);
  const auto path = test::WriteBytes(test::ScratchDir() / "counts.las", LasFile(spec, records));
  EXPECT_NE(test::ReadError(path).find("contradicts"), std::string::npos);
}

}  // namespace
}  // namespace landmarker
