// Parked cars along both kerbs (body, cabin, wheels), bushes (unions of ellipsoids) in front
// yards and on the sidewalk edge, weeds at the feet of poles and trees, and bins, bicycles and
// low bushes against poles: the clutter that occludes and touches the landmarks.
#include "scene_builder.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace landmarker::sim {
namespace {

const Eigen::Vector3f kCarColours[] = {{0.55f, 0.55f, 0.56f}, {0.05f, 0.05f, 0.06f}, {0.75f, 0.75f, 0.74f},
                                       {0.45f, 0.04f, 0.04f}, {0.05f, 0.10f, 0.35f}, {0.20f, 0.22f, 0.25f},
                                       {0.60f, 0.45f, 0.25f}, {0.10f, 0.25f, 0.12f}};

void BuildCar(SceneBuilder& b, RandomStream& r, double s, double d, double length) {
  const Eigen::Vector2d xy = b.Xy(s, d);
  const double gz = b.GroundZ(xy);
  Eigen::Matrix3d frame = b.StreetFrame(s);
  const Eigen::Vector3d t = frame.col(0), n = frame.col(1), up = frame.col(2);
  const Eigen::Vector3d base(xy.x(), xy.y(), gz);
  const Eigen::Vector3f paint = kCarColours[r.Int(0, 7)];
  const int body = b.NewSurface(paint, 0.5f, semantic::kCar);
  const int glass = b.NewSurface({0.04f, 0.05f, 0.06f}, 0.08f, semantic::kCar);
  const int tyre = b.NewSurface({0.03f, 0.03f, 0.03f}, 0.1f, semantic::kCar);
  const double width = r.Uniform(1.72, 1.86);
  b.AddShape(MakeBox(base + 0.65 * up, frame, Eigen::Vector3d(0.5 * length, 0.5 * width, 0.33), body));
  const double cabin = r.Uniform(0.26, 0.32) * length;
  b.AddShape(MakeBox(base + r.Uniform(-0.12, 0.0) * length * t + 1.22 * up, frame,
                     Eigen::Vector3d(cabin, 0.5 * width - 0.08, 0.24), glass));
  for (double along : {-1.0, 1.0}) {
    for (double across : {-1.0, 1.0}) {
      const Eigen::Vector3d c = base + along * (0.5 * length - 0.75) * t + across * (0.5 * width - 0.12) * n +
                                0.32 * up;
      b.AddShape(MakeCylinder(c - 0.11 * n, c + 0.11 * n, 0.32, tyre));
    }
  }
}

}  // namespace

void AddCars(SceneBuilder& b) {
  const StreetGeometry& street = b.street();
  const StreetOptions& o = street.options();
  const int total = b.scene.options.clutter.cars;
  if (total == 0 || o.parking_width < 1.9) return;
  RandomStream r = b.Stream(501);
  const double d_abs = o.lane_width + 0.5 * o.parking_width;
  for (int side : {1, -1}) {
    const int n = side > 0 ? (total + 1) / 2 : total / 2;
    if (n == 0) continue;
    const double usable = street.length() - 6.0;
    const double pitch = usable / n;
    for (int i = 0; i < n; ++i) {
      const double length = r.Uniform(3.9, 4.8);
      if (pitch < length + 0.6) {
        // Too many cars for the street: bumper to bumper, dropping those that do not fit.
        const double s = 3.0 + i * (length + 0.6) + 0.5 * length;
        if (s + 0.5 * length > street.length() - 3.0) break;
        BuildCar(b, r, s, side * d_abs, length);
        continue;
      }
      const double s = 3.0 + i * pitch + 0.5 * length + r.Uniform(0.0, pitch - length - 0.6);
      BuildCar(b, r, s, side * (d_abs + r.Uniform(-0.15, 0.15)), length);
    }
  }
}

