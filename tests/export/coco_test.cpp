#include "landmarker/core/error.h"
#include "landmarker/export/coco.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace landmarker {
namespace {

CocoDataset SmallDataset(MaskFormat format) {
  CocoDataset d;
  d.categories = {{1, "pole", "landmark"}, {2, "tree", "landmark"}};
  d.images.push_back({1, "image_02/data/0000000000.png", 20, 10, "drive", 0, "image_02", 123456789});
  BinaryMask m(20, 10);
  for (int y = 1; y < 9; ++y) m.set(4, y);
  m.set(5, 2);
  CocoAnnotation a;
  a.id = 1;
  a.image_id = 1;
  a.category_id = 1;
  a.landmark_id = 7;
  a.distance_m = 12.5;
  SetAnnotationMask(a, m, format);
  d.annotations.push_back(a);
  return d;
}

TEST(Coco, PolygonDatasetRoundTrips) {
  const CocoDataset d = SmallDataset(MaskFormat::kPolygon);
  const CocoDataset back = ParseCoco(CocoToJson(d), "mem");
  ASSERT_EQ(back.annotations.size(), 1u);
  const auto& a = back.annotations[0];
  EXPECT_EQ(a.area, 9);
  EXPECT_EQ(a.bbox.x, 4);
  EXPECT_EQ(a.bbox.w, 2);
  EXPECT_EQ(a.bbox.h, 8);
  EXPECT_EQ(a.landmark_id, 7);
  EXPECT_EQ(AnnotationMask(a, 20, 10).Area(), 9);
  EXPECT_EQ(back.images[0].timestamp_ns, 123456789);
  EXPECT_EQ(back.images[0].camera, "image_02");
}

TEST(Coco, RleDatasetRoundTrips) {
  const CocoDataset d = SmallDataset(MaskFormat::kRle);
  const std::string json = CocoToJson(d);
  EXPECT_THAT(json, ::testing::HasSubstr("\"counts\""));
  const CocoDataset back = ParseCoco(json, "mem");
  EXPECT_EQ(AnnotationMask(back.annotations[0], 20, 10), AnnotationMask(d.annotations[0], 20, 10));
}

TEST(Coco, TopSeenIsWrittenOnlyWhenKnownAndReadBack) {
  CocoDataset d = SmallDataset(MaskFormat::kPolygon);
  d.annotations.push_back(d.annotations[0]);
  d.annotations.push_back(d.annotations[0]);
  d.annotations[1].id = 2;
  d.annotations[1].top_seen = false;
  d.annotations[2].id = 3;
  d.annotations[2].top_seen = true;
  const std::string json = CocoToJson(d);
  const CocoDataset back = ParseCoco(json, "mem");
  ASSERT_EQ(back.annotations.size(), 3u);
  EXPECT_FALSE(back.annotations[0].top_seen.has_value());
  EXPECT_EQ(back.annotations[1].top_seen, std::optional<bool>(false));
  EXPECT_EQ(back.annotations[2].top_seen, std::optional<bool>(true));
  const auto parsed = nlohmann::json::parse(json);
  EXPECT_FALSE(parsed["annotations"][0].contains("top_seen"));
  EXPECT_EQ(parsed["annotations"][1]["top_seen"], false);
}

TEST(Coco, InfoAndLicensesAreAlwaysWritten) {
  const std::string json = CocoToJson(CocoDataset{});
  EXPECT_THAT(json, ::testing::HasSubstr("\"info\""));
  EXPECT_THAT(json, ::testing::HasSubstr("\"licenses\""));
}

TEST(Coco, InconsistentFilesAreRejected) {
  const std::string base = CocoToJson(SmallDataset(MaskFormat::kPolygon));
  auto expect_error = [](const std::string& text, const std::string& what) {
    try {
      ParseCoco(text, "bad.json");
      ADD_FAILURE() << "accepted: " << what;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("bad.json")) << what;
    }
  };
  expect_error("{", "truncated");
  expect_error("[]", "not an object");
  expect_error(R"({"images":[],"annotations":[]})", "no categories");
  std::string unknown_image = base;
  unknown_image.replace(unknown_image.find("\"image_id\":1"), 12, "\"image_id\":9");
  expect_error(unknown_image, "annotation of a missing image");
}

// Found by fuzzing: a coordinate of 1e300 reached the rasteriser and overflowed an int.
TEST(Coco, PolygonCoordinatesOutOfRangeAreRejectedNamingTheAnnotation) {
  const std::string base = CocoToJson(SmallDataset(MaskFormat::kPolygon));
  const auto at = base.find("\"segmentation\":[[") + std::string("\"segmentation\":[[").size();
  // (1e400 never gets here: the JSON parser already rejects it as an overflow.)
  for (const std::string value : {"1e300", "-2e7"}) {
    std::string text = base;
    text.insert(at, value + ",0,");
    try {
      ParseCoco(text, "far.json");
      ADD_FAILURE() << "accepted " << value;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("far.json")) << value;
      EXPECT_THAT(e.what(), ::testing::HasSubstr("annotations[0]")) << value;
      EXPECT_THAT(e.what(), ::testing::HasSubstr("polygon coordinate")) << value;
    }
  }
}

}  // namespace
}  // namespace landmarker
