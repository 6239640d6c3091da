// Known answers of landmark point growth (projection.grow_*) through BuildLandmarkScene: a tree
// given by its trunk (as a landmarks.json from a survey or from labels would give it) grows into
// its branch and crown as far as the reach; the ground, a car parked against the trunk, a facade
// behind a pole and other landmarks' points stay out; labelled landmarks do not grow; a
// landmark far from every scan position steps as far as the scan lines lie apart there.
#include "landmarker/projection/landmark_points.h"
#include "mini_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace landmarker {
namespace {

using test::MiniWorld;

constexpr int kTree = 1;
constexpr int kPole = 2;
const Eigen::Vector3d kTreeBase(10, 0, 0);
const Eigen::Vector3d kPoleBase(10, 4, 0);

// Instance id of a map point (high 16 bits of its label).
int InstanceOf(const PointCloud& map, std::size_t i) {
  return static_cast<int>(map.label[i] >> 16);
}

struct Street {
  PointCloud map;
  LandmarkSet landmarks;
};

// The three scans along the street that every test map is made of.
PointCloud ScanFromTheStreet(const MiniWorld& w) {
  PointCloud map;
  for (double x : {2.0, 5.0, 8.0}) w.Scan({x, 1.0, 1.73}, -80, 80, 0.3, -24, 26, 0.5, 40.0, map);
  return map;
}

// The tree as a survey or labels list it: by its trunk.
Landmark TreeByItsTrunk(double height, double centroid_z) {
  Landmark tree;
  tree.id = kTree;
  tree.class_name = "tree";
  tree.base = kTreeBase;
  tree.centroid = kTreeBase + Eigen::Vector3d(0, 0, centroid_z);
  tree.height = height;
  tree.diameter = 0.4;
  return tree;
}

// Ground; a tree (trunk, one rising branch, a crown wider than any trunk cylinder); a car parked
// 0.15 m from the trunk; a pole in front of a facade. The landmarks list the tree by its trunk
// only.
Street MakeStreet() {
  MiniWorld w;
  w.AddGround();
  w.AddCylinder(kTreeBase, 0.2, 3.0, kTree);
  w.AddCapsule(kTreeBase + Eigen::Vector3d(0, 0.15, 1.8),
               kTreeBase + Eigen::Vector3d(-0.3, 1.3, 2.8), 0.03, kTree);
  // The crown as leaf clumps: a scattered volume (a smooth sphere would be a planar surface,
  // which growth does not enter).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 120;) {
    const Eigen::Vector3d d(unit(rng), unit(rng), unit(rng));
    if (d.norm() > 1.0) continue;
    w.AddSphere(kTreeBase + Eigen::Vector3d(0, 0, 4.0) + 1.25 * d, 0.15, kTree);
    ++n;
  }
  // A facade 0.1 m behind the pole: planar, so the pole does not grow into it.
  w.AddBox(kPoleBase + Eigen::Vector3d(0.18, -3.0, 0.0), kPoleBase + Eigen::Vector3d(0.5, 3.0, 6.0),
           0);
  w.AddBox(kTreeBase + Eigen::Vector3d(-1.0, -2.5, 0.0),
           kTreeBase + Eigen::Vector3d(1.0, -0.35, 1.4), 0);
  w.AddCylinder(kPoleBase, 0.08, 4.0, kPole);
  Street s;
  s.map = ScanFromTheStreet(w);
  const Landmark tree = TreeByItsTrunk(5.4, 2.5);
  Landmark pole = tree;
  pole.id = kPole;
  pole.class_name = "pole";
  pole.base = kPoleBase;
  pole.centroid = kPoleBase + Eigen::Vector3d(0, 0, 2.0);
  pole.height = 4.0;
  pole.diameter = 0.16;
  s.landmarks.landmarks = {tree, pole};
  return s;
}

