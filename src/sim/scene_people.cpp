// People on the sidewalks: legs, torso, arms and head (some with a shoulder bag or a
// backpack), standing or mid-stride. Real scans hold them, and in a single scan a person is a
// vertical object 1.5-2 m tall and half a metre wide, much like the lower part of a tree.
#include "scene_builder.h"

#include <Eigen/Geometry>

#include <cmath>

namespace landmarker::sim {
namespace {

const Eigen::Vector3f kClothes[] = {{0.05f, 0.05f, 0.06f}, {0.12f, 0.16f, 0.32f},
                                    {0.45f, 0.45f, 0.47f}, {0.55f, 0.12f, 0.10f},
                                    {0.70f, 0.65f, 0.55f}, {0.15f, 0.25f, 0.15f}};

void BuildPerson(SceneBuilder& b, RandomStream& r, const Eigen::Vector2d& xy) {
  const double height = r.Uniform(1.55, 1.95);
  const double facing = r.Uniform(0.0, 2.0 * M_PI);
  const double stride = r.Chance(0.5) ? r.Uniform(0.2, 0.35) : 0.0;  // walking: feet apart
  const Eigen::Vector3d fwd(std::cos(facing), std::sin(facing), 0.0), side(-fwd.y(), fwd.x(), 0.0);
  const Eigen::Vector3d foot(xy.x(), xy.y(), b.GroundZ(xy));
  const auto at = [&](double f, double s, double z) {
    return Eigen::Vector3d(foot + f * fwd + s * side + Eigen::Vector3d(0, 0, z * height));
  };
  const float shade = static_cast<float>(r.Uniform(0.85, 1.15));
  const int top = b.NewSurface(kClothes[r.Int(0, 5)] * shade, 0.3f, semantic::kPerson);
  const int trousers = b.NewSurface(kClothes[r.Int(0, 5)] * shade, 0.25f, semantic::kPerson);
  const int skin = b.NewSurface({0.62f, 0.45f, 0.35f}, 0.35f, semantic::kPerson);
  const double leg = r.Uniform(0.06, 0.08), hip = 0.48;
  for (const double s : {-0.09, 0.09}) {
    const double f = (s > 0 ? 0.5 : -0.5) * stride;
    b.AddShape(MakeCylinder(at(f, s, 0.0) + Eigen::Vector3d(0, 0, 0.04), at(0.0, 0.8 * s, hip), leg,
                            trousers));
  }
  const Eigen::Matrix3d frame =
      Eigen::AngleAxisd(facing, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double girth = r.Uniform(0.9, 1.2);
  b.AddShape(MakeEllipsoid(at(0.0, 0.0, 0.66), frame,
                           Eigen::Vector3d(0.12 * girth, 0.2 * girth, 0.19 * height), top));
  for (const double s : {-1.0, 1.0}) {
    const double swing = stride > 0.0 ? -s * r.Uniform(0.05, 0.15) : r.Uniform(-0.03, 0.03);
    b.AddShape(
        MakeCylinder(at(0.0, s * 0.21 * girth, 0.8), at(swing, s * 0.25 * girth, 0.46), 0.04, top));
  }
  b.AddShape(
      MakeEllipsoid(at(0.01, 0.0, 0.935), frame, Eigen::Vector3d(0.1, 0.08, 0.065 * height), skin));
  const double pick = r.Uniform();
  if (pick < 0.2) {  // backpack
    const int bag = b.NewSurface(kClothes[r.Int(0, 5)], 0.3f, semantic::kPerson);
    b.AddShape(
        MakeBox(at(-0.12 * girth - 0.09, 0.0, 0.66), frame, Eigen::Vector3d(0.09, 0.15, 0.2), bag));
  } else if (pick < 0.35) {  // bag at the hip
    const int bag = b.NewSurface(kClothes[r.Int(0, 5)], 0.3f, semantic::kPerson);
    b.AddShape(MakeBox(at(0.0, 0.3 * girth, 0.45), frame, Eigen::Vector3d(0.12, 0.05, 0.12), bag));
  }
}

}  // namespace

// Drawn last, from a stream of their own, and without reserving ground: the rest of the scene
// is the same with or without them.
void AddPedestrians(SceneBuilder& b) {
  const int count = b.scene.options.clutter.pedestrians;
  if (count == 0) return;
  const StreetGeometry& street = b.street();
  RandomStream r = b.Stream(701);
  int placed = 0;
  for (int attempt = 0; attempt < 40 * count && placed < count; ++attempt) {
    const int side = r.Chance(0.5) ? 1 : -1;
    const double s = r.Uniform(2.0, street.length() - 2.0);
    const double d_abs = r.Uniform(street.road_half_width() + 0.5, street.sidewalk_outer() - 0.3);
    const Eigen::Vector2d xy = b.Xy(s, side * d_abs);
    if (!b.Free(xy, 0.3, 0.1)) continue;
    BuildPerson(b, r, xy);
    ++placed;
  }
}

}  // namespace landmarker::sim
