#include "landmarker/segmentation/shafts.h"

#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace landmarker {
namespace {

constexpr double kLink = 0.25;  // the clustering tolerance

/// Points as clusters: each group of points is one cluster, in order.
struct Scene {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::vector<std::uint32_t>> clusters;

  void Add(const std::vector<std::vector<Eigen::Vector3f>>& parts) {
    std::vector<std::uint32_t> cluster;
    for (const auto& part : parts) {
      for (const Eigen::Vector3f& p : part) {
        cluster.push_back(static_cast<std::uint32_t>(points.size()));
        points.push_back(p);
      }
    }
    clusters.push_back(cluster);
  }
};

std::vector<Eigen::Vector3f> Shaft(double x, double y, double z0, double z1, std::uint64_t seed) {
  std::vector<Eigen::Vector3f> shaft;
  test::AddCylinder(shaft, x, y, 0.03, z0, z1, 0.05, 6, 0.003, seed);
  return shaft;
}

/// A sign plate 0.6 x 0.6 m facing +y just in front of the shaft at (0, 0), centred at z.
std::vector<Eigen::Vector3f> Plate(double z) {
  std::vector<Eigen::Vector3f> plate;
  for (double x = -0.3; x <= 0.3 + 1e-9; x += 0.05) {
    for (double dz = -0.3; dz <= 0.3 + 1e-9; dz += 0.05) plate.emplace_back(x, 0.05, z + dz);
  }
  return plate;
}

/// A thin straight branch from a to b, a point every 5 cm.
std::vector<Eigen::Vector3f> Branch(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  std::vector<Eigen::Vector3f> branch;
  const int n = static_cast<int>((b - a).norm() / 0.05);
  for (int k = 0; k <= n; ++k) branch.push_back(a + (b - a) * (static_cast<float>(k) / n));
  return branch;
}

/// The cluster of `out` holding point i (-1: none).
int ClusterOf(const std::vector<std::vector<std::uint32_t>>& out, std::uint32_t i) {
  for (std::size_t c = 0; c < out.size(); ++c) {
    if (std::binary_search(out[c].begin(), out[c].end(), i)) return static_cast<int>(c);
  }
  return -1;
}

// Simulated labelling drive seed 3 had it: a sign post 1.7 m from a tree, its shaft cut at
// 1.2-1.5 m, its upper part and plate joined to the tree by a low branch.
TEST(Shafts, SignPostUnderATreeGetsItsUpperShaftAndPlateBack) {
  Scene s;
  const std::vector<Eigen::Vector3f> lower = Shaft(0, 0, 0.0, 1.2, 1);
  const std::vector<Eigen::Vector3f> upper = Shaft(0, 0, 1.5, 2.5, 2), plate = Plate(2.2);
  std::vector<Eigen::Vector3f> trunk;
  test::AddCylinder(trunk, 1.7, 0.0, 0.2, 0.0, 2.5, 0.05, 16, 0.003, 3);
  const std::vector<Eigen::Vector3f> branch = Branch({1.5f, 0.0f, 1.0f}, {0.35f, 0.0f, 2.0f});
  s.Add({lower});
  s.Add({trunk, branch, upper, plate});
  const auto out = ContinueShafts(s.points, s.clusters, kLink);

  const int pole = ClusterOf(out, 0);
  ASSERT_GE(pole, 0);
  const std::uint32_t first_upper = static_cast<std::uint32_t>(lower.size() + trunk.size() + branch.size());
  const std::uint32_t end_plate = first_upper + static_cast<std::uint32_t>(upper.size() + plate.size());
  for (std::uint32_t i = first_upper; i < end_plate; ++i) EXPECT_EQ(ClusterOf(out, i), pole) << i;
  // The tree keeps its trunk and the branch up to the cylinder around the post's axis.
  const int tree = ClusterOf(out, static_cast<std::uint32_t>(lower.size()));
  ASSERT_GE(tree, 0);
  EXPECT_NE(tree, pole);
  for (std::uint32_t i = 0; i < trunk.size(); ++i) {
    EXPECT_EQ(ClusterOf(out, static_cast<std::uint32_t>(lower.size()) + i), tree);
  }
  std::size_t branch_kept = 0, branch_taken = 0;
  for (std::uint32_t k = 0; k < branch.size(); ++k) {
    const std::uint32_t i = static_cast<std::uint32_t>(lower.size() + trunk.size()) + k;
    const bool near_axis = branch[k].head<2>().norm() <= 0.4f;
    (ClusterOf(out, i) == pole ? branch_taken : branch_kept) += 1;
    if (!near_axis) {
      EXPECT_NE(ClusterOf(out, i), pole) << "branch point " << k;
    }
  }
  EXPECT_GT(branch_kept, 10u);
  EXPECT_LE(branch_taken, 2u);
  // Every point is still in exactly one cluster, and each cluster is sorted.
  std::size_t total = 0;
  for (const auto& c : out) {
    EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
    total += c.size();
  }
  EXPECT_EQ(total, s.points.size());
  // Deterministic.
  EXPECT_EQ(ContinueShafts(s.points, s.clusters, kLink), out);
}

// A trunk under its own crown is stitching's case: the crown stands on the trunk.
TEST(Shafts, ACrownStandingOnTheFragmentIsLeftToStitching) {
  Scene s;
  s.Add({Shaft(0, 0, 0.0, 1.5, 1)});
  std::vector<Eigen::Vector3f> crown = Shaft(0, 0, 1.8, 2.6, 2);
  for (double x = -1.0; x <= 1.0 + 1e-9; x += 0.1) {
    for (double y = -1.0; y <= 1.0 + 1e-9; y += 0.1) crown.emplace_back(x, y, 2.8);
  }
  s.Add({crown});
  EXPECT_EQ(ContinueShafts(s.points, s.clusters, kLink), s.clusters);
}

// A wall edge beside a post's top is not its shaft: nothing starts on the post's axis.
TEST(Shafts, ClutterBesideTheTopIsNotAContinuation) {
  Scene s;
  s.Add({Shaft(0, 0, 0.0, 1.5, 1)});
  std::vector<Eigen::Vector3f> wall;
  test::AddWall(wall, 0.25, -0.3, 4.0, 0.0, 3.0, 0.05, 0.003, 2);  // its foot 1.9 m away
  s.Add({wall});
  EXPECT_EQ(ContinueShafts(s.points, s.clusters, kLink), s.clusters);
}

TEST(Shafts, WideFragmentsAndDisabledStageChangeNothing) {
  Scene s;
  std::vector<Eigen::Vector3f> trunk;
  test::AddCylinder(trunk, 0.0, 0.0, 0.3, 0.0, 1.2, 0.05, 16, 0.003, 1);  // 0.6 m: not a shaft
  s.Add({trunk});
  std::vector<Eigen::Vector3f> tree;
  test::AddCylinder(tree, 1.7, 0.0, 0.2, 0.0, 2.5, 0.05, 16, 0.003, 3);
  const auto branch = Branch({1.5f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.6f});
  const auto upper = Shaft(0, 0, 1.5, 2.5, 2);
  s.Add({tree, branch, upper});
  EXPECT_EQ(ContinueShafts(s.points, s.clusters, kLink), s.clusters);

  Scene post;
  post.Add({Shaft(0, 0, 0.0, 1.2, 1)});
  post.Add({tree, branch, upper});
  ShaftOptions off;
  off.enabled = false;
  EXPECT_EQ(ContinueShafts(post.points, post.clusters, kLink, off), post.clusters);
  EXPECT_NE(ContinueShafts(post.points, post.clusters, kLink), post.clusters);
}

}  // namespace
}  // namespace landmarker