void AddBushes(SceneBuilder& b) {
  const StreetGeometry& street = b.street();
  RandomStream r = b.Stream(601);
  const int count = b.scene.options.clutter.bushes;
  int placed = 0;
  for (int attempt = 0; attempt < 40 * std::max(1, count) && placed < count; ++attempt) {
    const int side = r.Chance(0.5) ? 1 : -1;
    const double s = r.Uniform(2.0, street.length() - 2.0);
    const double radius = r.Uniform(0.5, 1.1);
    const double lo = street.sidewalk_outer() + 0.3 + radius;
    const double hi = std::min(lo + 3.0, b.WallAt(side, s) - radius - 0.2);
    if (hi <= lo) continue;
    const double d_abs = r.Uniform(lo, hi);
    const Eigen::Vector2d xy = b.Xy(s, side * d_abs);
    if (!b.Free(xy, radius, 0.3)) continue;
    const double gz = b.GroundZ(xy);
    const float g = static_cast<float>(r.Uniform(0.8, 1.2));
    const int surface = b.NewSurface({0.06f * g, 0.15f * g, 0.04f * g}, 0.38f, semantic::kVegetation,
                                     Pattern::kLeaves);
    const double vertical = r.Uniform(0.4, 0.8);
    const int lobes = r.Int(1, 3);
    for (int i = 0; i < lobes; ++i) {
      const double az = r.Uniform(0, 2 * M_PI);
      const Eigen::Vector3d c(xy.x() + 0.35 * radius * std::cos(az) * (i > 0),
                              xy.y() + 0.35 * radius * std::sin(az) * (i > 0), gz + 0.55 * vertical);
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(r.Uniform(0, M_PI), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      b.AddShape(MakeEllipsoid(c, rot,
                               Eigen::Vector3d(radius * r.Uniform(0.75, 1.0), radius * r.Uniform(0.6, 0.9),
                                               vertical * r.Uniform(0.8, 1.0)),
                               surface));
    }
    b.Occupy(xy, radius);
    ++placed;
  }
}

// Real poles and trees rarely rise from bare ground: grass, weeds and litter widen their foot in
// a scan. 1-3 low, leafy blobs right at the axis, not part of the landmark.
void AddFootWeeds(SceneBuilder& b) {
  const double chance = b.scene.options.clutter.foot_weeds;
  for (std::size_t i = 0; i < b.scene.landmarks.size(); ++i) {
    const SimLandmark& l = b.scene.landmarks[i];
    RandomStream r = b.Stream(0x7c000000ull + i);  // one per landmark: never moves another's
    if (!r.Chance(chance)) continue;
    const double az0 = r.Uniform(0, 2 * M_PI);
    const int tufts = r.Int(1, 3);
    const float g = static_cast<float>(r.Uniform(0.8, 1.2));
    const int surface = b.NewSurface({0.08f * g, 0.16f * g, 0.05f * g}, 0.36f,
                                     semantic::kVegetation, Pattern::kLeaves);
    for (int k = 0; k < tufts; ++k) {
      const double az = az0 + k * 2.1 + r.Uniform(-0.4, 0.4);
      const double reach = 0.5 * l.diameter + r.Uniform(0.0, 0.3);
      const Eigen::Vector3d c =
          l.base + Eigen::Vector3d(reach * std::cos(az), reach * std::sin(az), 0.0);
      const Eigen::Matrix3d rot =
          Eigen::AngleAxisd(r.Uniform(0, M_PI), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      b.AddShape(MakeEllipsoid(
          c, rot, Eigen::Vector3d(r.Uniform(0.12, 0.3), r.Uniform(0.1, 0.25), r.Uniform(0.1, 0.35)),
          surface));
    }
  }
}

namespace {

// A bicycle standing against a pole: two tyres as rings of short tubes, a diamond frame and a
// handlebar, in a vertical plane beside the pole's axis.
void BuildBicycle(SceneBuilder& b, RandomStream& r, const SimLandmark& pole, double az) {
  const Eigen::Vector3d out(std::cos(az), std::sin(az), 0.0);
  const Eigen::Vector3d along(-out.y(), out.x(), 0.0);
  const Eigen::Vector3d centre = pole.base + out * (0.5 * pole.diameter + r.Uniform(0.05, 0.2)) +
                                 along * r.Uniform(-0.3, 0.3);
  auto at = [&](double x, double y, double z) {
    return Eigen::Vector3d(centre + along * x + out * y + Eigen::Vector3d(0, 0, z));
  };
  const Eigen::Vector3f paint = r.Chance(0.5) ? Eigen::Vector3f(0.1f, 0.1f, 0.12f)
                                              : Eigen::Vector3f(0.5f, 0.08f, 0.06f);
  const int frame = b.NewSurface(paint, 0.45f, semantic::kOther);
  const int rubber = b.NewSurface({0.03f, 0.03f, 0.03f}, 0.1f, semantic::kOther);
  const double wheel = r.Uniform(0.3, 0.35), axle = 0.52;
  constexpr int kTyreSegments = 12;
  for (const double x : {-axle, axle}) {
    for (int k = 0; k < kTyreSegments; ++k) {
      const double a0 = 2.0 * M_PI * k / kTyreSegments, a1 = 2.0 * M_PI * (k + 1) / kTyreSegments;
      b.AddShape(MakeCylinder(at(x + wheel * std::cos(a0), 0, wheel + wheel * std::sin(a0)),
                              at(x + wheel * std::cos(a1), 0, wheel + wheel * std::sin(a1)), 0.02,
                              rubber));
    }
  }
  const Eigen::Vector3d rear = at(-axle, 0, wheel), front = at(axle, 0, wheel);
  const Eigen::Vector3d seat = at(-0.15, 0, 0.85), crank = at(-0.05, 0, 0.3), head = at(0.4, 0, 0.8);
  const Eigen::Vector3d tubes[][2] = {{rear, seat}, {seat, crank}, {crank, rear}, {crank, head},
                                      {seat, head}, {head, front}, {head, at(0.42, 0, 1.0)},
                                      {at(0.42, -0.28, 1.0), at(0.42, 0.28, 1.0)}};
  for (const auto& tube : tubes) b.AddShape(MakeCylinder(tube[0], tube[1], 0.018, frame));
}

}  // namespace

// Real poles rarely stand alone in their lower metre: litter bins hang on sign posts, bicycles
// are locked to them, low bushes grow against them. One such object at some poles; none is part
// of the landmark.
void AddPoleClutter(SceneBuilder& b) {
  const double chance = b.scene.options.clutter.pole_clutter;
  for (std::size_t i = 0; i < b.scene.landmarks.size(); ++i) {
    const SimLandmark& l = b.scene.landmarks[i];
    if (l.class_name != "pole") continue;
    RandomStream r = b.Stream(0x7e000000ull + i);  // one per landmark: never moves another's
    if (!r.Chance(chance)) continue;
    const double az = r.Uniform(0, 2 * M_PI);
    const Eigen::Vector3d out(std::cos(az), std::sin(az), 0.0);
    const double pick = r.Uniform();
    if (pick < 0.4) {  // litter bin on the shaft
      const double radius = r.Uniform(0.15, 0.22), bottom = r.Uniform(0.35, 0.65);
      const Eigen::Vector3d axis = l.base + out * (0.5 * l.diameter + radius + 0.01);
      const Eigen::Vector3f colours[] = {{0.3f, 0.32f, 0.33f}, {0.1f, 0.25f, 0.12f}, {0.8f, 0.35f, 0.05f}};
      const int surface = b.NewSurface(colours[r.Int(0, 2)], 0.4f, semantic::kOther);
      b.AddShape(MakeCylinder(axis + Eigen::Vector3d(0, 0, bottom),
                              axis + Eigen::Vector3d(0, 0, bottom + r.Uniform(0.45, 0.65)), radius,
                              surface));
    } else if (pick < 0.7) {
      BuildBicycle(b, r, l, az);
    } else {  // low bush against the pole
      const Eigen::Vector3d semi(r.Uniform(0.3, 0.55), r.Uniform(0.25, 0.45), r.Uniform(0.35, 0.55));
      const Eigen::Vector3d c = l.base + out * (0.5 * l.diameter + semi.x() * r.Uniform(0.3, 0.8)) +
                                Eigen::Vector3d(0, 0, 0.85 * semi.z());
      const float g = static_cast<float>(r.Uniform(0.8, 1.2));
      const int surface = b.NewSurface({0.06f * g, 0.15f * g, 0.04f * g}, 0.38f,
                                       semantic::kVegetation, Pattern::kLeaves);
      b.AddShape(MakeEllipsoid(c, Eigen::AngleAxisd(az, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                               semi, surface));
    }
  }
}

}  // namespace landmarker::sim
