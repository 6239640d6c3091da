// Shape features on analytic shapes: extents and the vertical profile, measured both ways
// (ProfileWidth: RMS and median), and what the median is for: the clutter real posts carry in
// their clusters (fence pieces, leaves, kerb points).
#include "landmarker/features/shape_features.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace landmarker {
namespace {

// Points on a vertical circle of `radius` around (x, y), evenly spread in angle and in z.
std::vector<Eigen::Vector3f> Post(double x, double y, double radius, double z0, double z1, int n) {
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * (i * 0.618034 - std::floor(i * 0.618034));
    const double z = z0 + (z1 - z0) * (i + 0.5) / n;
    p.emplace_back(static_cast<float>(x + radius * std::cos(a)),
                   static_cast<float>(y + radius * std::sin(a)), static_cast<float>(z));
  }
  return p;
}

class ShapeFeaturesBothWays : public ::testing::TestWithParam<ProfileWidth> {};

INSTANTIATE_TEST_SUITE_P(ShapeFeatures, ShapeFeaturesBothWays,
                         ::testing::Values(ProfileWidth::kRms, ProfileWidth::kMedian),
                         [](const auto& info) {
                           return info.param == ProfileWidth::kRms ? "Rms" : "Median";
                         });

TEST_P(ShapeFeaturesBothWays, EmptyInputGivesZeros) {
  const ShapeFeatures f = ComputeShapeFeatures({}, GetParam());
  EXPECT_EQ(f.height, 0.0);
  EXPECT_EQ(f.slice_width[0], 0.0);
  EXPECT_EQ(f.axis_wander, 0.0);
  EXPECT_EQ(f.width_0_1m, 0.0);
}

TEST_P(ShapeFeaturesBothWays, UprightCylinderHasItsDiameterInEverySlice) {
  // Every point of a circle lies one radius from its centre, so each slice is 2 r wide.
  const ShapeFeatures f = ComputeShapeFeatures(Post(3.0, -4.0, 0.1, 0.0, 2.5, 2000), GetParam());
  EXPECT_NEAR(f.height, 2.5 * 1999.0 / 2000.0, 1e-5);  // the points sit mid-way in 2000 steps
  EXPECT_NEAR(f.extent_major, 0.2, 2e-3);
  EXPECT_NEAR(f.extent_minor, 0.2, 2e-3);
  EXPECT_NEAR(f.verticality, 0.0, 0.5);
  EXPECT_NEAR(f.log_points, std::log10(2000.0), 1e-9);
  for (int s = 0; s < kProfileSlices; ++s) {
    EXPECT_NEAR(f.slice_width[static_cast<std::size_t>(s)], 0.2, 0.01) << "slice " << s;
    EXPECT_NEAR(f.slice_fraction[static_cast<std::size_t>(s)], 0.2, 0.01) << "slice " << s;
  }
  EXPECT_LT(f.axis_wander, 0.01);
  EXPECT_NEAR(f.width_0_1m, 0.2, 0.01);
  EXPECT_NEAR(f.width_1_2m, 0.2, 0.01);
  EXPECT_NEAR(f.stem_diameter, 0.2, 0.01);
}

TEST_P(ShapeFeaturesBothWays, BandsAnchoredAtTheFootSeeATrunkThickerBelowOneMetre) {
  std::vector<Eigen::Vector3f> p = Post(0.0, 0.0, 0.2, 0.0, 1.0, 800);
  const std::vector<Eigen::Vector3f> upper = Post(0.0, 0.0, 0.06, 1.0, 3.0, 1600);
  p.insert(p.end(), upper.begin(), upper.end());
  const ShapeFeatures f = ComputeShapeFeatures(p, GetParam());
  EXPECT_NEAR(f.width_0_1m, 0.4, 0.02);
  EXPECT_NEAR(f.width_1_2m, 0.12, 0.01);
}

