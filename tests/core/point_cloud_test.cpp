#include "landmarker/core/point_cloud.h"

#include <gtest/gtest.h>

namespace landmarker {
namespace {

PointCloud ThreePoints() {
  PointCloud c;
  c.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  c.intensity = {0.1f, 0.2f, 0.3f};
  c.label = {7, 8, 9};
  c.extra.push_back({"range", {10, 11, 12}});
  c.origin = {100, 200, 300};
  return c;
}

TEST(PointCloud, SelectKeepsChannelsAndOrigin) {
  const PointCloud c = ThreePoints();
  const PointCloud s = c.Select({2, 0});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.points[0].x(), 2.0f);
  EXPECT_EQ(s.intensity[1], 0.1f);
  EXPECT_EQ(s.label[0], 9u);
  EXPECT_EQ(s.extra[0].values[0], 12.0f);
  EXPECT_EQ(s.origin, c.origin);
  EXPECT_TRUE(s.time.empty());
  EXPECT_NO_THROW(s.CheckConsistent());
}

TEST(PointCloud, PushFromCopiesEveryChannel) {
  const PointCloud c = ThreePoints();
  PointCloud d;
  d.intensity.reserve(1);
  d.label.reserve(1);
  d.intensity.push_back(5.f);
  d.label.push_back(1);
  d.points.push_back({9, 9, 9});
  d.extra.push_back({"range", {0}});
  d.PushFrom(c, 1);
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(d.intensity[1], 0.2f);
  EXPECT_EQ(d.extra[0].values[1], 11.0f);
  EXPECT_NO_THROW(d.CheckConsistent());
}

TEST(PointCloud, InconsistentChannelIsDetected) {
  PointCloud c = ThreePoints();
  c.intensity.pop_back();
  EXPECT_THROW(c.CheckConsistent(), std::logic_error);
}

}  // namespace
}  // namespace landmarker