// The map's own instance id at each of `points` (they are map points: look them up exactly).
std::vector<int> InstancesOf(const PointCloud& map, const std::vector<Eigen::Vector3f>& points) {
  std::map<std::tuple<float, float, float>, int> by_point;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const Eigen::Vector3f& p = map.points[i];
    by_point.emplace(std::make_tuple(p.x(), p.y(), p.z()), InstanceOf(map, i));
  }
  std::vector<int> out;
  for (const auto& p : points) {
    const auto it = by_point.find(std::make_tuple(p.x(), p.y(), p.z()));
    out.push_back(it == by_point.end() ? -1 : it->second);
  }
  return out;
}

ProjectionOptions Cylinder(double reach) {
  ProjectionOptions o;
  o.landmark_points = "cylinder";
  o.cylinder_margin_m = 0.05;  // the car's side stays outside the trunk's cylinder
  o.grow_reach_m = reach;
  return o;
}

LandmarkScene Build(const Street& s, const ProjectionOptions& o) {
  const MapIndex index = BuildMapIndex(s.map, o);
  return BuildLandmarkScene(s.landmarks, s.map, index, nullptr, o);
}

double RadiusFromTrunk(const Eigen::Vector3f& p) {
  return std::hypot(p.x() - kTreeBase.x(), p.y() - kTreeBase.y());
}

TEST(LandmarkGrowth, ATreeGivenByItsTrunkGrowsIntoItsBranchAndCrownOnly) {
  const Street s = MakeStreet();
  ASSERT_GT(s.map.size(), 10000u);
  std::size_t tree_points_high = 0;  // the tree's map points above the growth height
  for (std::size_t i = 0; i < s.map.size(); ++i) {
    if (InstanceOf(s.map, i) == kTree && s.map.points[i].z() >= 1.5f) ++tree_points_high;
  }

  const LandmarkScene bare = Build(s, Cylinder(0.0));
  for (const auto& p : bare.clouds[0].points) EXPECT_LE(RadiusFromTrunk(p), 0.26);

  const LandmarkScene grown = Build(s, Cylinder(3.0));
  const LandmarkCloud& tree = grown.clouds[0];
  const std::size_t own = bare.clouds[0].points.size();  // grown points follow the own ones
  ASSERT_GT(tree.points.size(), own + 500);
  // Everything it took is the tree's: no ground, car, facade or pole point.
  const std::vector<Eigen::Vector3f> taken(tree.points.begin() + static_cast<std::ptrdiff_t>(own),
                                           tree.points.end());
  const std::vector<int> ids = InstancesOf(s.map, taken);
  for (std::size_t n = 0; n < ids.size(); ++n) {
    EXPECT_EQ(ids[n], kTree) << "point " << taken[n].transpose();
  }
  std::size_t high = 0;
  for (const auto& p : tree.points) high += p.z() >= 1.5f ? 1 : 0;
  // ... and most of the tree above 1.5 m: the clumps that touch the branch, the trunk or each
  // other. Which clumps touch in the scan varies with rounding (84 % built with GCC -O2, 65 %
  // with clang -O1).
  EXPECT_GE(high, static_cast<std::size_t>(0.5 * tree_points_high));
  ASSERT_EQ(tree.footprint.size(), tree.points.size());
  ASSERT_EQ(tree.normal.size(), tree.points.size());
  EXPECT_GT(tree.hi.y(), 1.0f);  // bounds follow the grown points (branch and crown)
}

TEST(LandmarkGrowth, GrowthStopsAtItsReach) {
  // Every grown point is within the reach plus one step of an own point, and own points lie in
  // the trunk's cylinder (radius 0.25 m): with a reach of 0.5 m nothing further than 0.95 m from
  // the trunk's axis, with 3 m the branch's tip (1.3 m out) and crown clumps beyond.
  const Street s = MakeStreet();
  const LandmarkScene near = Build(s, Cylinder(0.5)), far = Build(s, Cylinder(3.0));
  double short_reach = 0.0, long_reach = 0.0;
  for (const auto& p : near.clouds[0].points)
    short_reach = std::max(short_reach, RadiusFromTrunk(p));
  for (const auto& p : far.clouds[0].points) long_reach = std::max(long_reach, RadiusFromTrunk(p));
  EXPECT_GT(short_reach, 0.5);
  EXPECT_LE(short_reach, 0.25 + 0.5 + 0.2);
  EXPECT_GT(long_reach, 1.2);
}

