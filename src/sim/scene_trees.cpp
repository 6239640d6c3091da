// Trees: a trunk cylinder reaching into an irregular crown made of jittered ellipsoids, with a
// few thin branches below the crown and, when asked for, stakes. Some are planted in rows whose
// crowns touch; the rest stand alone in tree pits or front yards.
#include "scene_builder.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace landmarker::sim {
namespace {

struct TreeShape {
  double height;
  double trunk_diameter;
  bool columnar;
  double crown_radius;  ///< horizontal semi-axis of the crown [m]
  double crown_base;    ///< above ground [m]
};

TreeShape DrawTree(RandomStream& r, const TreeOptions& o) {
  TreeShape t;
  t.height = r.Uniform(o.min_height, o.max_height);
  const double size = o.max_height > o.min_height ? (t.height - o.min_height) / (o.max_height - o.min_height) : 0.5;
  t.trunk_diameter = std::clamp(o.min_trunk_diameter + (o.max_trunk_diameter - o.min_trunk_diameter) *
                                                          (0.7 * size + 0.3 * r.Uniform()),
                                o.min_trunk_diameter, o.max_trunk_diameter);
  t.columnar = r.Chance(0.2);
  t.crown_base = t.height * r.Uniform(0.3, 0.45);
  const double vertical = 0.5 * (t.height - t.crown_base);
  t.crown_radius = std::max(0.8, vertical * (t.columnar ? r.Uniform(0.35, 0.5) : r.Uniform(0.75, 1.1)));
  return t;
}

Eigen::Matrix3d Yaw(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Below the crown real trees are rarely bare lines: 2-5 thin branches leave the trunk between
// about 1 m and just above the crown's base, rising 15-50 degrees, up to the crown's reach.
// Drawn from a stream of their own (one per tree) so that they never move the layout.
void AddLowBranches(SceneBuilder& b, SimLandmark& tree, const TreeShape& t,
                    const Eigen::Vector3d& foot) {
  RandomStream r = b.Stream(0x7b000000ull + b.scene.landmarks.size());
  const Eigen::Vector3f bark(0.20f, 0.14f, 0.09f);
  const int count = r.Int(2, 5);
  for (int i = 0; i < count; ++i) {
    const double z = r.Uniform(std::min(1.0, 0.5 * t.crown_base), t.crown_base + 0.5);
    const double az = r.Uniform(0.0, 2.0 * M_PI), el = r.Uniform(0.26, 0.87);
    const double length = std::min(2.5, t.crown_radius * r.Uniform(0.5, 1.0));
    const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
    const Eigen::Vector3d start = foot + Eigen::Vector3d(0, 0, z);
    const double radius = std::max(0.015, 0.5 * t.trunk_diameter * r.Uniform(0.15, 0.3));
    b.AddPart(tree, MakeCylinder(start, start + length * dir, radius, 0), "branch", bark, 0.32f,
              semantic::kTrunk, Pattern::kBark);
  }
}

// Young street trees are often staked for their first years, and in a single scan the stakes
// are most of what makes their lower 2 m wider and less line-like than a bare trunk:
// either a tripod of 3-4 poles leaning from the ground onto the trunk, or 2-4 upright posts
// around it joined by cross boards near their tops. Part of the tree (like a real tree's
// guard, it moves with it); drawn from a stream of their own and not reserving ground, so they
// never move the layout (a pole placed beside the tree may, rarely, stand among them).
void AddStakes(SceneBuilder& b, SimLandmark& tree, const TreeShape& t,
               const Eigen::Vector3d& foot) {
  RandomStream r = b.Stream(0x7d000000ull + b.scene.landmarks.size());
  if (!r.Chance(b.scene.options.trees.staked_fraction)) return;
  const Eigen::Vector3f wood(0.36f, 0.27f, 0.17f);
  const double trunk_radius = 0.5 * t.trunk_diameter;
  const double stake_radius = r.Uniform(0.025, 0.045);
  const int count = r.Int(0, 1) == 0 ? 3 : (r.Chance(0.5) ? 4 : 2);
  const double az0 = r.Uniform(0.0, 2.0 * M_PI);
  auto around = [&](int i, double reach, double z) {
    const double az = az0 + 2.0 * M_PI * i / count + r.Uniform(-0.15, 0.15);
    return Eigen::Vector3d(foot.x() + reach * std::cos(az), foot.y() + reach * std::sin(az),
                           foot.z() + z);
  };
  if (count >= 3 && r.Chance(0.5)) {  // tripod: the poles lean onto the trunk
    const double reach = r.Uniform(0.6, 1.1);
    const double top = std::min(r.Uniform(1.2, 1.9), std::max(0.8, t.crown_base));
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector3d low = around(i, reach, -0.2);
      Eigen::Vector3d dir = foot - low;
      dir.z() = 0.0;
      const Eigen::Vector3d high =
          low + dir.normalized() * (dir.norm() - trunk_radius - stake_radius) +
          Eigen::Vector3d(0, 0, top + 0.2);
      b.AddPart(tree, MakeCylinder(low, high, stake_radius, 0), "stake", wood, 0.34f,
                semantic::kTrunk, Pattern::kBark);
    }
    return;
  }
  // Upright posts with cross boards between neighbours.
  const double reach = trunk_radius + r.Uniform(0.25, 0.5);
  const double top = r.Uniform(1.4, 2.2);
  std::vector<Eigen::Vector3d> posts;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d low = around(i, reach, -0.3);
    posts.push_back(low);
    b.AddPart(tree, MakeCylinder(low, low + Eigen::Vector3d(0, 0, top + 0.3), stake_radius, 0),
              "stake", wood, 0.34f, semantic::kTrunk, Pattern::kBark);
  }
  const double board_z = top - r.Uniform(0.1, 0.3);
  const int boards = count == 2 ? 1 : count;  // two posts share one board
  for (int i = 0; i < boards; ++i) {
    const Eigen::Vector3d a = posts[i], c = posts[(i + 1) % count];
    const Eigen::Vector3d mid = 0.5 * (a + c) + Eigen::Vector3d(0, 0, 0.3 + board_z);
    const Eigen::Vector3d along = (c - a).normalized();
    Eigen::Matrix3d frame;
    frame.col(0) = along;
    frame.col(2) = Eigen::Vector3d::UnitZ();
    frame.col(1) = frame.col(2).cross(along);
    const Eigen::Vector3d half_size(0.5 * (c - a).norm() + stake_radius, 0.012, 0.05);
    b.AddPart(tree, MakeBox(mid, frame, half_size, 0), "stake", wood, 0.34f, semantic::kTrunk,
              Pattern::kBark);
  }
}

