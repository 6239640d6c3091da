#include "landmarker/segmentation/stems.h"

#include "landmarker/segmentation/clustering.h"
#include "landmarker/segmentation/label_instances.h"
#include "landmarker/segmentation/segment.h"
#include "holding.h"
#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace landmarker {
namespace {

/// Index ranges of the parts of a synthetic scene.
struct Range {
  std::size_t begin = 0, end = 0;
  bool Has(std::uint32_t i) const { return i >= begin && i < end; }
  std::size_t size() const { return end - begin; }
};

/// Leaves: points in a shell of a ball (radius 0.8-1 x r) around `c`.
void AddCrown(std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& c, float r, int n,
              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::uniform_real_distribution<float> u(0.8f, 1.0f);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f d(g(rng), g(rng), g(rng));
    points.push_back(c + r * u(rng) * d.normalized());
  }
}

/// A thin straight rod from a to b, a point every 2 cm with 1 cm of noise.
void AddRod(std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
            std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-0.01f, 0.01f);
  const int n = static_cast<int>((b - a).norm() / 0.02f);
  for (int i = 0; i <= n; ++i) {
    points.push_back(a + (b - a) * (static_cast<float>(i) / static_cast<float>(n)) +
                     Eigen::Vector3f(u(rng), u(rng), u(rng)));
  }
}

/// A tree at (0, 0): trunk (radius 0.2 m, to 2.6 m), a low branch leaving it at 1 m, and a crown
/// of leaves around (0, 0, 4) of radius 1.8 m.
struct TreeScene {
  std::vector<Eigen::Vector3f> points;
  Range trunk, branch, crown;
};

TreeScene Tree() {
  TreeScene s;
  s.trunk.begin = s.points.size();
  test::AddCylinder(s.points, 0.0, 0.0, 0.2, 0.0, 2.6, 0.04, 24, 0.01, 1);
  s.trunk.end = s.branch.begin = s.points.size();
  // 30 degrees up, away from where the pole of PoleBesideTree stands.
  AddRod(s.points, {-0.2f, 0.0f, 1.0f}, {-1.5f, 0.0f, 1.75f}, 2);
  s.branch.end = s.crown.begin = s.points.size();
  AddCrown(s.points, {0.0f, 0.0f, 4.0f}, 1.8f, 20000, 3);
  s.crown.end = s.points.size();
  return s;
}

/// The tree and a lamp post 0.8 m from its trunk, rising through the crown's edge.
struct PoleBesideTree : TreeScene {
  Range pole;
};

PoleBesideTree PoleAndTree() {
  PoleBesideTree s;
  static_cast<TreeScene&>(s) = Tree();
  s.pole.begin = s.points.size();
  test::AddCylinder(s.points, 0.8, 0.0, 0.06, 0.0, 5.0, 0.04, 8, 0.005, 4);
  s.pole.end = s.points.size();
  return s;
}

std::vector<std::uint32_t> All(const std::vector<Eigen::Vector3f>& points) {
  std::vector<std::uint32_t> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  return all;
}

std::size_t CountIn(const std::vector<std::uint32_t>& part, const Range& r) {
  return static_cast<std::size_t>(std::count_if(part.begin(), part.end(), [&](auto i) { return r.Has(i); }));
}

TEST(Stems, APoleBesideATreeIsSplitOffAlongTheCrownItTouches) {
  const PoleBesideTree s = PoleAndTree();
  ClusteringOptions clustering;
  clustering.min_points = 1;
  const auto merged = EuclideanClusters(s.points, clustering);
  ASSERT_EQ(merged.size(), 1u);  // the crown joins them

  const auto stems = FindStems(s.points, merged[0]);
  ASSERT_EQ(stems.size(), 2u);
  // Ordered by x: the trunk (seen all around: its centre is the axis), then the pole.
  EXPECT_LT(stems[0].norm(), 0.05);
  EXPECT_LT((stems[1] - Eigen::Vector2d(0.8, 0.0)).norm(), 0.05);

  const auto parts = SplitStems(s.points, merged, clustering.tolerance);
  ASSERT_EQ(parts.size(), 2u);
  const auto& tree = CountIn(parts[0], s.trunk) > 0 ? parts[0] : parts[1];
  const auto& pole = &tree == &parts[0] ? parts[1] : parts[0];
  EXPECT_EQ(CountIn(tree, s.trunk), s.trunk.size());
  EXPECT_EQ(CountIn(tree, s.branch), s.branch.size());
  EXPECT_EQ(CountIn(pole, s.trunk), 0u);
  // The pole keeps its whole shaft. The crown is shared out along the paths through it: the
  // pole enters it 0.8 m from the trunk and takes the leaves on its side (36 % here).
  EXPECT_EQ(CountIn(pole, s.pole), s.pole.size());
  EXPECT_GT(CountIn(tree, s.crown), 0.55 * static_cast<double>(s.crown.size()));
  EXPECT_GT(CountIn(pole, s.crown), 0u);
  EXPECT_TRUE(std::is_sorted(pole.begin(), pole.end()));
  EXPECT_TRUE(std::is_sorted(tree.begin(), tree.end()));
}

