#include "landmarker/features/shape_features.h"
#include "landmarker/features/stem_circle.h"

#include "synthetic_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace landmarker {
namespace {

// Points on the arc [from, to] (radians) of a circle, with Gaussian radial noise.
std::vector<Eigen::Vector2d> Arc(Eigen::Vector2d centre, double radius, double from, double to, int n,
                                 double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(from, to);
  std::normal_distribution<double> g(0.0, noise > 0.0 ? noise : 1.0);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) {
    const double a = u(rng), r = radius + (noise > 0.0 ? g(rng) : 0.0);
    p.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(StemCircle, ExactFullCircle) {
  const auto p = Arc({1.0, -2.0}, 0.15, -M_PI, M_PI, 200, 0.0, 1);
  const StemCircle c = FitStemCircle(p);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.diameter, 0.30, 1e-9);
  EXPECT_NEAR(c.centre.x(), 1.0, 1e-9);
  EXPECT_NEAR(c.centre.y(), -2.0, 1e-9);
  EXPECT_NEAR(c.rms, 0.0, 1e-9);
  EXPECT_GT(c.arc_deg, 340.0);
  EXPECT_EQ(c.inliers, 200);
}

TEST(StemCircle, HalfSeenNoisyTrunkKeepsItsDiameter) {
  // A 0.33 m trunk seen from one side with 2 cm range noise: the RMS width of these points is
  // about 0.25 m, the circle's diameter stays near 0.33 m.
  const auto p = Arc({0.0, 0.0}, 0.165, 0.0, M_PI, 300, 0.02, 2);
  const StemCircle c = FitStemCircle(p);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.diameter, 0.33, 0.03);
  EXPECT_NEAR(c.arc_deg, 180.0, 10.0);
  EXPECT_NEAR(c.rms, 0.02, 0.01);
}

TEST(StemCircle, BranchAndWeedPointsAreLeftOut) {
  auto p = Arc({5.0, 5.0}, 0.14, -0.5 * M_PI, 0.5 * M_PI, 250, 0.01, 3);
  // A branch leaving the stem sideways and a few scattered leaves.
  for (int i = 0; i < 40; ++i) p.push_back({5.14 + 0.02 * i, 5.0 + 0.01 * i});
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int i = 0; i < 15; ++i) p.push_back({5.0 + u(rng), 5.0 + u(rng)});
  const StemCircle c = FitStemCircle(p);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.diameter, 0.28, 0.02);
  EXPECT_NEAR(c.centre.x(), 5.0, 0.02);
  EXPECT_LT(c.inliers, 250 + 20);
}

TEST(StemCircle, FarFromTheOriginAsNearIt) {
  const auto near = Arc({0.0, 0.0}, 0.12, 0.3, 2.8, 150, 0.01, 5);
  std::vector<Eigen::Vector2d> far;
  for (const auto& q : near) far.push_back(q + Eigen::Vector2d(4.0e5, 5.5e6));  // UTM-sized
  const StemCircle a = FitStemCircle(near), b = FitStemCircle(far);
  ASSERT_TRUE(a.valid && b.valid);
  EXPECT_NEAR(a.diameter, b.diameter, 1e-6);
  EXPECT_NEAR(a.arc_deg, b.arc_deg, 1e-3);
}

TEST(StemCircle, DegenerateInputsGiveNoCircle) {
  EXPECT_FALSE(FitStemCircle({}).valid);
  EXPECT_FALSE(FitStemCircle(Arc({0, 0}, 0.1, 0, M_PI, 4, 0.0, 6)).valid);  // too few points
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 50; ++i) line.push_back({0.01 * i, 0.02 * i});
  EXPECT_FALSE(FitStemCircle(line).valid);
  EXPECT_FALSE(FitStemCircle(std::vector<Eigen::Vector2d>(30, Eigen::Vector2d(1, 1))).valid);
  // A wall seen as a slightly noisy straight stretch: its circle, if any, is far too wide.
  std::vector<Eigen::Vector2d> wall;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.01);
  for (int i = 0; i < 200; ++i) wall.push_back({0.02 * i, g(rng)});
  EXPECT_FALSE(FitStemCircle(wall).valid);
}

TEST(StemCircle, NonFinitePointsAreIgnored) {
  auto p = Arc({0.0, 0.0}, 0.2, -M_PI, M_PI, 100, 0.0, 8);
  const StemCircle clean = FitStemCircle(p);
  p.push_back({std::numeric_limits<double>::quiet_NaN(), 0.0});
  p.push_back({0.0, std::numeric_limits<double>::infinity()});
  const StemCircle c = FitStemCircle(p);
  ASSERT_TRUE(c.valid);
  EXPECT_DOUBLE_EQ(c.diameter, clean.diameter);
  EXPECT_EQ(c.inliers, 100);
}

TEST(StemCircle, ShapeFeaturesMeasureTheStemAtBreastHeight) {
  // A 0.26 m utility pole and a 0.34 m trunk, both fully round, 4 m of them.
  const ShapeFeatures pole = ComputeShapeFeatures(test::Cylinder(0.13, 4.0, 3000, 9, 0.01).points);
  const ShapeFeatures trunk = ComputeShapeFeatures(test::Cylinder(0.17, 4.0, 3000, 10, 0.01).points);
  EXPECT_NEAR(pole.stem_diameter, 0.26, 0.015);
  EXPECT_NEAR(trunk.stem_diameter, 0.34, 0.015);
  EXPECT_GT(pole.stem_arc_deg, 340.0);
  // A 0.5 m tall object has no points 0.8-2.2 m above its lowest one: no stem circle.
  const ShapeFeatures low = ComputeShapeFeatures(test::Cylinder(0.13, 0.5, 500, 11).points);
  EXPECT_EQ(low.stem_diameter, 0.0);
  EXPECT_EQ(low.stem_arc_deg, 0.0);
}

}  // namespace
}  // namespace landmarker
