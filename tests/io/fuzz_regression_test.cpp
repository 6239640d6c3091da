// Regression tests for inputs found by the libFuzzer targets (tests/fuzz/): each once crashed,
// hung or tripped a sanitizer in an io parser, and must now be refused with an InputError.

#include "landmarker/core/error.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace landmarker {
namespace {

std::string ParseError(const std::string& text) {
  try {
    ParseLandmarksJson(text, "in.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

TEST(FuzzRegression, LandmarkCountsOutsideIntRangeAreRefused) {
  // A double beyond int's range was cast to int (undefined behaviour, UBSan float-cast-overflow).
  const std::string head = R"({"landmarks": [{"class": "pole", "centroid": [0, 0, 0], )";
  EXPECT_NE(ParseError(head + R"("num_points": 1e30}]})").find("'num_points' must be an integer"),
            std::string::npos);
  EXPECT_NE(ParseError(head + R"("num_points": -3}]})").find("num_points"), std::string::npos);
  EXPECT_NE(ParseError(head + R"("num_points": 2.5}]})").find("num_points"), std::string::npos);
  EXPECT_NE(ParseError(head + R"("cluster_id": -1e300}]})").find("'cluster_id' must be"),
            std::string::npos);
  const auto ok = ParseLandmarksJson(head + R"("num_points": 12, "cluster_id": -1}]})", "in.json");
  ASSERT_EQ(ok.landmarks.size(), 1u);
  EXPECT_EQ(ok.landmarks[0].num_points, 12);
  EXPECT_EQ(ok.landmarks[0].cluster_id, -1);
}

TEST(FuzzRegression, EmptyFilesOfEveryFormat) {
  // An empty file mapped to data() == nullptr, and the .bin reader formed nullptr + 4 (UBSan
  // pointer-overflow; tools/sanitize.sh runs this test with UBSan). Now: .bin is a valid empty
  // scan, the formats with a header say what is missing.
  const auto dir = test::ScratchDir();
  for (const std::string format : {"bin", "pcd", "ply", "las", "xyz"}) {
    SCOPED_TRACE(format);
    const auto path = dir / ("empty." + format);
    std::ofstream(path).close();
    CloudReadOptions options;
    options.format = format;
    if (format == "bin" || format == "xyz") {
      const auto result = ReadCloudFile(path, options);
      EXPECT_EQ(result.points_in_file, 0u);
      EXPECT_TRUE(result.cloud.empty());
    } else {
      try {
        ReadCloudFile(path, options);
        ADD_FAILURE() << "an empty ." << format << " was accepted";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::kInput);
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u) << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace landmarker
