#include "landmarker/features/eigen_features.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace landmarker {
namespace {

std::vector<Eigen::Vector3f> Grid(const std::vector<double>& xs, const std::vector<double>& ys,
                                  const std::vector<double>& zs) {
  std::vector<Eigen::Vector3f> p;
  for (double x : xs)
    for (double y : ys)
      for (double z : zs) p.emplace_back(x, y, z);
  return p;
}

struct Expected {
  double linearity, planarity, scattering, omnivariance, anisotropy, eigenentropy, curvature;
};

void ExpectFeatures(const EigenFeatures& f, const Expected& e, double tol = 1e-9) {
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.linearity, e.linearity, tol);
  EXPECT_NEAR(f.planarity, e.planarity, tol);
  EXPECT_NEAR(f.scattering, e.scattering, tol);
  EXPECT_NEAR(f.omnivariance, e.omnivariance, tol);
  EXPECT_NEAR(f.anisotropy, e.anisotropy, tol);
  EXPECT_NEAR(f.eigenentropy, e.eigenentropy, tol);
  EXPECT_NEAR(f.change_of_curvature, e.curvature, tol);
}

TEST(EigenFeatures, PointsOnALineAreFullyLinear) {
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < 20; ++i) p.emplace_back(0.5f * i, 0.25f * i, -0.1f * i);
  const EigenFeatures f = ComputeEigenFeatures(p);
  // l = (1, 0, 0)
  ExpectFeatures(f, {1, 0, 0, 0, 1, 0, 0}, 1e-6);
  EXPECT_NEAR(std::abs(f.principal_axis.dot(Eigen::Vector3d(0.5, 0.25, -0.1).normalized())), 1.0,
              1e-9);
}

TEST(EigenFeatures, SquareGridIsFullyPlanar) {
  std::vector<double> axis;
  for (int i = 0; i < 5; ++i) axis.push_back(i);
  const EigenFeatures f = ComputeEigenFeatures(Grid(axis, axis, {0.0}));
  // l = (1/2, 1/2, 0)
  ExpectFeatures(f, {0, 1, 0, 0, 1, std::log(2.0), 0});
}

TEST(EigenFeatures, OctahedronAndCubeVerticesAreIsotropicLikeASphere) {
  std::vector<Eigen::Vector3f> p = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  const std::vector<Eigen::Vector3f> cube = Grid({-1, 1}, {-1, 1}, {-1, 1});
  // l = (1/3, 1/3, 1/3)
  const Expected sphere{0, 0, 1, 1.0 / 3.0, 0, std::log(3.0), 1.0 / 3.0};
  ExpectFeatures(ComputeEigenFeatures(p), sphere);
  ExpectFeatures(ComputeEigenFeatures(cube), sphere);
}

TEST(EigenFeatures, RectangleGridMatchesHandComputedValues) {
  // x in {0..3}: variance 15/12; y in {0, 1}: 1/4; z = 0. Sum 3/2 -> l = (5/6, 1/6, 0).
  const EigenFeatures f = ComputeEigenFeatures(Grid({0, 1, 2, 3}, {0, 1}, {0}));
  const double l1 = 5.0 / 6.0, l2 = 1.0 / 6.0;
  ExpectFeatures(f, {0.8, 0.2, 0, 0, 1, -(l1 * std::log(l1) + l2 * std::log(l2)), 0});
  EXPECT_NEAR(f.eigenvalues[0], l1, 1e-12);
  EXPECT_NEAR(f.eigenvalues[1], l2, 1e-12);
}

TEST(EigenFeatures, BoxGridMatchesHandComputedValuesAndIsRotationInvariant) {
  // Variances 8/3, 2/3, 1/6 (sum 7/2) -> l = (16/21, 4/21, 1/21).
  const auto p = Grid({-2, 0, 2}, {-1, 0, 1}, {-0.5, 0, 0.5});
  const double l1 = 16.0 / 21, l2 = 4.0 / 21, l3 = 1.0 / 21;
  const Expected e{0.75, 3.0 / 16, 1.0 / 16, 4.0 / 21, 15.0 / 16,
                   -(l1 * std::log(l1) + l2 * std::log(l2) + l3 * std::log(l3)), 1.0 / 21};
  ExpectFeatures(ComputeEigenFeatures(p), e);

  const Eigen::Isometry3d world_from_box =
      Eigen::Translation3d(100, -50, 3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  std::vector<Eigen::Vector3f> moved;
  for (const auto& q : p) moved.push_back((world_from_box * q.cast<double>()).cast<float>());
  ExpectFeatures(ComputeEigenFeatures(moved), e, 1e-5);
}

TEST(EigenFeatures, DegenerateInputsAreInvalidAndZero) {
  for (const auto& p : {std::vector<Eigen::Vector3f>{}, std::vector<Eigen::Vector3f>{{1, 2, 3}},
                        std::vector<Eigen::Vector3f>(50, Eigen::Vector3f(4, 5, 6))}) {
    const EigenFeatures f = ComputeEigenFeatures(p);
    EXPECT_FALSE(f.valid);
    EXPECT_EQ(f.linearity, 0.0);
    EXPECT_EQ(f.eigenentropy, 0.0);
  }
  // Two distinct points are a (valid) line.
  const EigenFeatures two = ComputeEigenFeatures({{0, 0, 0}, {1, 0, 0}});
  ExpectFeatures(two, {1, 0, 0, 0, 1, 0, 0}, 1e-9);
}

}  // namespace
}  // namespace landmarker
