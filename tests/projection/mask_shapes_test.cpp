// Hulls, rasterisation by pixel centres, closing and hole filling against brute-force answers.
#include "landmarker/projection/mask_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace landmarker {
namespace {

// 1 inside, 0 outside, -1 within 1e-3 px of an edge (either answer is right).
int InsideConvex(const std::vector<Eigen::Vector2f>& poly, float x, float y) {
  int sign = 0;
  bool near_edge = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i].cast<double>(), b = poly[(i + 1) % poly.size()].cast<double>();
    const double c = (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
    if (std::abs(c) / (b - a).norm() < 1e-3) {
      near_edge = true;
      continue;
    }
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return 0;
  }
  return near_edge ? -1 : 1;
}

TEST(MaskShapes, ConvexHullOfASquareWithInteriorPoints) {
  std::vector<Eigen::Vector2f> pts = {{0, 0}, {4, 0}, {4, 3}, {0, 3}, {2, 1}, {1, 2}, {2, 0}};
  const auto hull = ConvexHull(pts);
  EXPECT_EQ(hull.size(), 4u);  // the collinear (2, 0) and the interior points are dropped
}

TEST(MaskShapes, RasterisedHullIsExactlyThePixelCentresInside) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> coord(2.0f, 38.0f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Vector2f> pts;
    for (int i = 0; i < 12; ++i) pts.emplace_back(coord(rng), coord(rng));
    const auto hull = ConvexHull(pts);
    const BinaryMask mask = RasterizeConvexPolygon(hull, 40, 40);
    int disagreements = 0;
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 40; ++x) {
        const int inside = InsideConvex(hull, static_cast<float>(x), static_cast<float>(y));
        if (inside >= 0) disagreements += (mask.at(x, y) != 0) != (inside == 1);
      }
    }
    EXPECT_EQ(disagreements, 0) << "trial " << trial;
  }
}

TEST(MaskShapes, SlabHullFollowsAnLShapeThatTheConvexHullFills) {
  // Dense points of an L: a vertical bar x in [5, 8], y in [5, 35] and a foot x in [5, 30],
  // y in [30, 35]. The convex hull fills the triangle above the foot; the slab hull does not.
  std::vector<Eigen::Vector2f> pts;
  for (float y = 5; y <= 35; y += 0.5f) {
    for (float x = 5; x <= 8; x += 0.5f) pts.emplace_back(x, y);
  }
  for (float y = 30; y <= 35; y += 0.5f) {
    for (float x = 5; x <= 30; x += 0.5f) pts.emplace_back(x, y);
  }
  BinaryMask truth(40, 40);
  for (int y = 5; y <= 35; ++y) {
    for (int x = 5; x <= 30; ++x) {
      if (x <= 8 || y >= 30) truth.set(x, y);
    }
  }
  const BinaryMask slab = SlabHull(pts, std::vector<float>(pts.size(), 0.0f), 3.0f, 40, 40);
  const BinaryMask convex = RasterizeConvexPolygon(ConvexHull(pts), 40, 40);
  auto wrong = [&](const BinaryMask& m) {
    int n = 0;
    for (std::size_t i = 0; i < m.pixels.size(); ++i) n += m.pixels[i] != truth.pixels[i];
    return n;
  };
  EXPECT_LE(wrong(slab), 25);   // within one slab of the inner corner
  EXPECT_GE(wrong(convex), 200);
}

TEST(MaskShapes, HullOfSquaresGrowsByTheHalfSides) {
  const std::vector<Eigen::Vector2f> pts = {{10, 10}, {20, 10}, {20, 20}, {10, 20}, {15, 15}};
  const BinaryMask grown =
      RasterizeConvexPolygon(ConvexHullOfSquares(pts, std::vector<float>(5, 2.0f)), 40, 40);
  EXPECT_EQ(grown.Area(), 15 * 15);  // centres 8..22 in both directions
  EXPECT_EQ(grown.Box().x, 8);
}