TEST(Stems, ATreeWithALowBranchIsOneStem) {
  const TreeScene s = Tree();
  const auto all = All(s.points);
  EXPECT_EQ(FindStems(s.points, all).size(), 1u);
  const auto parts = SplitStems(s.points, {all}, 0.25);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0], all);
}

TEST(Stems, ATrunkSeenFromOneSideWithWeedsAtItsFootIsOneStem) {
  std::vector<Eigen::Vector3f> points;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> a(-1.3f, 1.3f), z(0.0f, 3.0f), n(-0.01f, 0.01f);
  for (int i = 0; i < 4000; ++i) {  // the half of a 0.5 m trunk facing the sensor
    const float t = a(rng);
    points.emplace_back(0.25f * std::cos(t) + n(rng), 0.25f * std::sin(t) + n(rng), z(rng));
  }
  std::uniform_real_distribution<float> wx(-0.6f, 0.6f), wz(0.0f, 0.35f);
  for (int i = 0; i < 1500; ++i) points.emplace_back(wx(rng), wx(rng), wz(rng));
  AddCrown(points, {0.0f, 0.0f, 4.5f}, 1.6f, 8000, 12);
  EXPECT_EQ(FindStems(points, All(points)).size(), 1u);
}

TEST(Stems, APoleAgainstAWallIsNotSplitFromIt) {
  // A wall is wider than any stem, and the pole touching it is part of the same wide group:
  // no stem at all, nothing to split.
  std::vector<Eigen::Vector3f> points;
  test::AddWall(points, 0.0, -1.5, 1.5, 0.0, 3.0, 0.05, 0.005, 21);
  test::AddCylinder(points, 0.15, 0.0, 0.06, 0.0, 4.0, 0.04, 8, 0.0, 22);
  const auto all = All(points);
  EXPECT_TRUE(FindStems(points, all).empty());
  EXPECT_EQ(SplitStems(points, {all}, 0.25).size(), 1u);
}

/// Two posts `spacing` apart under one sign board from 2 m to `top`.
std::vector<Eigen::Vector3f> TwoPostSign(double spacing, double top, Range& left) {
  std::vector<Eigen::Vector3f> points;
  left.begin = points.size();
  test::AddCylinder(points, 0.0, 0.0, 0.04, 0.0, 2.0, 0.03, 8, 0.0, 31);
  left.end = points.size();
  test::AddCylinder(points, spacing, 0.0, 0.04, 0.0, 2.0, 0.03, 8, 0.0, 32);
  for (double x = -0.2; x <= spacing + 0.2; x += 0.03) {
    for (double z = 2.0; z <= top; z += 0.03) points.emplace_back(x, -0.06, z);
  }
  return points;
}

TEST(Stems, TwoPostsUnderOneBoardBecomeTwoClusters) {
  Range left;
  const auto points = TwoPostSign(1.0, 2.8, left);
  const auto all = All(points);
  const auto parts = SplitStems(points, {all}, 0.25);
  ASSERT_EQ(parts.size(), 2u);
  const auto& with_left = CountIn(parts[0], left) > 0 ? parts[0] : parts[1];
  EXPECT_EQ(CountIn(with_left, left), left.size());
  // The board is shared out: each post takes the half above it.
  const double share = static_cast<double>(with_left.size()) / static_cast<double>(points.size());
  EXPECT_NEAR(share, 0.5, 0.05);
}

TEST(Stems, LowClustersAndCloseStemsAreLeftWhole) {
  Range left;
  StemOptions o;
  // Lower than min_cluster_height (2.5 m): shrubs and saplings.
  const auto low = TwoPostSign(1.0, 2.3, left);
  EXPECT_TRUE(FindStems(low, All(low), o).empty());
  EXPECT_EQ(SplitStems(low, {All(low)}, 0.25, o).size(), 1u);
  // Stems closer than min_separation are one.
  const auto close = TwoPostSign(0.45, 2.8, left);
  EXPECT_EQ(FindStems(close, All(close), o).size(), 1u);
  o.min_separation = 0.4;
  EXPECT_EQ(FindStems(close, All(close), o).size(), 2u);
  // Narrower than min_cluster_width: never looked at.
  o.min_cluster_width = 2.0;
  EXPECT_TRUE(FindStems(close, All(close), o).empty());
}

TEST(Stems, AClusterSpanningKilometresIsLeftWhole) {
  // Two posts under a board, and a stray point 20 km away in the same (bad) cluster.
  Range left;
  auto points = TwoPostSign(1.0, 2.8, left);
  points.emplace_back(20000.0f, 0.0f, 1.0f);
  EXPECT_TRUE(FindStems(points, All(points)).empty());
  EXPECT_EQ(SplitStems(points, {All(points)}, 0.01).size(), 1u);
}

