// Pole-like landmarks: lamp posts (arm over the road, lamp head), sign posts (plate), traffic
// lights (signal head with three lights) and wooden utility poles (cross arm). Most stand in
// the kerb-side strip of the sidewalk (often behind parked cars); some close to a facade or
// fence, some under a tree crown.
#include "scene_builder.h"

#include <algorithm>
#include <cmath>

namespace landmarker::sim {
namespace {

enum class Kind { kLamp, kSign, kLight, kUtility };

const Eigen::Vector3f kMetal(0.42f, 0.43f, 0.45f);
const Eigen::Vector3f kDarkMetal(0.10f, 0.12f, 0.11f);
const Eigen::Vector3f kWood(0.30f, 0.20f, 0.11f);

double DrawRadius(RandomStream& r, Kind kind) {
  switch (kind) {
    case Kind::kLamp: return r.Uniform(0.07, 0.10);
    case Kind::kSign: return r.Uniform(0.03, 0.04);
    case Kind::kLight: return r.Uniform(0.06, 0.08);
    case Kind::kUtility: return r.Uniform(0.11, 0.15);
  }
  return 0.08;
}

Eigen::Matrix3d FrameWithX(const Eigen::Vector3d& x_axis) {
  const Eigen::Vector3d x = x_axis.normalized();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  return r;
}

void BuildPole(SceneBuilder& b, RandomStream& r, Kind kind, double radius, double s, double d,
               int side) {
  const StreetGeometry& street = b.street();
  const Eigen::Vector2d xy = b.Xy(s, d);
  const double gz = b.GroundZ(xy);
  const Eigen::Vector2d toward2 = -side * street.Left(s);  // towards the road centre
  const Eigen::Vector3d toward(toward2.x(), toward2.y(), 0.0);
  // Signs and signals face the traffic approaching on their side of the street.
  const Eigen::Vector2d facing2 = side * street.Tangent(s);
  const Eigen::Vector3d facing(facing2.x(), facing2.y(), 0.0);
  const Eigen::Vector3d foot(xy.x(), xy.y(), gz - 0.3);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const char* subtype = kind == Kind::kLamp    ? "lamp_post"
                        : kind == Kind::kSign  ? "sign_post"
                        : kind == Kind::kLight ? "traffic_light"
                                               : "utility_pole";
  SimLandmark& pole = b.NewLandmark("pole", subtype, s);
  pole.base = Eigen::Vector3d(xy.x(), xy.y(), gz);
  pole.diameter = 2.0 * radius;
  const Eigen::Vector3d axis_top(xy.x(), xy.y(), gz);
  switch (kind) {
    case Kind::kLamp: {
      const double h = r.Uniform(6.0, 9.0);
      b.AddPart(pole, MakeCylinder(foot, axis_top + h * up, radius, 0), "shaft", kMetal, 0.45f,
                semantic::kPole);
      const double arm = r.Uniform(1.0, 2.2);
      const Eigen::Vector3d a0 = axis_top + (h - 0.25) * up;
      const Eigen::Vector3d a1 = a0 + arm * toward + 0.25 * up;
      b.AddPart(pole, MakeCylinder(a0, a1, 0.04, 0), "arm", kMetal, 0.45f, semantic::kPole);
      const Eigen::Vector3d head = a1 + 0.2 * toward - 0.08 * up;
      b.AddPart(pole, MakeBox(head, FrameWithX(toward), Eigen::Vector3d(0.33, 0.14, 0.07), 0), "lamp",
                {0.55f, 0.55f, 0.52f}, 0.5f, semantic::kPole, Pattern::kLamp);
      break;
    }
    case Kind::kSign: {
      const double h = r.Uniform(2.3, 3.2);
      b.AddPart(pole, MakeCylinder(foot, axis_top + (h - 0.05) * up, radius, 0), "shaft", kMetal,
                0.45f, semantic::kPole);
      const Eigen::Vector3d centre = axis_top + (h - 0.36) * up + (radius + 0.012) * facing;
      const int colour = r.Int(0, 3);
      const Eigen::Vector3f face = colour == 0   ? Eigen::Vector3f(0.60f, 0.03f, 0.03f)
                                   : colour == 1 ? Eigen::Vector3f(0.03f, 0.15f, 0.55f)
                                   : colour == 2 ? Eigen::Vector3f(0.80f, 0.80f, 0.78f)
                                                 : Eigen::Vector3f(0.85f, 0.60f, 0.03f);
      if (r.Chance(0.5)) {
        b.AddPart(pole, MakeBox(centre, FrameWithX(facing), Eigen::Vector3d(0.01, 0.31, 0.31), 0),
                  "plate", face, 0.9f, semantic::kTrafficSign);
      } else {
        b.AddPart(pole, MakeCylinder(centre - 0.01 * facing, centre + 0.01 * facing, 0.32, 0),
                  "plate", face, 0.9f, semantic::kTrafficSign);
      }
      break;
    }
    case Kind::kLight: {
      const double h = r.Uniform(3.3, 4.2);
      b.AddPart(pole, MakeCylinder(foot, axis_top + (h - 0.4) * up, radius, 0), "shaft", kDarkMetal,
                0.35f, semantic::kPole);
      const Eigen::Vector3d head = axis_top + (h - 0.475) * up + (radius + 0.125) * facing;
      b.AddPart(pole, MakeBox(head, FrameWithX(facing), Eigen::Vector3d(0.125, 0.16, 0.475), 0),
                "signal_head", kDarkMetal, 0.3f, semantic::kTrafficSign);
      const Eigen::Vector3f colours[3] = {{0.9f, 0.05f, 0.02f}, {0.9f, 0.6f, 0.02f}, {0.05f, 0.8f, 0.2f}};
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d centre =
            axis_top + (h - 0.2 - 0.275 * i) * up + (radius + 0.25) * facing;
        b.AddPart(pole, MakeEllipsoid(centre, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(0.085), 0),
                  "light", colours[i], 0.6f, semantic::kTrafficSign, Pattern::kLamp);
      }
      break;
    }
    case Kind::kUtility: {
      const double h = r.Uniform(8.0, 11.0);
      b.AddPart(pole, MakeCylinder(foot, axis_top + h * up, radius, 0), "shaft", kWood, 0.3f,
                semantic::kPole, Pattern::kBark);
      const Eigen::Vector3d arm = axis_top + (h - 0.4) * up;
      b.AddPart(pole, MakeBox(arm, FrameWithX(toward), Eigen::Vector3d(0.8, 0.05, 0.05), 0),
                "cross_arm", kWood, 0.3f, semantic::kPole);
      break;
    }
  }
  b.Occupy(xy, radius);
}

}  // namespace

