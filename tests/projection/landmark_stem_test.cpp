// Known answers of the stem rules of cluster landmarks through BuildLandmarkScene. Foot trim
// (projection.foot_band_m): weeds at a sign post's foot that joined its detect cluster are left
// out of the landmark's points, the post's own points (foot included) and its board stay, and
// the stem is found from the cluster even when the landmark's base xy (detect's centroid) lies
// off it. Stem fill (projection.stem_fill): the post's map points that DoN left out of the
// cluster come back, the weeds and the ground do not.
#include "landmarker/projection/landmark_points.h"
#include "mini_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

namespace landmarker {
namespace {

using test::MiniWorld;

constexpr int kPost = 1;
constexpr int kWeeds = 7;   // clutter: in the cluster, not the landmark
constexpr int kClusterId = 4;
const Eigen::Vector3d kPostBase(12, 0, 0);

struct Scene {
  PointCloud map;
  PointCloud clusters;      ///< detect's clusters.pcd: the post, its board and the weeds
  LandmarkSet landmarks;
  std::map<std::tuple<float, float, float>, int> instance_of;  ///< by point
};

Scene MakeSignPostInWeeds() {
  MiniWorld w;
  w.AddGround();
  w.AddCylinder(kPostBase, 0.04, 3.0, kPost);
  // The board hangs to one side, so the cluster's centroid is 0.3 m off the post.
  w.AddBox(kPostBase + Eigen::Vector3d(-0.05, 0.0, 2.2), kPostBase + Eigen::Vector3d(0.0, 0.9, 2.9),
           kPost);
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(-0.25, 0.1, 0.1), Eigen::Vector3d(-0.1, -0.3, 0.15),
                                   Eigen::Vector3d(-0.2, 0.35, 0.05)}) {
    w.AddSphere(kPostBase + d, 0.18, kWeeds);
  }
  Scene s;
  for (double y : {-6.0, -3.0, 3.0}) w.Scan({0.0, y, 1.73}, -60, 60, 0.1, -20, 20, 0.4, 40.0, s.map);
  ExtraChannel cluster{"cluster", {}};
  for (std::size_t i = 0; i < s.map.size(); ++i) {
    const int instance = static_cast<int>(s.map.label[i] >> 16);
    const Eigen::Vector3f& p = s.map.points[i];
    s.instance_of[{p.x(), p.y(), p.z()}] = instance;
    if (instance != kPost && instance != kWeeds) continue;
    s.clusters.points.push_back(p);
    cluster.values.push_back(static_cast<float>(kClusterId));
  }
  s.clusters.extra = {cluster};
  Landmark post;
  post.id = 1;
  post.class_name = "pole";
  post.cluster_id = kClusterId;
  post.base = kPostBase + Eigen::Vector3d(0.0, 0.3, 0.0);  // detect's base: the centroid's xy
  post.centroid = post.base + Eigen::Vector3d(0, 0, 1.8);
  post.height = 2.9;
  post.diameter = 0.08;
  s.landmarks.landmarks = {post};
  return s;
}

// How many of `points` belong to each instance.
std::map<int, int> CountInstances(const Scene& s, const std::vector<Eigen::Vector3f>& points) {
  std::map<int, int> count;
  for (const auto& p : points) ++count[s.instance_of.at({p.x(), p.y(), p.z()})];
  return count;
}

// How many of the landmark's points belong to each instance.
std::map<int, int> CountByInstance(const Scene& s, const ProjectionOptions& o) {
  const MapIndex index = BuildMapIndex(s.map, o);
  const LandmarkScene scene = BuildLandmarkScene(s.landmarks, s.map, index, &s.clusters, o);
  return CountInstances(s, scene.clouds.at(0).points);
}

ProjectionOptions NoGrowth(double foot_band, bool stem_fill = false) {
  ProjectionOptions o;
  o.landmark_points = "clusters";
  o.grow_reach_m = 0.0;  // only the cluster's own points
  o.foot_band_m = foot_band;
  o.stem_fill = stem_fill;
  return o;
}

TEST(FootTrim, WeedsAtThePostsFootLeaveItsPointsAndThePostStays) {
  const Scene s = MakeSignPostInWeeds();
  std::map<int, int> in_cluster = CountInstances(s, s.clusters.points);
  ASSERT_GT(in_cluster[kWeeds], 50);
  ASSERT_GT(in_cluster[kPost], 100);

  // Without the trim every cluster point is the landmark's, the weeds too.
  EXPECT_EQ(CountByInstance(s, NoGrowth(0.0)), in_cluster);

  const std::map<int, int> trimmed = CountByInstance(s, NoGrowth(0.4));
  EXPECT_EQ(trimmed.count(kWeeds), 0u);
  EXPECT_EQ(trimmed.at(kPost), in_cluster[kPost]);  // the post's foot and its board included
}

TEST(FootTrim, AClusterWithoutAStemAboveTheBandIsLeftAsItIs) {
  Scene s = MakeSignPostInWeeds();
  // Only the foot band's points: nothing above it to measure a stem on.
  PointCloud low;
  ExtraChannel cluster{"cluster", {}};
  for (const auto& p : s.clusters.points) {
    if (p.z() >= 0.4) continue;
    low.points.push_back(p);
    cluster.values.push_back(static_cast<float>(kClusterId));
  }
  low.extra = {cluster};
  s.clusters = low;
  std::map<int, int> in_cluster = CountInstances(s, s.clusters.points);
  EXPECT_EQ(CountByInstance(s, NoGrowth(0.4)), in_cluster);
}

TEST(StemFill, ThePostsPointsThatDonLeftOutComeBackTheWeedsAndTheGroundDoNot) {
  Scene s = MakeSignPostInWeeds();
  // DoN kept the post only below 0.9 m and at its board: its shaft between is missing.
  PointCloud holed;
  ExtraChannel cluster{"cluster", {}};
  int post_in_map = 0;
  for (const auto& p : s.map.points) post_in_map += s.instance_of.at({p.x(), p.y(), p.z()}) == kPost;
  for (const auto& p : s.clusters.points) {
    if (p.z() > 0.9 && p.z() < 2.2) continue;
    holed.points.push_back(p);
    cluster.values.push_back(static_cast<float>(kClusterId));
  }
  holed.extra = {cluster};
  s.clusters = holed;
  const std::map<int, int> in_cluster = CountInstances(s, s.clusters.points);
  ASSERT_LT(in_cluster.at(kPost), post_in_map - 50);

  EXPECT_EQ(CountByInstance(s, NoGrowth(0.4, false)).at(kPost), in_cluster.at(kPost));
  const std::map<int, int> filled = CountByInstance(s, NoGrowth(0.4, true));
  // Every post point is back: the shaft from the stem's cylinder, foot and board from the cluster.
  EXPECT_EQ(filled.at(kPost), post_in_map);
  EXPECT_EQ(filled.count(kWeeds), 0u);
  EXPECT_EQ(filled.count(0), 0u);  // no ground
}

}  // namespace
}  // namespace landmarker