TEST(MaskShapes, SlabHullSplitsPiecesFurtherApartThanTheGap) {
  std::vector<Eigen::Vector2f> pts;
  for (float y = 0; y <= 20; y += 1.0f) {
    pts.emplace_back(2.0f, y);
    pts.emplace_back(4.0f, y);
    pts.emplace_back(14.0f, y);
    pts.emplace_back(16.0f, y);
  }
  const BinaryMask m = SlabHull(pts, std::vector<float>(pts.size(), 0.0f), 4.0f, 20, 21);
  EXPECT_TRUE(m.at(3, 10));
  EXPECT_TRUE(m.at(15, 10));
  EXPECT_FALSE(m.at(9, 10));  // the 10 px gap is not bridged
}

TEST(MaskShapes, ClosingBridgesGapsSmallerThanTheKernel) {
  BinaryMask m(30, 10);
  for (int x = 2; x < 28; x += 3) {
    for (int y = 3; y < 7; ++y) m.set(x, y);
  }
  const BinaryMask closed = CloseMask(m, 5);
  for (int x = 2; x < 26; ++x) EXPECT_TRUE(closed.at(x, 5)) << x;
  EXPECT_FALSE(closed.at(15, 0));
  EXPECT_EQ(CloseMask(m, 1), m);
}

TEST(MaskShapes, VerticalRowGapsAreTheSpacingOfScanLines) {
  // Rows of points 4.5 px apart, dense along each row (a pole scanned by a spinning LiDAR),
  // plus one larger hole: the 0.9 quantile is the line spacing, the maximum the hole.
  std::vector<Eigen::Vector2f> pts;
  for (float v = 0.0f; v < 80.0f; v += 4.5f) {
    if (v > 41.0f && v < 50.0f) continue;  // a 13.5 px hole
    for (float u = 10.0f; u < 15.0f; u += 0.25f) pts.emplace_back(u, v);
  }
  const std::vector<float> gaps = VerticalRowGaps(pts, {0.9f, 0.5f, 1.0f});
  ASSERT_EQ(gaps.size(), 3u);
  EXPECT_NEAR(gaps[0], 4.5f, 1e-3f);
  EXPECT_NEAR(gaps[1], 4.5f, 1e-3f);
  EXPECT_NEAR(gaps[2], 13.5f, 1e-3f);
  EXPECT_EQ(VerticalRowGaps({}, {0.5f, 0.9f}), (std::vector<float>{0.0f, 0.0f}));
  // Points on one row only: no vertical gaps.
  EXPECT_EQ(VerticalRowGaps({{1.0f, 3.0f}, {2.0f, 3.0f}, {3.0f, 3.0f}}, {0.9f}),
            std::vector<float>{0.0f});
}

TEST(MaskShapes, VerticalRowGapsDoNotDependOnPointOrderOrOnFarColumns) {
  // Columns are bucketed by a counting sort over their span; a point a million pixels away
  // (alone in its column) makes the span too wide for that and must give the same gaps.
  std::vector<Eigen::Vector2f> pts;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 30.0f), v(0.0f, 60.0f);
  for (int i = 0; i < 400; ++i) pts.emplace_back(u(rng), v(rng));
  const std::vector<float> quantiles{0.1f, 0.5f, 0.9f, 1.0f};
  const std::vector<float> gaps = VerticalRowGaps(pts, quantiles);
  EXPECT_GT(gaps[0], 0.0f);
  std::vector<Eigen::Vector2f> shuffled = pts;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  EXPECT_EQ(VerticalRowGaps(shuffled, quantiles), gaps);
  shuffled.emplace_back(1e6f, 5.0f);
  EXPECT_EQ(VerticalRowGaps(shuffled, quantiles), gaps);
}

TEST(MaskShapes, ColumnClosingBridgesShortVerticalGapsOnly) {
  BinaryMask m(6, 30);
  for (int y : {2, 6, 10, 22}) {
    for (int x = 1; x < 4; ++x) m.set(x, y);
  }
  const BinaryMask closed = CloseColumns(m, 3);
  for (int y = 2; y <= 10; ++y) EXPECT_TRUE(closed.at(2, y)) << y;
  for (int y = 11; y < 22; ++y) EXPECT_FALSE(closed.at(2, y)) << y;  // 11 px: not bridged
  EXPECT_FALSE(closed.at(0, 5));  // not widened
  EXPECT_FALSE(closed.at(4, 5));
  EXPECT_FALSE(closed.at(2, 1));  // nor lengthened
  EXPECT_FALSE(closed.at(2, 23));
  EXPECT_EQ(CloseColumns(m, 2), m);  // 3 px gaps need max_gap 3
  EXPECT_EQ(CloseColumns(m, 0), m);
}

