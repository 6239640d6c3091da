#include "landmarker/segmentation/columns.h"

#include "landmarker/segmentation/clustering.h"
#include "scenes.h"

#include <gtest/gtest.h>

#include <random>

namespace landmarker {
namespace {

/// A 1.2 m high hedge (a noisy box 4 m x 1 m) with a 2.5 m pole standing in it at (0, 0).
std::vector<Eigen::Vector3f> PoleInHedge(std::size_t& pole_begin) {
  std::vector<Eigen::Vector3f> points;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> x(-2.0f, 2.0f), y(-0.5f, 0.5f), z(0.0f, 1.2f);
  for (int i = 0; i < 6000; ++i) points.emplace_back(x(rng), y(rng), z(rng));
  pole_begin = points.size();
  test::AddCylinder(points, 0.0, 0.0, 0.08, 0.0, 2.5, 0.05, 12, 0.0, 1);
  return points;
}

TEST(Columns, PoleIsCutOutOfTheHedgeItStandsIn) {
  std::size_t pole_begin = 0;
  const auto points = PoleInHedge(pole_begin);
  ClusteringOptions clustering;
  clustering.min_points = 1;
  const auto merged = EuclideanClusters(points, clustering);
  ASSERT_EQ(merged.size(), 1u);  // one tolerance cannot separate them
  const auto split = SplitColumns(points, merged, clustering.tolerance, {});
  ASSERT_GE(split.size(), 2u);
  // One cluster holds the whole pole and little of the hedge.
  int found = 0;
  for (const auto& c : split) {
    std::size_t pole = 0;
    for (auto i : c) pole += i >= pole_begin;
    if (pole == points.size() - pole_begin) {
      ++found;
      EXPECT_LT(c.size() - pole, 0.2 * static_cast<double>(6000));  // hedge inside the radius only
    }
  }
  EXPECT_EQ(found, 1);
}

TEST(Columns, TreeCrownAndNarrowClustersAreLeftAlone) {
  // A crown: a dense ball of leaves, no narrow top with free space around it.
  std::vector<Eigen::Vector3f> points;
  std::mt19937_64 rng(7);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector3f d(g(rng), g(rng), g(rng));
    points.push_back(Eigen::Vector3f(0, 0, 4) + 2.0f * d.normalized() * std::cbrt(std::uniform_real_distribution<float>(0, 1)(rng)));
  }
  const std::size_t crown = points.size();
  test::AddCylinder(points, 10, 0, 0.1, 0.0, 3.0, 0.05, 12, 0.0, 2);
  ClusteringOptions clustering;
  clustering.min_points = 1;
  const auto clusters = EuclideanClusters(points, clustering);
  ASSERT_EQ(clusters.size(), 2u);
  const auto split = SplitColumns(points, clusters, clustering.tolerance, {});
  EXPECT_EQ(split, clusters);
  EXPECT_EQ(split[1].front(), crown);
  ColumnOptions off;
  off.enabled = false;
  EXPECT_EQ(SplitColumns(points, clusters, 0.25, off), clusters);
}

}  // namespace
}  // namespace landmarker