void BuildTree(SceneBuilder& b, RandomStream& r, const TreeShape& t, double s, double d, int side) {
  const Eigen::Vector2d xy = b.Xy(s, d);
  const double gz = b.GroundZ(xy);
  SimLandmark& tree = b.NewLandmark("tree", t.columnar ? "columnar" : "broadleaf", s);
  tree.base = Eigen::Vector3d(xy.x(), xy.y(), gz);
  tree.diameter = t.trunk_diameter;
  const double vertical = 0.5 * (t.height - t.crown_base);
  const Eigen::Vector3d crown_centre(xy.x(), xy.y(), gz + t.crown_base + vertical);
  const Eigen::Vector3f bark(0.20f, 0.14f, 0.09f);
  b.AddPart(tree,
            MakeCylinder(Eigen::Vector3d(xy.x(), xy.y(), gz - 0.3),
                         Eigen::Vector3d(xy.x(), xy.y(), crown_centre.z() - 0.4 * vertical),
                         0.5 * t.trunk_diameter, 0),
            "trunk", bark, 0.32f, semantic::kTrunk, Pattern::kBark);
  const float g = static_cast<float>(r.Uniform(0.8, 1.2));
  const Eigen::Vector3f leaves(0.07f * g, 0.17f * g, 0.04f * g);
  const double h = t.crown_radius;
  b.AddPart(tree,
            MakeEllipsoid(crown_centre, Yaw(r.Uniform(0, M_PI)),
                          Eigen::Vector3d(0.8 * h, 0.75 * h, 0.8 * vertical), 0),
            "crown", leaves, 0.38f, semantic::kVegetation, Pattern::kLeaves);
  const int lobes = r.Int(3, 6);
  for (int i = 0; i < lobes; ++i) {
    const double az = r.Uniform(0.0, 2.0 * M_PI);
    const double el = r.Uniform(-0.4, 0.9);
    const Eigen::Vector3d offset(0.45 * h * std::cos(el) * std::cos(az),
                                 0.45 * h * std::cos(el) * std::sin(az), 0.45 * vertical * std::sin(el));
    const Eigen::Vector3d radii(r.Uniform(0.45, 0.65) * h, r.Uniform(0.45, 0.65) * h,
                                r.Uniform(0.45, 0.65) * vertical);
    const Eigen::Matrix3d rotation =
        Yaw(r.Uniform(0, M_PI)) *
        Eigen::AngleAxisd(r.Uniform(-0.25, 0.25), Eigen::Vector3d::UnitX()).toRotationMatrix();
    b.AddPart(tree, MakeEllipsoid(crown_centre + offset, rotation, radii, 0), "crown", leaves, 0.38f,
              semantic::kVegetation, Pattern::kLeaves);
  }
  if (b.scene.options.trees.low_branches) {
    AddLowBranches(b, tree, t, Eigen::Vector3d(xy.x(), xy.y(), gz));
  }
  AddStakes(b, tree, t, Eigen::Vector3d(xy.x(), xy.y(), gz));
  b.Occupy(xy, 0.5 * t.trunk_diameter);
  b.tree_spots.push_back({xy, 0.5 * t.trunk_diameter, h, t.crown_base, s, side});
}