TEST(LandmarkGrowth, OtherLandmarksKeepTheirPointsAndLabelledLandmarksDoNotGrow) {
  const Street s = MakeStreet();
  const LandmarkScene grown = Build(s, Cylinder(3.0));
  const LandmarkScene bare = Build(s, Cylinder(0.0));
  const auto& pole = grown.clouds[1].points;
  const std::vector<Eigen::Vector3f> taken(
      pole.begin() + static_cast<std::ptrdiff_t>(bare.clouds[1].points.size()), pole.end());
  for (int id : InstancesOf(s.map, taken)) EXPECT_EQ(id, kPole);  // not the facade behind it
  // The tree grew into none of the pole's points.
  for (const auto& p : grown.clouds[0].points)
    EXPECT_GT((p - kPoleBase.cast<float>()).head<2>().norm(), 0.3f);

  ProjectionOptions labels = Cylinder(3.0);
  labels.landmark_points = "labels";
  ProjectionOptions labels_bare = labels;
  labels_bare.grow_reach_m = 0.0;
  const LandmarkScene a = Build(s, labels), b = Build(s, labels_bare);
  ASSERT_EQ(a.clouds.size(), b.clouds.size());
  for (std::size_t k = 0; k < a.clouds.size(); ++k) {
    EXPECT_EQ(a.clouds[k].points.size(), b.clouds[k].points.size());
  }
}

TEST(LandmarkGrowth, ABaseAboveTheGroundDoesNotLiftTheGrowthFloor) {
  // A far tree's cluster may start where its low branches do, 1.3 m above the ground (detect's
  // ground ring then sees the branches): growing only above that base + 1.5 m missed its
  // branch (1.8-2.8 m here). The floor comes from the level map points around the base.
  Street s = MakeStreet();
  const LandmarkScene true_base = Build(s, Cylinder(3.0));
  s.landmarks.landmarks[0].base.z() = 1.3;
  const LandmarkScene lifted = Build(s, Cylinder(3.0));
  const auto branch_points = [](const LandmarkCloud& tree) {
    std::size_t n = 0;
    for (const auto& p : tree.points) n += p.z() < 2.8f && RadiusFromTrunk(p) > 0.4 ? 1 : 0;
    return n;
  };
  EXPECT_GT(branch_points(true_base.clouds[0]), 10u);
  EXPECT_EQ(branch_points(lifted.clouds[0]), branch_points(true_base.clouds[0]));
  // Nothing below the true floor (ground + 1.5 m) was grown: the car beside the trunk stays out.
  const std::size_t own = Build(s, Cylinder(0.0)).clouds[0].points.size();
  for (std::size_t n = own; n < lifted.clouds[0].points.size(); ++n) {
    EXPECT_GE(lifted.clouds[0].points[n].z(), 1.5f - 0.01f);
  }
}