TEST(MaskShapes, LongGapsAreClosedInsideTheOutlineButNotAtItsEdge) {
  // A trunk (columns 6-8) with branch stubs leaving it to the left at rows 2, 12 and 22, and a
  // crown-like block (columns 12-19) with a hole in its middle (columns 14-17, rows 4-11).
  BinaryMask m(22, 26);
  for (int y = 0; y < 26; ++y) {
    for (int x = 6; x <= 8; ++x) m.set(x, y);
  }
  for (int y : {2, 12, 22}) {
    for (int x = 2; x < 6; ++x) m.set(x, y);
  }
  for (int y = 2; y < 14; ++y) {
    for (int x = 12; x < 20; ++x) {
      if (!(y >= 4 && y < 12 && x >= 14 && x < 18)) m.set(x, y);
    }
  }
  const BinaryMask all = CloseColumns(m, 9, 9);
  const BinaryMask inside_only = CloseColumns(m, 9, 3);
  EXPECT_EQ(all, CloseColumns(m, 9));
  for (int y = 3; y < 12; ++y) {
    EXPECT_TRUE(all.at(4, y)) << y;           // beside the trunk, between two stubs
    EXPECT_FALSE(inside_only.at(4, y)) << y;  // ... not with the edge limit
  }
  for (int y = 4; y < 12; ++y) {
    for (int x = 14; x < 18; ++x) EXPECT_TRUE(inside_only.at(x, y)) << x << "," << y;  // the hole
  }
  // Gaps within the edge limit are closed at the edge too.
  BinaryMask lines(5, 12);
  for (int y : {1, 4, 7}) lines.set(2, y);
  const BinaryMask closed = CloseColumns(lines, 9, 2);
  for (int y = 1; y <= 7; ++y) EXPECT_TRUE(closed.at(2, y)) << y;
}

TEST(MaskShapes, ColumnTopsRiseByTheGivenRowsOnly) {
  BinaryMask m(5, 12);
  for (int y = 6; y < 10; ++y) m.set(1, y);  // a column whose top is row 6
  for (int y = 1; y < 4; ++y) m.set(2, y);   // one whose top is near the mask's edge
  m.set(3, 5);
  m.set(3, 9);  // two pixels: only the upper one moves up
  const BinaryMask raised = ExtendColumnTops(m, 2);
  for (int y = 4; y < 10; ++y) EXPECT_TRUE(raised.at(1, y)) << y;
  EXPECT_FALSE(raised.at(1, 3));
  EXPECT_FALSE(raised.at(1, 10));  // the bottom stays
  for (int y = 0; y < 4; ++y) EXPECT_TRUE(raised.at(2, y)) << y;  // clipped at row 0
  EXPECT_TRUE(raised.at(3, 3));
  for (int y = 6; y < 9; ++y) EXPECT_FALSE(raised.at(3, y)) << y;  // no gap is filled
  for (int y = 0; y < 12; ++y) {
    EXPECT_FALSE(raised.at(0, y));  // empty columns stay empty
    EXPECT_FALSE(raised.at(4, y));
  }
  EXPECT_EQ(raised.Area(), m.Area() + 2 + 1 + 2);
  EXPECT_EQ(ExtendColumnTops(m, 0), m);
}

TEST(MaskShapes, FillHolesFillsEnclosedPixelsOnly) {
  BinaryMask ring(9, 9);
  for (int i = 1; i < 8; ++i) {
    ring.set(i, 1);
    ring.set(i, 7);
    ring.set(1, i);
    ring.set(7, i);
  }
  const BinaryMask filled = FillHoles(ring);
  EXPECT_TRUE(filled.at(4, 4));
  EXPECT_FALSE(filled.at(0, 0));
  EXPECT_EQ(filled.Area(), 49);
}

}  // namespace
}  // namespace landmarker