// Lateral position of a tree pit in the sidewalk, or of a spot in the front yard (|d|, or < 0
// when the yard at s is too shallow).
double PitOffset(const StreetGeometry& street, RandomStream& r) {
  return street.road_half_width() + std::min(1.3, 0.4 * street.options().sidewalk_width) +
         r.Uniform(-0.1, 0.1);
}

double YardOffset(SceneBuilder& b, RandomStream& r, int side, double s, double trunk_radius) {
  const double lo = b.street().sidewalk_outer() + 1.0;
  const double wall = b.WallAt(side, s);
  const double hi = std::min(lo + 4.0, wall - trunk_radius - 0.8);
  if (hi <= lo) return -1.0;
  return r.Uniform(lo, hi);
}

}  // namespace

void AddTrees(SceneBuilder& b) {
  const TreeOptions& o = b.scene.options.trees;
  const StreetGeometry& street = b.street();
  RandomStream r = b.Stream(301);
  const int in_rows = static_cast<int>(std::lround(o.count * o.row_fraction));
  int placed = 0;
  // Rows: 3-5 trees of similar size, spaced so that neighbouring crowns touch.
  for (int attempt = 0; attempt < 200 && placed < in_rows; ++attempt) {
    const int side = r.Chance(0.5) ? 1 : -1;
    const int n = std::min(in_rows - placed, r.Int(3, 5));
    TreeShape base = DrawTree(r, o);
    const double spacing = 2.0 * base.crown_radius * r.Uniform(0.8, 0.95);
    const double s0 = r.Uniform(5.0, std::max(6.0, street.length() - 5.0 - spacing * (n - 1)));
    const bool pits = r.Chance(0.6);
    const double d_abs = pits ? PitOffset(street, r) : YardOffset(b, r, side, s0, 0.5 * base.trunk_diameter);
    if (d_abs < 0) continue;
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) {
      const double s = s0 + i * spacing;
      ok = s < street.length() - 2.0 && b.Free(b.Xy(s, side * d_abs), 0.5 * base.trunk_diameter, 1.0) &&
           (pits || d_abs + 0.5 * base.trunk_diameter + 0.8 < b.WallAt(side, s));
    }
    if (!ok) continue;
    for (int i = 0; i < n; ++i) {
      TreeShape t = base;
      t.height = std::clamp(base.height * r.Uniform(0.92, 1.08), o.min_height, o.max_height);
      t.crown_radius = base.crown_radius * r.Uniform(0.95, 1.05);
      BuildTree(b, r, t, s0 + i * spacing, side * d_abs, side);
      ++placed;
    }
  }
  // Single trees.
  for (int attempt = 0; attempt < 50 * std::max(1, o.count) && placed < o.count; ++attempt) {
    const int side = r.Chance(0.5) ? 1 : -1;
    const TreeShape t = DrawTree(r, o);
    const double s = r.Uniform(3.0, street.length() - 3.0);
    const double d_abs =
        r.Chance(0.6) ? PitOffset(street, r) : YardOffset(b, r, side, s, 0.5 * t.trunk_diameter);
    if (d_abs < 0) continue;
    if (!b.Free(b.Xy(s, side * d_abs), 0.5 * t.trunk_diameter, 2.0)) continue;
    BuildTree(b, r, t, s, side * d_abs, side);
    ++placed;
  }
}

}  // namespace landmarker::sim