TEST(LandmarkGrowth, ABranchLeavingTheUnseenSideOfATrunkGrowsFromTheFittedStem) {
  // Seen from one side only, a trunk's map points lie on its front; a branch that leaves its
  // back starts a trunk's width away from all of them, further than one growth step (the map's
  // trunk voxels are planar too). Growth also starts from the fitted stem's surface, which
  // the branch touches. Simulated drive 2: tree GT 19's detected masks missed such a branch
  // (box IoU 0.57; 0.89 with it).
  MiniWorld w;
  w.AddGround();
  w.AddCylinder(kTreeBase, 0.2, 3.5, kTree);
  // Behind the trunk as the scans see it (they stand at x < 10, y = 1): from 0.3 m off its
  // axis, leaving towards +x, -y and rising.
  const Eigen::Vector3d away = Eigen::Vector3d(1.0, -1.0, 0.0).normalized();
  w.AddCapsule(kTreeBase + 0.3 * away + Eigen::Vector3d(0, 0, 2.0),
               kTreeBase + 1.5 * away + Eigen::Vector3d(0, 0, 2.6), 0.03, kTree);
  Street s;
  s.map = ScanFromTheStreet(w);
  s.landmarks.landmarks = {TreeByItsTrunk(3.5, 1.75)};

  std::size_t branch_in_map = 0;
  for (std::size_t i = 0; i < s.map.size(); ++i) {
    branch_in_map += InstanceOf(s.map, i) == kTree && RadiusFromTrunk(s.map.points[i]) > 0.3 ? 1 : 0;
  }
  ASSERT_GT(branch_in_map, 20u);  // the scans see the branch beyond the trunk's silhouette
  const auto branch_points = [](const LandmarkCloud& cloud) {
    std::size_t n = 0;
    for (const auto& p : cloud.points) n += RadiusFromTrunk(p) > 0.3 ? 1 : 0;
    return n;
  };
  ProjectionOptions o = Cylinder(3.0);
  const LandmarkScene from_stem = Build(s, o);
  o.grow_from_stem = false;
  const LandmarkScene from_points = Build(s, o);
  o.grow_reach_m = 0.0;
  const std::size_t own = Build(s, o).clouds[0].points.size();
  EXPECT_EQ(branch_points(from_points.clouds[0]), 0u);
  // Most of it (63 of 73 map points; the rest are patches further than a step from the others).
  EXPECT_GE(branch_points(from_stem.clouds[0]), 0.8 * static_cast<double>(branch_in_map));
  const auto& grown = from_stem.clouds[0].points;
  ASSERT_GT(grown.size(), own);
  for (int id : InstancesOf(s.map, {grown.begin() + static_cast<std::ptrdiff_t>(own), grown.end()})) {
    EXPECT_EQ(id, kTree);
  }
}

TEST(LandmarkGrowth, TheStemIsFittedWithoutTheGrownPoints) {
  // Growth takes branches and crown edges, not the stem; on a sparse far trunk (KITTI tree #15)
  // a few grown points beside it changed where the fitted stem ended.
  const Street s = MakeStreet();
  const LandmarkScene grown = Build(s, Cylinder(3.0)), bare = Build(s, Cylinder(0.0));
  ASSERT_GT(grown.clouds[0].points.size(), bare.clouds[0].points.size());
  const auto& a = grown.clouds[0].stem;
  const auto& b = bare.clouds[0].stem;
  ASSERT_FALSE(b.empty());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].bottom, b[k].bottom);
    EXPECT_EQ(a[k].top, b[k].top);
    EXPECT_EQ(a[k].radius, b[k].radius);
  }
}

// A tree 40 m from the street: a trunk up to 3 m and above it a crown, a wall of touching leaf
// clumps. Scan lines 0.43 deg apart lie 0.3 m apart there: the crown's points on one line
// are 6 cm apart, but every line lies further than 0.2 m from the next.
struct FarTree {
  PointCloud map;
  LandmarkSet landmarks;
  std::vector<Eigen::Vector3d> scan_positions;
  std::size_t crown_in_map = 0;  // the tree's map points above the trunk
};

constexpr float kCrownFrom = 3.2f;  // [m] above the ground: the crown, not the trunk

FarTree MakeFarTree(const Eigen::Vector3d& base) {
  MiniWorld w;
  w.AddGround();
  w.AddCylinder(base, 0.2, 3.0, kTree);
  // Clumps 0.24 m wide, 0.2 m apart, every other one 0.15 m deeper: no voxel of them is flat.
  for (int iz = 0; iz <= 9; ++iz) {
    for (int iy = -3; iy <= 3; ++iy) {
      const double depth = (iy + iz) % 2 == 0 ? 0.0 : 0.15;
      w.AddSphere(base + Eigen::Vector3d(depth, 0.2 * iy, 3.0 + 0.2 * iz), 0.12, kTree);
    }
  }
  FarTree t;
  for (double x : {0.0, 2.0}) {
    t.scan_positions.emplace_back(x, 0.0, 1.73);
    w.Scan(t.scan_positions.back(), -8, 8, 0.08, -3, 6, 0.43, 80.0, t.map);
  }
  Landmark tree = TreeByItsTrunk(3.0, 1.5);
  tree.base = base;
  tree.centroid = base + Eigen::Vector3d(0, 0, 1.5);
  t.landmarks.landmarks = {tree};
  for (std::size_t i = 0; i < t.map.size(); ++i) {
    t.crown_in_map += InstanceOf(t.map, i) == kTree && t.map.points[i].z() > kCrownFrom;
  }
  return t;
}

