// Buildings (facade segments with recesses; windows come from the facade pattern) along both
// sides of the street, and fences closing some of the gaps between them.
#include "scene_builder.h"

#include <algorithm>
#include <cmath>

namespace landmarker::sim {
namespace {

constexpr double kMeanGap = 8.0;  // [m] mean gap between buildings

const Eigen::Vector3f kFacadeColours[] = {
    {0.62f, 0.55f, 0.42f}, {0.70f, 0.68f, 0.62f}, {0.45f, 0.45f, 0.46f}, {0.48f, 0.20f, 0.13f},
    {0.66f, 0.48f, 0.22f}, {0.45f, 0.52f, 0.58f}, {0.75f, 0.72f, 0.66f}, {0.55f, 0.35f, 0.30f}};

void AddBuilding(SceneBuilder& b, RandomStream& r, int side, double s0, double s1) {
  const StreetGeometry& street = b.street();
  const BuildingOptions& o = b.scene.options.buildings;
  const double setback = (r.Chance(0.4) || o.max_setback < 0.5) ? 0.0 : r.Uniform(0.5, o.max_setback);
  const double base_front = street.sidewalk_outer() + setback;
  const double height = r.Uniform(o.min_height, o.max_height);
  const double depth = r.Uniform(10.0, 16.0);
  const Eigen::Vector3f colour = kFacadeColours[r.Int(0, 7)];
  const int surface = b.NewSurface(colour, 0.45f, semantic::kBuilding, Pattern::kFacade);

  const double length = s1 - s0;
  const int segments = std::max(1, static_cast<int>(std::ceil(length / 11.0)));
  for (int i = 0; i < segments; ++i) {
    const double a = s0 + length * i / segments, c = s0 + length * (i + 1) / segments;
    const double recess = (i > 0 && r.Chance(0.5)) ? r.Uniform(0.2, std::max(0.2, o.recess_depth)) : 0.0;
    const double seg_height = std::max(2.5, height + (i > 0 ? r.Uniform(-2.0, 2.0) : 0.0));
    const double seg_len = c - a;
    // Push straight boxes outwards by the bend's sagitta so they never reach into the sidewalk.
    const double sagitta = seg_len * seg_len * street.options().max_curvature / 8.0;
    const double front = base_front + recess + sagitta;
    const double sc = 0.5 * (a + c);
    double ground_lo = 1e9;
    for (double ss : {a, sc, c}) {
      for (double dd : {front, front + depth}) ground_lo = std::min(ground_lo, b.GroundZ(b.Xy(ss, side * dd)));
    }
    const double ground_front = b.GroundZ(b.Xy(sc, side * front));
    const double z_lo = ground_lo - 1.0, z_hi = ground_front + seg_height;
    const Eigen::Vector2d xy = b.Xy(sc, side * (front + 0.5 * depth));
    b.AddShape(MakeBox(Eigen::Vector3d(xy.x(), xy.y(), 0.5 * (z_lo + z_hi)), b.StreetFrame(sc),
                       Eigen::Vector3d(0.5 * seg_len, 0.5 * depth, 0.5 * (z_hi - z_lo)), surface));
    b.walls.push_back({side, a, c, front - sagitta});
  }
}

void AddFence(SceneBuilder& b, RandomStream& r, int side, double s0, double s1) {
  const StreetGeometry& street = b.street();
  const double height = r.Uniform(1.0, 1.8);
  const bool wooden = r.Chance(0.5);
  const Eigen::Vector3f colour = wooden ? Eigen::Vector3f(0.35f, 0.22f, 0.12f)
                                        : Eigen::Vector3f(0.12f, 0.20f, 0.14f);
  const int surface = b.NewSurface(colour, wooden ? 0.35f : 0.5f, semantic::kFence);
  const double d = street.sidewalk_outer() + 0.15;
  const int panels = std::max(1, static_cast<int>(std::ceil((s1 - s0) / 2.5)));
  for (int i = 0; i < panels; ++i) {
    const double a = s0 + (s1 - s0) * i / panels, c = s0 + (s1 - s0) * (i + 1) / panels;
    const double sc = 0.5 * (a + c);
    const Eigen::Vector2d xy = b.Xy(sc, side * d);
    const double gz = b.GroundZ(xy);
    b.AddShape(MakeBox(Eigen::Vector3d(xy.x(), xy.y(), gz + 0.5 * height - 0.05), b.StreetFrame(sc),
                       Eigen::Vector3d(0.5 * (c - a), 0.02, 0.5 * height + 0.05), surface));
    const Eigen::Vector2d post = b.Xy(a, side * d);
    const double pz = b.GroundZ(post);
    b.AddShape(MakeBox(Eigen::Vector3d(post.x(), post.y(), pz + 0.5 * height), b.StreetFrame(a),
                       Eigen::Vector3d(0.04, 0.04, 0.5 * height + 0.1), surface));
  }
  b.walls.push_back({side, s0, s1, d - 0.02});
}

}  // namespace

void AddBuildingsAndFences(SceneBuilder& b) {
  const BuildingOptions& o = b.scene.options.buildings;
  const double length = b.street().length();
  for (int side : {1, -1}) {
    RandomStream r = b.Stream(side > 0 ? 101 : 102);
    // Chance of a building rather than a gap so that `coverage` is the expected length share.
    const double mean_building = 0.5 * (o.min_length + o.max_length);
    const double c = o.coverage;
    const double p_building = c >= 1.0 ? 1.0 : c * kMeanGap / (c * kMeanGap + (1.0 - c) * mean_building);
    double s = r.Uniform(-3.0, 3.0);
    for (int guard = 0; guard < 100000 && s < length - 4.0; ++guard) {
      if (r.Chance(p_building)) {
        const double end = std::min(length, s + r.Uniform(o.min_length, o.max_length));
        AddBuilding(b, r, side, s, end);
        s = end;
      } else {
        const double end = std::min(length, s + r.Uniform(0.5 * kMeanGap, 1.5 * kMeanGap));
        if (r.Chance(b.scene.options.clutter.fence_probability)) AddFence(b, r, side, s, end);
        s = end;
      }
    }
  }
}

}  // namespace landmarker::sim
