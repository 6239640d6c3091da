#include "landmarker/segmentation/columns.h"

#include "landmarker/segmentation/clustering.h"
#include "landmarker/segmentation/label_instances.h"
#include "landmarker/segmentation/segment.h"
#include "holding.h"
#include "scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>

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

/// The number of points of [begin, end) in the cluster of `split` that holds most of them, and
/// that cluster's size.
// SemanticKITTI seq 07 scan 0: two 2.2 m posts 0.7 m apart stand in a fence and a hedge. Each
// post's top is the other's clutter within 2 x 0.4 m, so neither was cut out.
TEST(Columns, TwoPostsCloserThanTwiceTheRadiusAreCutOutEach) {
  std::vector<Eigen::Vector3f> points;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> x(-3.0f, 3.0f), y(-0.15f, 0.15f), z(0.0f, 1.4f);
  for (int i = 0; i < 5000; ++i) points.emplace_back(x(rng), y(rng), z(rng));
  const std::size_t first = points.size();
  test::AddCylinder(points, -0.35, 0.0, 0.05, 0.0, 2.2, 0.05, 8, 0.0, 1);
  const std::size_t second = points.size();
  test::AddCylinder(points, 0.35, 0.0, 0.05, 0.0, 2.2, 0.05, 8, 0.0, 2);
  const std::size_t end = points.size();
  ClusteringOptions clustering;
  clustering.min_points = 1;
  const auto merged = EuclideanClusters(points, clustering);
  ASSERT_EQ(merged.size(), 1u);

  ColumnOptions single;
  single.narrow_radius = 0.0;
  EXPECT_EQ(SplitColumns(points, merged, clustering.tolerance, single), merged);

  const auto split = SplitColumns(points, merged, clustering.tolerance, {});
  for (const auto& [begin, stop] : {std::pair{first, second}, std::pair{second, end}}) {
    std::vector<std::uint32_t> post(stop - begin);
    std::iota(post.begin(), post.end(), static_cast<std::uint32_t>(begin));
    const test::Holding held = test::HoldingOf(split, post);
    EXPECT_EQ(held.best_share, 1.0);                  // the whole post, alone: not both posts
    EXPECT_LT(held.best_size, (stop - begin) + 400u);  // and only the fence within 0.2 m of it
  }
}

// SemanticKITTI seq 07 scan 2: a sapling's leader rises above its crown. It is free within
// 0.4 m but not within 0.8 m, where the crown is, and the crown is not another post.
TEST(Columns, ASaplingsLeaderIsNotCutOutAtTheNarrowRadius) {
  std::vector<Eigen::Vector3f> points;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<float> angle(0.0f, 2.0f * static_cast<float>(M_PI));
  std::uniform_real_distribution<float> ring(0.5f, 1.0f), z(1.0f, 2.8f);
  for (int i = 0; i < 8000; ++i) {
    const float a = angle(rng), d = ring(rng);
    points.emplace_back(d * std::cos(a), d * std::sin(a), z(rng));
  }
  test::AddCylinder(points, 0.0, 0.0, 0.03, 0.0, 3.2, 0.05, 6, 0.0, 3);
  // Twigs join the leader to the crown, as branches do.
  for (float t = 0.0f; t <= 1.0f; t += 0.02f) {
    for (const float a : {0.0f, 2.1f, 4.2f}) points.emplace_back(0.5f * t * std::cos(a), 0.5f * t * std::sin(a), 1.5f);
  }
  ClusteringOptions clustering;
  clustering.min_points = 1;
  const auto clusters = EuclideanClusters(points, clustering);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(SplitColumns(points, clusters, clustering.tolerance, {}), clusters);
}

// Real scans: the pair of posts in the fence of seq 07 scans 0-3 (pole-labelled points at
// x 10.2-11.3 m, y 5.5-6.1 m; scan 1 labels them as one instance) becomes a cluster per post,
// and no other labelled landmark within 25 m ends in more pieces.
TEST(Columns, RealPostsInAFenceGetAClusterEach) {
  for (int scan = 0; scan < 4; ++scan) {
    test::LabelledScan real = test::ReadSeq07Scan(test::DataDir(), scan);
    if (real.points.empty()) GTEST_SKIP() << "real data not found: " << real.name;
    const std::string& name = real.name;
    const auto& labels = real.labels;
    PointCloud map;
    map.points = std::move(real.points);
    SegmentationOptions single;
    single.columns.narrow_radius = 0.0;
    const SegmentationResult before = Segment(map, single);
    const SegmentationResult after = Segment(map, {});

    const auto in_fence = [](const Eigen::Vector3f& p) {
      return p.x() > 10.0f && p.x() < 11.4f && p.y() > 5.5f && p.y() < 6.1f;
    };
    std::vector<std::uint32_t> posts[2];  // x below / above 10.7 m
    for (std::uint32_t i = 0; i < map.points.size(); ++i) {
      if ((labels[i] & 0xFFFFu) == 80u && in_fence(map.points[i])) {
        posts[map.points[i].x() < 10.7f ? 0 : 1].push_back(i);
      }
    }
    for (const auto& post : posts) {
      ASSERT_GE(post.size(), 30u) << name;
      const test::Holding was = test::HoldingOf(before, post), is = test::HoldingOf(after, post);
      EXPECT_GT(was.best_size, 10 * post.size()) << name << ": the fence's cluster";
      EXPECT_GE(is.best_share, 0.8) << name << " at x " << map.points[post[0]].x();
      EXPECT_LT(is.best_size, 3 * post.size()) << name << " at x " << map.points[post[0]].x();
    }

    LabelGroundTruthOptions gt;
    gt.range = 25.0;
    for (const auto& in : InstancesFromLabels(map.points, labels, gt)) {
      if (in_fence(in.position.cast<float>())) continue;
      EXPECT_LE(test::HoldingOf(after, in.indices).pieces, test::HoldingOf(before, in.indices).pieces)
          << name << ": " << in.class_name << " at " << in.position.transpose();
    }
  }
}

}  // namespace
}  // namespace landmarker
