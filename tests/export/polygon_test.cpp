#include "landmarker/export/polygon.h"
#include "pycoco_raster.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace landmarker {
namespace {

BinaryMask Draw(int w, int h, const std::vector<std::string>& rows) {
  BinaryMask m(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) m.set(x, y, rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '#');
  }
  return m;
}

TEST(Polygon, RectangleIsFourCorners) {
  BinaryMask m(10, 8);
  for (int y = 2; y < 5; ++y) {
    for (int x = 3; x < 7; ++x) m.set(x, y);
  }
  const Polygons p = MaskToPolygons(m);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], (std::vector<double>{3, 2, 7, 2, 7, 5, 3, 5}));
  EXPECT_EQ(PolygonsToMask(p, 10, 8), m);
}

TEST(Polygon, HoleIsKeptByTheBridge) {
  const BinaryMask m = Draw(5, 5, {"#####", "#...#", "#...#", "#####", "....."});
  const Polygons p = MaskToPolygons(m);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(PolygonsToMask(p, 5, 5), m);
  EXPECT_EQ(test::PycocoRasterizeAll(p, 5, 5), m);
}

TEST(Polygon, DiagonalPixelsAreOneComponent) {
  const BinaryMask m = Draw(3, 3, {"#..", ".#.", "..#"});
  const Polygons p = MaskToPolygons(m);
  EXPECT_EQ(p.size(), 1u);
  EXPECT_EQ(PolygonsToMask(p, 3, 3), m);
}

TEST(Polygon, SeparateBlobsAreSeparatePolygons) {
  const BinaryMask m = Draw(6, 2, {"##..##", "##..##"});
  EXPECT_EQ(MaskToPolygons(m).size(), 2u);
}

TEST(Polygon, EmptyMaskHasNoPolygon) { EXPECT_TRUE(MaskToPolygons(BinaryMask(4, 4)).empty()); }

// Found by fuzzing: a crossing at 1e300 was cast to int (undefined; here it emptied the row).
TEST(Polygon, PartsFarOutsideTheImageAreCutOff) {
  const Polygons p = {{-1e6, 1, 9e6, 1, 9e6, 3, -1e6, 3}};
  EXPECT_EQ(PolygonsToMask(p, 4, 5), Draw(4, 5, {"....", "####", "####", "....", "...."}));
}

TEST(Polygon, PolygonsWithCoordinatesOutOfRangeAreSkipped) {
  const Polygons p = {{0, 0, 1e300, 0, 1e300, 2, 0, 2},
                      {0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 2, 2},
                      {0, 3, 2, 3, 2, 4, 0, 4}};
  EXPECT_FALSE(AllWithinPolygonRange(p[0]));
  EXPECT_FALSE(AllWithinPolygonRange(p[1]));
  EXPECT_TRUE(AllWithinPolygonRange(p[2]));
  EXPECT_EQ(PolygonsToMask(p, 4, 5), Draw(4, 5, {"....", "....", "....", "##..", "...."}));
}

TEST(Polygon, RandomMasksRoundTripExactly) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 30), h = 1 + static_cast<int>(rng() % 30);
    BinaryMask m(w, h);
    const unsigned p = rng() % 100;
    for (auto& v : m.pixels) v = (rng() % 100) < p ? 1 : 0;
    const Polygons polygons = MaskToPolygons(m);
    for (const auto& poly : polygons) {
      ASSERT_GE(poly.size(), 6u);
      ASSERT_EQ(poly.size() % 2, 0u);
    }
    ASSERT_EQ(PolygonsToMask(polygons, w, h), m) << "trial " << trial;
    ASSERT_EQ(test::PycocoRasterizeAll(polygons, h, w), m) << "pycocotools decode, trial " << trial;
  }
}

}  // namespace
}  // namespace landmarker
