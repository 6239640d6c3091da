// Known answers of the stem model on synthetic stems: a cylinder seen on one side only, a
// leaning trunk, a crown above a trunk, and shapes that are no stem.
#include "landmarker/projection/stem_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace landmarker {
namespace {

const Eigen::Vector2d kAxis(5.0, 3.0);

// Points on the part of a (possibly leaning) cylinder's surface facing `bearing_deg`, over
// `arc_deg`, from z0 to z1, with radial noise of `noise` m. The axis at height z is
// kAxis + z * lean.
std::vector<Eigen::Vector3f> Stem(double radius, double z0, double z1, double bearing_deg,
                                  double arc_deg, double noise = 0.005,
                                  const Eigen::Vector2d& lean = Eigen::Vector2d::Zero()) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, noise);
  std::vector<Eigen::Vector3f> out;
  for (double z = z0; z <= z1; z += 0.05) {
    for (double a = -0.5 * arc_deg; a <= 0.5 * arc_deg; a += 4.0) {
      const double t = (bearing_deg + a) * M_PI / 180.0;
      const Eigen::Vector2d xy = kAxis + z * lean + (radius + n(rng)) * Eigen::Vector2d(std::cos(t), std::sin(t));
      out.emplace_back(static_cast<float>(xy.x()), static_cast<float>(xy.y()), static_cast<float>(z));
    }
  }
  return out;
}

Eigen::Vector2d Centre(const Eigen::Vector3f& c) { return c.head<2>().cast<double>(); }

TEST(StemModel, AStemSeenFromOneSideGetsItsTrueAxisRadiusAndExtent) {
  const std::vector<StemSection> s = FitStemModel(Stem(0.2, 0.0, 3.0, 200.0, 150.0));
  ASSERT_FALSE(s.empty());
  for (const StemSection& section : s) {
    EXPECT_NEAR(section.radius, 0.2, 0.01);
    EXPECT_LT((Centre(section.bottom) - kAxis).norm(), 0.01);
    EXPECT_LT((Centre(section.top) - kAxis).norm(), 0.01);
    EXPECT_LT(section.bottom.z(), section.top.z());
  }
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_FLOAT_EQ(s[i].bottom.z(), s[i - 1].top.z());
  EXPECT_NEAR(s.front().bottom.z(), 0.0, 0.01);
  EXPECT_NEAR(s.back().top.z(), 3.0, 0.06);
}

TEST(StemModel, ALeaningTrunkIsFollowedSliceBySlice) {
  const Eigen::Vector2d lean(std::tan(12.0 * M_PI / 180.0), 0.0);  // 12 deg towards +x
  const std::vector<StemSection> s = FitStemModel(Stem(0.2, 0.0, 4.0, 160.0, 160.0, 0.005, lean));
  ASSERT_GE(s.size(), 6u);
  for (const StemSection& section : s) {
    for (const Eigen::Vector3f& c : {section.bottom, section.top}) {
      EXPECT_LT((Centre(c) - (kAxis + c.z() * lean)).norm(), 0.08) << "at z " << c.z();
    }
  }
  // A vertical cylinder through the breast-height centre would be 0.5 m off at the top.
  EXPECT_GT(s.back().top.x(), kAxis.x() + 0.6);
}

TEST(StemModel, ACrownAboveTheTrunkLeavesTheAxisWhereItIs) {
  std::vector<Eigen::Vector3f> points = Stem(0.25, 0.0, 2.5, 0.0, 180.0);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 3000; ++i) {  // a ball of leaves, 2.5 m wide, from 2.5 m up
    const Eigen::Vector3d d(u(rng), u(rng), u(rng));
    if (d.norm() > 1.0) continue;
    const Eigen::Vector3d p = Eigen::Vector3d(kAxis.x() - 0.4, kAxis.y(), 4.0) + 2.5 * d;
    if (p.z() > 2.5) points.push_back(p.cast<float>());
  }
  const std::vector<StemSection> s = FitStemModel(points);
  ASSERT_FALSE(s.empty());
  for (const StemSection& section : s) {
    EXPECT_LT((Centre(section.bottom) - kAxis).norm(), 0.13);
    EXPECT_LT((Centre(section.top) - kAxis).norm(), 0.13);
  }
  EXPECT_GE(s.back().top.z(), 2.4);
}