void AddPoles(SceneBuilder& b) {
  const PoleOptions& o = b.scene.options.poles;
  const StreetGeometry& street = b.street();
  RandomStream r = b.Stream(401);
  std::vector<Kind> kinds;
  kinds.insert(kinds.end(), static_cast<std::size_t>(o.lamp_posts), Kind::kLamp);
  kinds.insert(kinds.end(), static_cast<std::size_t>(o.sign_posts), Kind::kSign);
  kinds.insert(kinds.end(), static_cast<std::size_t>(o.traffic_lights), Kind::kLight);
  kinds.insert(kinds.end(), static_cast<std::size_t>(o.utility_poles), Kind::kUtility);
  const double w = street.road_half_width();
  for (Kind kind : kinds) {
    const double radius = DrawRadius(r, kind);
    const double mode = r.Uniform();
    for (int attempt = 0; attempt < 80; ++attempt) {
      int side = r.Chance(0.5) ? 1 : -1;
      double s = r.Uniform(2.0, street.length() - 2.0);
      double d_abs = w + r.Uniform(0.35, 0.7);  // kerb-side strip
      if (mode < o.near_tree_fraction && !b.tree_spots.empty() && attempt < 40) {
        // Beside a trunk, within the reach of its crown.
        const auto& tree = b.tree_spots[static_cast<std::size_t>(
            r.Int(0, static_cast<int>(b.tree_spots.size()) - 1))];
        side = tree.side;
        const double gap = tree.trunk_radius + radius + r.Uniform(0.5, std::max(0.6, 0.8 * tree.crown_radius));
        s = tree.s + (r.Chance(0.5) ? gap : -gap);
        // Same lateral offset as the tree (the street barely bends over a few metres).
        const Eigen::Vector2d rel = tree.xy - street.Centre(tree.s);
        d_abs = std::abs(rel.dot(street.Left(tree.s)));
      } else if (mode < o.near_tree_fraction + o.near_wall_fraction && attempt < 40) {
        const double wall = b.WallAt(side, s);
        if (!std::isfinite(wall)) continue;
        d_abs = wall - radius - r.Uniform(0.2, 0.6);
        if (d_abs < w + 0.3) continue;
      }
      if (s < 1.0 || s > street.length() - 1.0) continue;
      const Eigen::Vector2d xy = b.Xy(s, side * d_abs);
      if (!b.Free(xy, radius, 0.4)) continue;
      if (d_abs + radius + 0.1 > b.WallAt(side, s)) continue;
      BuildPole(b, r, kind, radius, s, side * d_abs, side);
      break;
    }
  }
}

}  // namespace landmarker::sim
