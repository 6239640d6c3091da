// Overlay text placement: each text just above its box when that is free, otherwise stacked
// away from the others, never over the legend, always inside the image.
#include "landmarker/export/label_placement.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

bool Overlap(const PixelBox& a, const PixelBox& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

bool Inside(const PixelBox& t, int width, int height) {
  return t.x >= 0 && t.y >= 0 && t.x + t.w <= width && t.y + t.h <= height;
}

TEST(LabelPlacement, ALoneTextSitsJustAboveItsBox) {
  const auto spots = PlaceLabels({{{300, 100, 20, 60}, 80, 14}}, 1242, 375, {});
  ASSERT_EQ(spots.size(), 1u);
  EXPECT_EQ(spots[0].x, 300);
  EXPECT_EQ(spots[0].y + spots[0].h, 100 - 2);
  EXPECT_EQ(spots[0].w, 80);
  EXPECT_EQ(spots[0].h, 14);
}

TEST(LabelPlacement, ABoxAtTheTopEdgeGetsItsTextBelow) {
  const auto spots = PlaceLabels({{{300, 5, 20, 60}, 80, 14}}, 1242, 375, {});
  EXPECT_EQ(spots[0].y, 5 + 60 + 2);
}

TEST(LabelPlacement, TextsOfBoxesInOnePlaceStackWithoutOverlap) {
  // Far landmarks crowd the middle of a street image: ten boxes nearly on top of each other.
  std::vector<LabelRequest> requests;
  for (int i = 0; i < 10; ++i) requests.push_back({{600 + 3 * i, 150, 8, 30}, 90, 14});
  const auto spots = PlaceLabels(requests, 1242, 375, {});
  ASSERT_EQ(spots.size(), requests.size());
  EXPECT_EQ(spots[0].y + spots[0].h, 148);  // the first keeps the place above its box
  for (std::size_t i = 0; i < spots.size(); ++i) {
    EXPECT_TRUE(Inside(spots[i], 1242, 375)) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(Overlap(spots[i], spots[j])) << i << " " << j;
  }
  EXPECT_LT(spots[1].y, spots[0].y);  // the second goes up one line
}

TEST(LabelPlacement, TheLegendIsKeptFree) {
  const PixelBox legend{0, 0, 190, 56};
  const auto spots = PlaceLabels({{{20, 70, 10, 40}, 80, 14}}, 1242, 375, {legend});
  EXPECT_FALSE(Overlap(spots[0], legend));
  EXPECT_EQ(spots[0].y, 70 + 40 + 2);  // above would run into the legend
}

TEST(LabelPlacement, TextsStayInsideTheImage) {
  const auto spots = PlaceLabels({{{1230, 100, 12, 40}, 90, 14}, {{-5, 200, 12, 40}, 90, 14}}, 1242, 375, {});
  EXPECT_TRUE(Inside(spots[0], 1242, 375));
  EXPECT_EQ(spots[0].x, 1242 - 90);
  EXPECT_EQ(spots[1].x, 0);
}

TEST(LabelPlacement, WithNoFreeSpotATextFallsBackAboveItsBox) {
  // An image one text high has room for one text only.
  const auto spots = PlaceLabels({{{10, 20, 10, 4}, 50, 14}, {{10, 20, 10, 4}, 50, 14}}, 200, 16, {});
  EXPECT_EQ(spots[1].x, 10);
  EXPECT_TRUE(Inside(spots[1], 200, 16));
}

}  // namespace
}  // namespace landmarker