TEST(Stems, AStitchedOnFragmentGoesToTheStemNearestInXy) {
  PoleBesideTree s = PoleAndTree();
  // A piece of the pole's top, 1 m above the rest: joined by stitching, not by any path.
  const std::size_t top = s.points.size();
  test::AddCylinder(s.points, 0.8, 0.0, 0.06, 6.0, 6.5, 0.04, 8, 0.0, 41);
  const auto parts = SplitStems(s.points, {All(s.points)}, 0.25);
  ASSERT_EQ(parts.size(), 2u);
  const auto& pole = CountIn(parts[0], s.pole) > 0 ? parts[0] : parts[1];
  EXPECT_EQ(CountIn(pole, Range{top, s.points.size()}), s.points.size() - top);
}

TEST(Stems, SameInputSameOutputAndDisabledIsIdentity) {
  const PoleBesideTree s = PoleAndTree();
  const std::vector<std::vector<std::uint32_t>> clusters{All(s.points)};
  EXPECT_EQ(SplitStems(s.points, clusters, 0.25), SplitStems(s.points, clusters, 0.25));
  StemOptions off;
  off.enabled = false;
  EXPECT_EQ(SplitStems(s.points, clusters, 0.25, off), clusters);
  EXPECT_TRUE(SplitStems(s.points, {}, 0.25).empty());
}

TEST(Stems, OptionsCheckNamesTheKey) {
  StemOptions o;
  EXPECT_TRUE(o.Check().empty());
  o.slice_high = o.slice_low;
  ASSERT_EQ(o.Check().size(), 1u);
  EXPECT_NE(o.Check()[0].find("slice_high"), std::string::npos);
  o = {};
  o.min_span = 1.5;
  ASSERT_FALSE(o.Check().empty());
  EXPECT_NE(o.Check()[0].find("min_span"), std::string::npos);
}

TEST(Stems, TheFrontEndGivesThePoleAndTheTreeAClusterEach) {
  const PoleBesideTree s = PoleAndTree();
  PointCloud map;
  test::AddPlane(map.points, -4, 4, -4, 4, 0.0, 0.08, 0.01, 51);
  const auto offset = static_cast<std::uint32_t>(map.size());
  map.points.insert(map.points.end(), s.points.begin(), s.points.end());
  auto holding = [&](const SegmentationResult& r, const Range& part) {
    int n = 0;
    for (const auto& c : r.clusters) {
      n += std::any_of(c.indices.begin(), c.indices.end(), [&](auto i) {
        return i >= offset && part.Has(i - offset);
      });
    }
    return n;
  };
  SegmentationOptions off;
  off.stems.enabled = false;
  const SegmentationResult merged = Segment(map, off);
  const SegmentationResult split = Segment(map, {});
  EXPECT_EQ(split.clusters.size(), merged.clusters.size() + 1);
  // Without stems one cluster holds both trunk and pole; with them, no cluster does.
  for (const auto* r : {&merged, &split}) {
    int both = 0;
    for (const auto& c : r->clusters) {
      const bool trunk = std::any_of(c.indices.begin(), c.indices.end(), [&](auto i) { return i >= offset && s.trunk.Has(i - offset); });
      const bool pole = std::any_of(c.indices.begin(), c.indices.end(), [&](auto i) { return i >= offset && s.pole.Has(i - offset); });
      both += trunk && pole;
    }
    EXPECT_EQ(both, r == &merged ? 1 : 0);
  }
  EXPECT_EQ(holding(split, s.pole), 1);
  EXPECT_EQ(holding(split, s.trunk), 1);
  EXPECT_TRUE(std::any_of(split.stages.begin(), split.stages.end(),
                          [](const StageReport& st) { return st.name == "stems"; }));
}

// Real scans: trees with shoots, hedges and fences are full of small vertical things. Stem
// splitting must not cut a labelled landmark apart: no instance within 25 m has its points in
// more clusters (of at least 20 % of its points) than without it.
TEST(Stems, RealScansKeepEveryLabelledLandmarkInOnePiece) {
  for (int scan = 0; scan < 4; ++scan) {
    test::LabelledScan real = test::ReadSeq07Scan(test::DataDir(), scan);
    if (real.points.empty()) GTEST_SKIP() << "real data not found: " << real.name;
    const std::string& name = real.name;
    PointCloud map;
    map.points = std::move(real.points);
    LabelGroundTruthOptions gt;
    gt.range = 25.0;
    const auto instances = InstancesFromLabels(map.points, real.labels, gt);
    ASSERT_FALSE(instances.empty());
    SegmentationOptions off;
    off.stems.enabled = false;
    const SegmentationResult without = Segment(map, off);
    const SegmentationResult with = Segment(map, {});
    auto pieces = [](const SegmentationResult& r, const LabelledInstance& in) {
      return test::HoldingOf(r, in.indices).pieces;
    };
    for (const auto& in : instances) {
      EXPECT_LE(pieces(with, in), pieces(without, in))
          << name << ": " << in.class_name << " at " << in.position.transpose();
    }
  }
}

}  // namespace
}  // namespace landmarker