std::size_t CrownPoints(const LandmarkCloud& cloud) {
  std::size_t n = 0;
  for (const auto& p : cloud.points) n += p.z() > kCrownFrom ? 1 : 0;
  return n;
}

TEST(LandmarkGrowth, AFarLandmarkStepsAsFarAsTheScanLinesLieApart) {
  const FarTree t = MakeFarTree({40, 0, 0});
  ASSERT_GT(t.crown_in_map, 100u);
  ProjectionOptions o = Cylinder(4.0);  // the crown is 6 scan lines tall
  const MapIndex index = BuildMapIndex(t.map, o);
  // Without scan positions (or with grow_step_per_range 0) the step is 0.2 m: growth stays on
  // the scan line of the trunk's top.
  const LandmarkScene fixed = BuildLandmarkScene(t.landmarks, t.map, index, nullptr, o);
  const LandmarkScene scaled =
      BuildLandmarkScene(t.landmarks, t.map, index, nullptr, o, t.scan_positions);
  o.grow_step_per_range = 0.0;
  const LandmarkScene off =
      BuildLandmarkScene(t.landmarks, t.map, index, nullptr, o, t.scan_positions);
  EXPECT_EQ(CrownPoints(off.clouds[0]), CrownPoints(fixed.clouds[0]));
  // 0 and all 300 of the crown's map points (GCC -O2 and clang -O1 alike; a crown of random
  // clumps instead linked to the trunk in one build and not in the other).
  EXPECT_LE(CrownPoints(fixed.clouds[0]), 0.1 * static_cast<double>(t.crown_in_map));
  EXPECT_GE(CrownPoints(scaled.clouds[0]), 0.9 * static_cast<double>(t.crown_in_map));
  for (int id : InstancesOf(t.map, scaled.clouds[0].points)) EXPECT_EQ(id, kTree);
}

TEST(LandmarkGrowth, ALandmarkNearTheScansKeepsTheFixedStep) {
  // The street's scans stand 2-10 m from its landmarks: 0.011 x that is below 0.2 m. (Growth
  // from the stem is off: with scan positions it also starts from points off the trunk's
  // unseen side, tested below.)
  const Street s = MakeStreet();
  ProjectionOptions o = Cylinder(3.0);
  o.grow_from_stem = false;
  const MapIndex index = BuildMapIndex(s.map, o);
  const std::vector<Eigen::Vector3d> scans = {{2.0, 1.0, 1.73}, {5.0, 1.0, 1.73}, {8.0, 1.0, 1.73}};
  const LandmarkScene without = BuildLandmarkScene(s.landmarks, s.map, index, nullptr, o);
  const LandmarkScene with = BuildLandmarkScene(s.landmarks, s.map, index, nullptr, o, scans);
  ASSERT_EQ(with.clouds.size(), without.clouds.size());
  for (std::size_t k = 0; k < with.clouds.size(); ++k) {
    EXPECT_EQ(with.clouds[k].points, without.clouds[k].points);
  }
}

// A trunk the street's scans see from the -x side only, and a branch whose first map points
// lie `gap` m beyond the trunk's surface, leaving it towards `direction` (the part nearer the
// trunk is not in the map: from every scan position it lies behind the trunk).
struct BranchBehindTrunk {
  PointCloud map;
  LandmarkSet landmarks;
  std::size_t branch_in_map = 0;
};

constexpr double kTrunkRadius = 0.2;

