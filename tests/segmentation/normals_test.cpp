#include "landmarker/segmentation/normals.h"

#include "pcl_reference.h"
#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <omp.h>

namespace landmarker {
namespace {

/// Share of points whose normal is within ~8 deg of the reference (both NaN counts as agreeing).
double Agreement(const std::vector<Eigen::Vector3f>& ours, const std::vector<Eigen::Vector3f>& ref) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const bool a = ours[i].allFinite(), b = ref[i].allFinite();
    same += (!a && !b) || (a && b && ours[i].dot(ref[i]) > 0.99f);
  }
  return static_cast<double>(same) / static_cast<double>(ours.size());
}

TEST(Normals, PlaneNormalsFaceTheViewpoint) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, 0, 5, 0, 5, 1.0, 0.05, 0.002, 1);
  NormalOptions options;
  options.radius = 0.3;
  options.viewpoint = {2, 2, -10};  // below the plane: normals point down
  const auto normals = EstimateNormals(points, options);
  for (const auto& n : normals) {
    ASSERT_TRUE(n.allFinite());
    EXPECT_LT(n.z(), -0.99f);
  }
}

TEST(Normals, SphereNormalsAreRadial) {
  std::vector<Eigen::Vector3f> points;
  std::mt19937_64 rng(3);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector3f d(g(rng), g(rng), g(rng));
    points.push_back(2.0f * d.normalized());
  }
  NormalOptions options;
  options.radius = 0.3;
  options.viewpoint = Eigen::Vector3d::Zero();  // the centre: normals point inwards
  const auto normals = EstimateNormals(points, options);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_GT(normals[i].dot(-points[i].normalized()), 0.98f) << i;
  }
}

TEST(Normals, FewerThanThreeNeighboursGiveNan) {
  const std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {0.05f, 0, 0}, {5, 5, 5}};
  const auto normals = EstimateNormals(points, {});
  for (const auto& n : normals) EXPECT_FALSE(n.allFinite());
}

TEST(Normals, DuplicatesCountWithTheirMultiplicityLikePcl) {
  // A flat floor and a small tilted patch stored 30 times over: near the patch the copies
  // outweigh the floor, so only a weighted covariance gives PCL's normals.
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, 0, 2, 0, 2, 0.0, 0.1, 0.0, 1);
  for (int copy = 0; copy < 30; ++copy) {
    for (double x = 0.9; x <= 1.1; x += 0.05) {
      for (double y = 0.9; y <= 1.1; y += 0.05) points.emplace_back(x, y, 0.2 + 0.5 * (x - 1.0));
    }
  }
  NormalOptions options;
  options.radius = 0.35;
  options.viewpoint = {0.3, 0.2, 5};
  const auto ours = EstimateNormals(points, options);
  const auto pcl = test::PclNormals(points, options.radius, options.viewpoint.cast<float>());
  EXPECT_GE(Agreement(ours, pcl), 0.99);
}

TEST(Normals, ApproximateLargeRadiusIsCloseToExact) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, -6, 6, -6, 6, 0.0, 0.1, 0.01, 2);
  test::AddWall(points, 2.0, -6, 6, 0.0, 3.0, 0.1, 0.01, 3);
  // (No pole here: at 2 m a pole is a line whose normal is any horizontal direction.)
  NormalOptions exact;
  exact.radius = 2.0;
  exact.viewpoint = {0, -3, 2};
  NormalOptions approx = exact;
  approx.approximate = true;
  EXPECT_GE(Agreement(EstimateNormals(points, approx), EstimateNormals(points, exact)), 0.99);
}

TEST(Normals, ResultDoesNotDependOnThreadCount) {
  std::vector<Eigen::Vector3f> points;
  test::AddPlane(points, 0, 4, 0, 4, 0.0, 0.05, 0.02, 5);
  test::AddCylinder(points, 2, 2, 0.1, 0.0, 3.0, 0.05, 16, 0.01, 6);
  NormalOptions options;
  options.radius = 0.5;
  options.approximate = true;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = EstimateNormals(points, options);
  omp_set_num_threads(std::max(2, threads));
  const auto many = EstimateNormals(points, options);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.size(), many.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].allFinite(), many[i].allFinite());
    if (one[i].allFinite()) {
      ASSERT_EQ(one[i], many[i]) << i;
    }
  }
}

TEST(Normals, MatchesPclOnARealScan) {
  LANDMARKER_REQUIRE_DATA(scan, "semantickitti_seq07/velodyne/000000.bin");
  const auto points = test::Crop(test::ReadBinPoints(scan), -15, 15, -15, 15);
  ASSERT_GT(points.size(), 30000u);
  const Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  for (double radius : {0.2, 0.8}) {
    NormalOptions options;
    options.radius = radius;
    const auto pcl = test::PclNormals(points, radius, viewpoint);
    const double agreement = Agreement(EstimateNormals(points, options), pcl);
    std::printf("normals r=%.1f: agreement with PCL %.4f on %zu points\n", radius, agreement, points.size());
    EXPECT_GE(agreement, 0.98) << "radius " << radius;
  }
}

}  // namespace
}  // namespace landmarker