TEST(ShapeFeatures, ClutterBesideAPostLeavesItsMedianWidthAndAxisAlone) {
  // A 0.12 m post 2.4 m tall; in its lower half a third of the points are a fence and leaves
  // 0.2-0.6 m beside it, as in real posts' clusters (SemanticKITTI seq 07). The median keeps
  // the width of what most points are; the RMS width is more than twice the post's.
  std::vector<Eigen::Vector3f> p = Post(10.0, 5.0, 0.06, 0.0, 2.4, 1200);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> side(0.2, 0.6), along(-0.3, 0.3), z(0.0, 1.2);
  for (int i = 0; i < 300; ++i) {
    p.emplace_back(static_cast<float>(10.0 + side(rng)), static_cast<float>(5.0 + along(rng)),
                   static_cast<float>(z(rng)));
  }
  const ShapeFeatures median = ComputeShapeFeatures(p, ProfileWidth::kMedian);
  const ShapeFeatures rms = ComputeShapeFeatures(p, ProfileWidth::kRms);
  for (int s = 0; s < 2; ++s) {
    // The cluttered slices hold 240 post points and about 120-180 clutter points each.
    EXPECT_LT(median.slice_width[static_cast<std::size_t>(s)], 0.24) << "slice " << s;
    EXPECT_GT(rms.slice_width[static_cast<std::size_t>(s)], 0.3) << "slice " << s;
  }
  for (int s = 3; s < kProfileSlices; ++s) {
    EXPECT_NEAR(median.slice_width[static_cast<std::size_t>(s)], 0.12, 0.01) << "slice " << s;
    EXPECT_NEAR(rms.slice_width[static_cast<std::size_t>(s)], 0.12, 0.01) << "slice " << s;
  }
  EXPECT_LT(median.width_0_1m, 0.24);
  EXPECT_GT(rms.width_0_1m, 0.3);
  EXPECT_LT(median.axis_wander, 0.1);
  EXPECT_GT(rms.axis_wander, median.axis_wander);
}

TEST_P(ShapeFeaturesBothWays, LeaningPoleWandersByItsLean) {
  // A thin pole leaning 0.5 m over its 2.5 m: the top slice's middle (z = 0.9 h) lies
  // 0.2 m from the middle of the whole pole (z = 0.5 h).
  std::vector<Eigen::Vector3f> p;
  for (const auto& q : Post(0.0, 0.0, 0.03, 0.0, 2.5, 2000)) {
    p.emplace_back(q.x() + 0.2f * q.z(), q.y(), q.z());
  }
  const ShapeFeatures f = ComputeShapeFeatures(p, GetParam());
  EXPECT_NEAR(f.axis_wander, 0.2, 0.01);
  EXPECT_GT(f.verticality, 10.0);
  EXPECT_LT(f.verticality, 12.5);  // atan(0.2) = 11.3 deg
}

TEST_P(ShapeFeaturesBothWays, TurningTheObjectAboutTheVerticalChangesNothing) {
  // An L-shaped wall corner with a post at the corner: not round, so a median taken in fixed
  // x/y axes would depend on the heading.
  std::vector<Eigen::Vector3f> p = Post(0.0, 0.0, 0.08, 0.0, 2.0, 400);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 600; ++i) {
    const double t = 1.5 * u(rng), z = 2.0 * u(rng);
    if (i % 3 == 0) {
      p.emplace_back(0.0f, static_cast<float>(0.6 * t), static_cast<float>(z));
    } else {
      p.emplace_back(static_cast<float>(t), 0.0f, static_cast<float>(z));
    }
  }
  const ShapeFeatures a = ComputeShapeFeatures(p, GetParam());
  for (double heading : {0.7, 2.1, -2.9}) {
    const Eigen::Matrix3f r =
        Eigen::AngleAxisf(static_cast<float>(heading), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    std::vector<Eigen::Vector3f> turned;
    for (const auto& q : p) turned.push_back(r * q + Eigen::Vector3f(40.0f, -12.0f, 0.0f));
    const ShapeFeatures b = ComputeShapeFeatures(turned, GetParam());
    for (int s = 0; s < kProfileSlices; ++s) {
      EXPECT_NEAR(a.slice_width[static_cast<std::size_t>(s)], b.slice_width[static_cast<std::size_t>(s)],
                  2e-4)
          << "heading " << heading << " slice " << s;
    }
    EXPECT_NEAR(a.axis_wander, b.axis_wander, 2e-4) << "heading " << heading;
    EXPECT_NEAR(a.width_0_1m, b.width_0_1m, 2e-4) << "heading " << heading;
    EXPECT_NEAR(a.extent_major, b.extent_major, 2e-4) << "heading " << heading;
  }
}

}  // namespace
}  // namespace landmarker