TEST(StemModel, ShapesThatAreNoStemGetNone) {
  EXPECT_TRUE(FitStemModel({}).empty());
  EXPECT_TRUE(FitStemModel(Stem(0.2, 0.0, 3.0, 0.0, 150.0)).size() > 0);  // the control
  EXPECT_TRUE(FitStemModel(Stem(0.6, 0.0, 3.0, 0.0, 150.0)).empty()) << "1.2 m wide: a hedge's arc";
  EXPECT_TRUE(FitStemModel(Stem(0.2, 0.0, 3.0, 0.0, 40.0)).empty()) << "too short an arc";
  EXPECT_TRUE(FitStemModel(Stem(0.2, 0.0, 3.0, 0.0, 150.0, 0.06)).empty()) << "too rough";
  std::vector<Eigen::Vector3f> wall;
  for (double z = 0.0; z < 3.0; z += 0.05) {
    for (double y = 0.0; y < 2.0; y += 0.05) wall.emplace_back(5.0f, static_cast<float>(y), static_cast<float>(z));
  }
  EXPECT_TRUE(FitStemModel(wall).empty());
  std::vector<Eigen::Vector3f> few = Stem(0.2, 0.0, 3.0, 0.0, 150.0);
  few.resize(4);
  EXPECT_TRUE(FitStemModel(few).empty());
}

TEST(StemModel, NonFinitePointsAreIgnored) {
  std::vector<Eigen::Vector3f> points = Stem(0.2, 0.0, 3.0, 200.0, 150.0);
  const std::vector<StemSection> clean = FitStemModel(points);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  points.insert(points.begin(), Eigen::Vector3f(nan, 1.0f, 1.0f));
  points.emplace_back(1.0f, 1.0f, std::numeric_limits<float>::infinity());
  const std::vector<StemSection> dirty = FitStemModel(points);
  ASSERT_EQ(dirty.size(), clean.size());
  for (std::size_t i = 0; i < clean.size(); ++i) {
    EXPECT_EQ(dirty[i].bottom, clean[i].bottom);
    EXPECT_EQ(dirty[i].top, clean[i].top);
  }
}

TEST(StemModel, PointsOnTheStemAreFoundWithTheirSection) {
  const std::vector<StemSection> stem = {{{0, 0, 0}, {0, 0, 1}, 0.2f}, {{0, 0, 1}, {0.1f, 0, 2}, 0.2f}};
  const std::vector<Eigen::Vector3f> points = {
      {0.2f, 0, 0.5f},    // on the surface of the first
      {0.26f, 0, 0.5f},   // within the margin
      {0.3f, 0, 0.5f},    // beyond it (a branch)
      {0.3f, 0, 1.9f},    // on the second, whose axis has moved to x = 0.09 there
      {-0.2f, 0, 1.9f},   // left of the moved axis by 0.29
      {0, 0, 2.5f},       // above the stem (the crown)
      {0, 0, -0.1f},      // below it
      {std::numeric_limits<float>::quiet_NaN(), 0, 0.5f}};
  EXPECT_EQ(StemSectionOf(stem, points, 0.07), (std::vector<int>{0, 0, -1, 1, -1, -1, -1, -1}));
  EXPECT_EQ(StemSectionOf({}, points, 0.07), std::vector<int>(points.size(), -1));
  // The distance from the axis at the point's height, none outside the section's height.
  EXPECT_NEAR(StemAxisDistance(stem[1], points[3]).value(), 0.21f, 1e-5f);
  EXPECT_FALSE(StemAxisDistance(stem[0], points[3]).has_value());
  EXPECT_FALSE(StemAxisDistance(stem[1], points[5]).has_value());
}

}  // namespace
}  // namespace landmarker
