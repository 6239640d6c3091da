#include "landmarker/classify/training_samples.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace landmarker {
namespace {

// An object whose point i is (i, 0, 0): a copy's points tell which originals it kept.
LabelledObject NumberedObject(int points, const std::string& class_name, const std::string& group) {
  LabelledObject o;
  o.class_name = class_name;
  o.group = group;
  o.source = group + ".pcd";
  o.cloud.origin = Eigen::Vector3d(100.0, 200.0, 0.0);
  for (int i = 0; i < points; ++i) o.cloud.points.emplace_back(static_cast<float>(i), 0.0f, 0.0f);
  return o;
}

TEST(ThinnedCopies, OffMakesNoCopies) {
  SampleOptions options;  // thinned_copies 0
  EXPECT_TRUE(ThinnedCopies({NumberedObject(500, "pole", "a")}, options, 1).empty());
}

TEST(ThinnedCopies, KeepAnOrderedSubsetOfTheObjectsPointsWithItsClassAndGroup) {
  SampleOptions options;
  options.thinned_copies = 3;
  options.thinned_min_keep = 0.3;
  options.thinned_min_points = 30;
  const std::vector<LabelledObject> objects = {NumberedObject(400, "pole", "a"),
                                               NumberedObject(1000, "none", "b")};
  const std::vector<LabelledObject> copies = ThinnedCopies(objects, options, 7);
  ASSERT_EQ(copies.size(), 6u);
  for (std::size_t k = 0; k < copies.size(); ++k) {
    const LabelledObject& original = objects[k / 3];
    const LabelledObject& copy = copies[k];
    EXPECT_EQ(copy.class_name, original.class_name);
    EXPECT_EQ(copy.group, original.group);  // a copy stays in its original's fold
    EXPECT_EQ(copy.cloud.origin, original.cloud.origin);
    const double kept = static_cast<double>(copy.cloud.size()) / static_cast<double>(original.cloud.size());
    EXPECT_GE(kept, 0.3 - 1e-9);
    EXPECT_LT(kept, 1.0);
    // Distinct original points, in their original order.
    for (std::size_t i = 1; i < copy.cloud.size(); ++i) {
      EXPECT_LT(copy.cloud.points[i - 1].x(), copy.cloud.points[i].x());
    }
    for (const auto& p : copy.cloud.points) {
      EXPECT_GE(p.x(), 0.0f);
      EXPECT_LT(p.x(), static_cast<float>(original.cloud.size()));
    }
  }
  // The three copies of one object differ from each other.
  EXPECT_NE(copies[0].cloud.points, copies[1].cloud.points);
  EXPECT_NE(copies[1].cloud.points, copies[2].cloud.points);
}

TEST(ThinnedCopies, SameSeedSameCopiesOtherSeedOtherCopies) {
  SampleOptions options;
  options.thinned_copies = 2;
  const std::vector<LabelledObject> objects = {NumberedObject(300, "tree", "a"),
                                               NumberedObject(90, "pole", "b")};
  const auto a = ThinnedCopies(objects, options, 3);
  const auto b = ThinnedCopies(objects, options, 3);
  const auto c = ThinnedCopies(objects, options, 4);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  bool any_differs = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].cloud.points, b[k].cloud.points);
    any_differs = any_differs || a[k].cloud.points != c[k].cloud.points;
  }
  EXPECT_TRUE(any_differs);
}

TEST(ThinnedCopies, SmallObjectsAreNotCopiedAndNoCopyFallsBelowTheMinimum) {
  SampleOptions options;
  options.thinned_copies = 4;
  options.thinned_min_keep = 0.01;  // would keep 1-2 points of 100 without the minimum
  options.thinned_min_points = 40;
  const std::vector<LabelledObject> objects = {NumberedObject(79, "pole", "small"),
                                               NumberedObject(100, "pole", "large")};
  const auto copies = ThinnedCopies(objects, options, 1);
  ASSERT_EQ(copies.size(), 4u);  // only the object with >= 2 * 40 points
  for (const auto& copy : copies) {
    EXPECT_EQ(copy.group, "large");
    EXPECT_GE(copy.cloud.size(), 40u);
    EXPECT_LT(copy.cloud.size(), 100u);
  }
}

}  // namespace
}  // namespace landmarker
