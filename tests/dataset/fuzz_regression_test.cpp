// Regression tests for inputs that once tripped UBSan or were wrongly accepted in the dataset
// parsers (found by reading the fuzz targets' parsers in tests/fuzz/ and by fuzzing them).

#include "landmarker/core/error.h"
#include "landmarker/dataset/kitti_raw.h"
#include "landmarker/dataset/timestamps.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

namespace landmarker {
namespace {

TEST(FuzzRegression, DateTimesOutsideTheInt64NanosecondRangeAreRefused) {
  // 9999-12-31 is 2.5e20 ns after the epoch: the multiplication overflowed int64.
  EXPECT_FALSE(ParseDateTimeNs("9999-12-31 23:59:59.999999999"));
  EXPECT_FALSE(ParseDateTimeNs("2263-01-01 00:00:00"));
  EXPECT_FALSE(ParseDateTimeNs("0000-01-01 00:00:00"));
  EXPECT_FALSE(ParseTimestamp("9999-01-01 00:00:00", TimestampFormat::kAuto));
  // The last representable years still parse.
  ASSERT_TRUE(ParseDateTimeNs("2262-01-01 00:00:00"));
  EXPECT_GT(*ParseDateTimeNs("2262-01-01 00:00:00"), 9'000'000'000'000'000'000LL);
  ASSERT_TRUE(ParseDateTimeNs("1678-01-01 00:00:00"));
  EXPECT_LT(*ParseDateTimeNs("1678-01-01 00:00:00"), -9'000'000'000'000'000'000LL);
}

TEST(FuzzRegression, SecondsBeyondTheInt64NanosecondRangeAreRefused) {
  // Ten digits of whole seconds (up to 9999999999 s = 1e19 ns) overflowed int64.
  EXPECT_FALSE(ParseSecondsNs("9999999999.5"));
  EXPECT_FALSE(ParseSecondsNs("-9999999999"));
  EXPECT_FALSE(ParseTimestamp("9300000000.0", TimestampFormat::kAuto));
  ASSERT_TRUE(ParseSecondsNs("9000000000.25"));
  EXPECT_EQ(*ParseSecondsNs("9000000000.25"), 9'000'000'000'250'000'000LL);
}

TEST(FuzzRegression, ALoneDotIsNotATimestamp) {
  EXPECT_FALSE(ParseSecondsNs("."));
  EXPECT_FALSE(ParseSecondsNs("-."));
  EXPECT_EQ(*ParseSecondsNs(".5"), 500'000'000);
  EXPECT_EQ(*ParseSecondsNs("5."), 5'000'000'000LL);
}

/// An OXTS line: lat lon alt roll pitch yaw, then 24 zeros.
std::string OxtsLine(const std::string& first_six) {
  std::string line = first_six;
  for (int i = 0; i < 24; ++i) line += " 0";
  return line;
}

TEST(FuzzRegression, OxtsAltitudeAndAnglesAreRangeChecked) {
  EXPECT_NO_THROW(ParseOxtsLine(OxtsLine("49.0 8.4 116.4 0.03 0.01 -2.6"), "oxts.txt"));
  // Finite garbage used to become an infinite ENU position or a meaningless attitude.
  for (const char* bad : {"49.0 8.4 1e300 0 0 0", "49.0 8.4 100 1e20 0 0",
                          "49.0 8.4 100 0 -30 0", "49.0 8.4 100 0 0 1e9"}) {
    try {
      ParseOxtsLine(OxtsLine(bad), "oxts.txt");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInput);
      EXPECT_EQ(std::string(e.what()).rfind("oxts.txt: ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace landmarker