BranchBehindTrunk MakeBranchBehindTrunk(const Eigen::Vector3d& direction, double gap) {
  MiniWorld w;
  w.AddGround();
  w.AddCylinder(kTreeBase, kTrunkRadius, 3.5, kTree);
  const Eigen::Vector3d d = direction.normalized();
  const double from = kTrunkRadius + gap;
  w.AddCapsule(kTreeBase + from * d + Eigen::Vector3d(0, 0, 2.0),
               kTreeBase + (from + 1.2) * d + Eigen::Vector3d(0, 0, 2.6), 0.03, kTree);
  BranchBehindTrunk b;
  b.map = ScanFromTheStreet(w);
  b.landmarks.landmarks = {TreeByItsTrunk(3.5, 1.75)};
  for (std::size_t i = 0; i < b.map.size(); ++i) {
    const bool on_branch = RadiusFromTrunk(b.map.points[i]) > from - 0.05;
    b.branch_in_map += InstanceOf(b.map, i) == kTree && on_branch ? 1 : 0;
  }
  return b;
}

// The tree's points beyond 0.3 m of its axis once grown (its branch; each must be the tree's).
std::size_t GrownBranchPoints(const BranchBehindTrunk& b, bool with_scans) {
  const std::vector<Eigen::Vector3d> scans = {{2.0, 1.0, 1.73}, {5.0, 1.0, 1.73}, {8.0, 1.0, 1.73}};
  const ProjectionOptions o = Cylinder(3.0);
  const MapIndex index = BuildMapIndex(b.map, o);
  const std::vector<Eigen::Vector3d> none;
  const LandmarkScene scene =
      BuildLandmarkScene(b.landmarks, b.map, index, nullptr, o, with_scans ? scans : none);
  std::vector<Eigen::Vector3f> branch;
  for (const auto& p : scene.clouds[0].points) {
    if (RadiusFromTrunk(p) > 0.3) branch.push_back(p);
  }
  for (int id : InstancesOf(b.map, branch)) EXPECT_EQ(id, kTree);
  return branch.size();
}

TEST(LandmarkGrowth, ABranchFirstSeenARadiusBeyondAStepGrowsFromTheTrunksUnseenSide) {
  // Simulated drive 1's tree GT 18: its low branch is first seen 0.41 m from the surface of its
  // 0.2 m trunk, further than a step (0.2 m) from the fitted stem. From every scan position
  // that part of the branch lies behind the trunk, so growth may start that far out on the
  // side no scan saw (up to a radius plus a step): detected masks' box IoU 0.54 -> 0.92.
  const Eigen::Vector3d unseen(1.0, -0.5, 0.0), seen(-1.0, -0.5, 0.0);
  const BranchBehindTrunk behind = MakeBranchBehindTrunk(unseen, 0.35);
  ASSERT_GT(behind.branch_in_map, 20u);
  EXPECT_GE(GrownBranchPoints(behind, true), 0.8 * static_cast<double>(behind.branch_in_map));
  // Without scan positions nothing tells the unseen side: the gap is more than a step.
  EXPECT_EQ(GrownBranchPoints(behind, false), 0u);
  // The same gap on the side the scans saw: the branch's root would be in the map, so the
  // branch is something else's.
  const BranchBehindTrunk in_front = MakeBranchBehindTrunk(seen, 0.35);
  ASSERT_GT(in_front.branch_in_map, 20u);
  EXPECT_EQ(GrownBranchPoints(in_front, true), 0u);
  // Behind, but further than a radius plus a step.
  const BranchBehindTrunk far = MakeBranchBehindTrunk(unseen, 0.5);
  ASSERT_GT(far.branch_in_map, 20u);
  EXPECT_EQ(GrownBranchPoints(far, true), 0u);
}

// Points of one object, labelled as instance `id` (the map's high 16 bits).
void AddPoint(PointCloud& map, const Eigen::Vector3d& p, int id) {
  map.points.push_back(p.cast<float>());
  map.label.push_back(static_cast<std::uint32_t>(id) << 16);
}

