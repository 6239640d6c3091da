#include "landmarker/dataset/timestamps.h"
#include "landmarker/core/error.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <ctime>
#include <fstream>

namespace landmarker {
namespace {

// Seconds since the epoch from the C library (an independent calendar implementation).
std::int64_t TimeGm(int year, int month, int day, int hour, int minute, int second) {
  std::tm tm{};
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  tm.tm_hour = hour;
  tm.tm_min = minute;
  tm.tm_sec = second;
  return static_cast<std::int64_t>(timegm(&tm));
}

TEST(Timestamps, ParsesKittiDateTimeWithNanoseconds) {
  const auto ns = ParseDateTimeNs("2011-09-26 13:02:25.967790592");
  ASSERT_TRUE(ns);
  EXPECT_EQ(*ns, TimeGm(2011, 9, 26, 13, 2, 25) * 1'000'000'000 + 967790592);
  // Two stamps 1 ns apart stay 1 ns apart (a double would merge them).
  EXPECT_EQ(*ParseDateTimeNs("2011-09-26 13:02:25.967790593") - *ns, 1);
}

TEST(Timestamps, ShortFractionsArePaddedAndLeapDaysCount) {
  EXPECT_EQ(*ParseDateTimeNs("2011-09-26 13:02:25.5"),
            TimeGm(2011, 9, 26, 13, 2, 25) * 1'000'000'000 + 500'000'000);
  EXPECT_EQ(*ParseDateTimeNs("2012-03-01 00:00:00"), TimeGm(2012, 3, 1, 0, 0, 0) * 1'000'000'000);
  EXPECT_EQ(*ParseDateTimeNs("1970-01-01 00:00:00.000000001"), 1);
  EXPECT_EQ(*ParseDateTimeNs("  2000-02-29 23:59:59.999999999  \r"),
            TimeGm(2000, 2, 29, 23, 59, 59) * 1'000'000'000 + 999'999'999);
}

TEST(Timestamps, RejectsMalformedDateTimes) {
  EXPECT_FALSE(ParseDateTimeNs(""));
  EXPECT_FALSE(ParseDateTimeNs("2011-09-26"));
  EXPECT_FALSE(ParseDateTimeNs("2011-13-26 13:02:25.1"));
  EXPECT_FALSE(ParseDateTimeNs("2011-09-26 13:02:25,1"));
  EXPECT_FALSE(ParseDateTimeNs("2011-09-26 13:02:25.12a"));
  EXPECT_FALSE(ParseDateTimeNs("2011/09/26 13:02:25"));
}

TEST(Timestamps, SecondsAndNanoseconds) {
  EXPECT_EQ(*ParseSecondsNs("1.036781e-01"), 103678100);
  EXPECT_EQ(*ParseSecondsNs("1532402927.647951"), 1532402927647951000);
  EXPECT_EQ(*ParseSecondsNs("0.000000001"), 1);
  EXPECT_EQ(*ParseSecondsNs("-0.5"), -500000000);
  EXPECT_FALSE(ParseSecondsNs("abc"));
  EXPECT_EQ(*ParseNanoseconds("1532402927647951000"), 1532402927647951000);
  EXPECT_FALSE(ParseNanoseconds("12.5"));
  EXPECT_EQ(*ParseTimestamp("12.5", TimestampFormat::kAuto), 12'500'000'000);
  EXPECT_EQ(*ParseTimestamp("125", TimestampFormat::kAuto), 125);
}

TEST(Timestamps, FormatRoundTrips) {
  const std::int64_t ns = *ParseDateTimeNs("2011-09-26 13:02:25.967790592");
  EXPECT_EQ(FormatTimestamp(ns), "2011-09-26 13:02:25.967790592");
  EXPECT_EQ(*ParseDateTimeNs(FormatTimestamp(-1)), -1);
}

TEST(Timestamps, FileErrorsNameTheLine) {
  const auto dir = test::ScratchDir();
  std::ofstream(dir / "t.txt") << "2011-09-26 13:02:25.9\n2011-09-26 13:02:26.0\nnonsense\n";
  try {
    ReadTimestampFile(dir / "t.txt");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("t.txt: line 3"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "ok.txt") << "2011-09-26 13:02:25.9\n\n\n";
  EXPECT_EQ(ReadTimestampFile(dir / "ok.txt").size(), 1u);
  EXPECT_THROW(ReadTimestampFile(dir / "absent.txt"), Error);
}

TEST(Timestamps, RealKittiStreamsParseAndIncrease) {
  LANDMARKER_REQUIRE_DATA(drive, "kitti_raw/2011_09_26/2011_09_26_drive_0001_sync");
  for (const char* stream :
       {"velodyne_points/timestamps.txt", "velodyne_points/timestamps_start.txt",
        "velodyne_points/timestamps_end.txt", "oxts/timestamps.txt", "image_00/timestamps.txt",
        "image_02/timestamps.txt"}) {
    const auto stamps = ReadTimestampFile(drive / stream, TimestampFormat::kDateTime);
    ASSERT_EQ(stamps.size(), 108u) << stream;
    for (std::size_t i = 1; i < stamps.size(); ++i) {
      const std::int64_t dt = stamps[i] - stamps[i - 1];
      EXPECT_GT(dt, 80'000'000) << stream << " line " << i;
      EXPECT_LT(dt, 120'000'000) << stream << " line " << i;
    }
  }
  const auto velo = ReadTimestampFile(drive / "velodyne_points/timestamps.txt");
  EXPECT_EQ(FormatTimestamp(velo[0]), "2011-09-26 13:02:25.951199337");
}

}  // namespace
}  // namespace landmarker