// One side of a thin branch: a strip of points 2.5 cm apart along `along`, 4 mm wide, in one
// plane.
std::vector<Eigen::Vector3f> AddBranchStrip(PointCloud& map, const Eigen::Vector3d& from,
                                            const Eigen::Vector3d& direction, int count, int id) {
  const Eigen::Vector3d along = direction.normalized();
  const Eigen::Vector3d across = along.cross(Eigen::Vector3d::UnitZ()).normalized();
  std::vector<Eigen::Vector3f> strip;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d p = from + 0.025 * k * along + (k % 2 == 0 ? 0.002 : -0.002) * across;
    AddPoint(map, p, id);
    strip.push_back(p.cast<float>());
  }
  return strip;
}

// Index of each of `points` in the map index (they are map points: found exactly).
std::vector<std::size_t> IndexOf(const MapIndex& index, const std::vector<Eigen::Vector3f>& points) {
  std::map<std::tuple<float, float, float>, std::size_t> at;
  for (std::size_t i = 0; i < index.size(); ++i) {
    at.emplace(std::make_tuple(index.points[i].x(), index.points[i].y(), index.points[i].z()), i);
  }
  std::vector<std::size_t> out;
  for (const auto& p : points) out.push_back(at.at(std::make_tuple(p.x(), p.y(), p.z())));
  return out;
}

TEST(LandmarkGrowth, ABranchSeenAsALineGrowsThoughItsVoxelsAreFlat) {
  // Growth leaves flat voxels (walls, roofs) out, but not those whose points lie along a line:
  // one side of a thin branch (simulated drive 3: a tree's detected masks missed such branches,
  // box IoU 0.59; 0.80 with them).
  PointCloud map;
  for (int a = -8; a <= 8; ++a) {  // the trunk's front, as the street sees it
    const double angle = M_PI + a * 0.1;
    for (int k = 0; k <= 100; ++k) {
      AddPoint(map, kTreeBase + Eigen::Vector3d(kTrunkRadius * std::cos(angle),
                                                kTrunkRadius * std::sin(angle), 0.03 * k), kTree);
    }
  }
  // From beside the trunk, 1.2 m out and up.
  const std::vector<Eigen::Vector3f> branch = AddBranchStrip(
      map, kTreeBase + Eigen::Vector3d(-0.1, 0.25, 2.0), {0.3, 1.0, 0.5}, 48, kTree);
  LandmarkSet landmarks;
  landmarks.landmarks = {TreeByItsTrunk(3.0, 1.5)};
  const ProjectionOptions o = Cylinder(3.0);
  const MapIndex index = BuildMapIndex(map, o);
  const LandmarkScene scene = BuildLandmarkScene(landmarks, map, index, nullptr, o);
  const auto& cloud = scene.clouds[0].points;

  // Every branch point in a flat, linear voxel is grown, also those beyond 3 radii of the
  // stem's surface, within which growth passes flat points anyway (the root, which shares the
  // trunk front's flat voxels, is passed through, not taken).
  std::size_t flat = 0;
  const std::vector<std::size_t> at = IndexOf(index, branch);
  for (std::size_t n = 0; n < branch.size(); ++n) {
    if (index.normal[at[n]].squaredNorm() == 0.0f || !index.linear[at[n]]) continue;
    ++flat;
    EXPECT_NE(std::find(cloud.begin(), cloud.end(), branch[n]), cloud.end());
  }
  EXPECT_GE(flat, 40u);
  for (int id : InstancesOf(map, cloud)) EXPECT_EQ(id, kTree);
}

TEST(LandmarkGrowth, IsDeterministic) {
  const Street s = MakeStreet();
  const LandmarkScene a = Build(s, Cylinder(3.0)), b = Build(s, Cylinder(3.0));
  ASSERT_EQ(a.clouds[0].points.size(), b.clouds[0].points.size());
  for (std::size_t n = 0; n < a.clouds[0].points.size(); ++n) {
    EXPECT_EQ(a.clouds[0].points[n], b.clouds[0].points[n]);
  }
}

}  // namespace
}  // namespace landmarker
