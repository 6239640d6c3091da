// The ground mesh: cambered road, kerb faces, sidewalks and flat terrain beyond, as triangles
// that carry their street coordinates (s, d) for lane markings and paving in the camera.
#include "scene_builder.h"

#include <algorithm>
#include <cmath>

namespace landmarker::sim {
namespace {

constexpr double kStation = 2.0;       // [m] between mesh stations along the street
constexpr double kEndMargin = 90.0;    // [m] of ground before the start and after the end
constexpr double kOuterWidth = 70.0;   // [m] lateral reach of the ground

}  // namespace

void AddGround(SceneBuilder& b) {
  const StreetGeometry& street = b.street();
  const StreetOptions& o = street.options();
  const double w = street.road_half_width();
  const double walk = street.sidewalk_outer();
  const double kerb_top = -o.camber * w + o.kerb_height;

  const int road = b.NewSurface({0.13f, 0.13f, 0.14f}, 0.18f, semantic::kRoad, Pattern::kAsphalt);
  const int kerb = b.NewSurface({0.50f, 0.50f, 0.48f}, 0.35f, semantic::kSidewalk);
  const int sidewalk =
      b.NewSurface({0.36f, 0.34f, 0.32f}, 0.30f, semantic::kSidewalk, Pattern::kPaving);
  const int terrain = b.NewSurface({0.13f, 0.22f, 0.06f}, 0.40f, semantic::kTerrain, Pattern::kGrass);

  auto vertex = [&](double s, double d, double z_offset) {
    const Eigen::Vector2d xy = street.Centre(s) + d * street.Left(s);
    return Eigen::Vector3d(xy.x(), xy.y(), street.Elevation(s) + z_offset);
  };
  // Adds the quad between stations s0, s1 and lateral positions d0 < d1 (z offsets per d).
  auto quad = [&](double s0, double s1, double d0, double z0, double d1, double z1, int surface) {
    const Eigen::Vector3d a = vertex(s0, d0, z0), bb = vertex(s1, d0, z0);
    const Eigen::Vector3d c = vertex(s1, d1, z1), d = vertex(s0, d1, z1);
    Shape t1 = MakeTriangle(a, bb, c, surface);
    t1.uv0 = {s0, d0};
    t1.uv1 = {s1, d0};
    t1.uv2 = {s1, d1};
    Shape t2 = MakeTriangle(a, c, d, surface);
    t2.uv0 = {s0, d0};
    t2.uv1 = {s1, d1};
    t2.uv2 = {s0, d1};
    b.AddShape(t1);
    b.AddShape(t2);
  };
  // A vertical kerb face at lateral position d between heights z_lo and z_hi.
  auto face = [&](double s0, double s1, double d, double z_lo, double z_hi) {
    const Eigen::Vector3d a = vertex(s0, d, z_lo), bb = vertex(s1, d, z_lo);
    const Eigen::Vector3d c = vertex(s1, d, z_hi), dd = vertex(s0, d, z_hi);
    Shape t1 = MakeTriangle(a, bb, c, kerb);
    Shape t2 = MakeTriangle(a, c, dd, kerb);
    t1.uv0 = t2.uv0 = {s0, d};
    t1.uv1 = {s1, d};
    t1.uv2 = t2.uv1 = {s1, d};
    t2.uv2 = {s0, d};
    b.AddShape(t1);
    b.AddShape(t2);
  };

  const double s_begin = -kEndMargin;
  const int stations = static_cast<int>(std::ceil((street.length() + 2 * kEndMargin) / kStation));
  for (int k = 0; k < stations; ++k) {
    const double s0 = s_begin + k * kStation, s1 = s0 + kStation;
    for (int side : {-1, 1}) {
      auto lo_hi = [&](double a, double za, double c, double zc, int surface) {
        // Strips are given outward from the centre; order them so that d0 < d1.
        if (side > 0) {
          quad(s0, s1, a, za, c, zc, surface);
        } else {
          quad(s0, s1, -c, zc, -a, za, surface);
        }
      };
      lo_hi(0.0, 0.0, w, -o.camber * w, road);
      if (o.kerb_height > 0) face(s0, s1, side * w, -o.camber * w, kerb_top);
      lo_hi(w, kerb_top, walk, kerb_top, sidewalk);
      // The terrain in lateral pieces: long diagonal strips would have huge bounding boxes.
      double d0 = walk;
      for (double step : {1.5, 2.5, 4.0, 6.0, 8.0, 10.0, 13.0, 16.0}) {
        const double d1 = std::min(kOuterWidth, d0 + step);
        lo_hi(d0, kerb_top, d1, kerb_top, terrain);
        d0 = d1;
      }
      if (d0 < kOuterWidth) lo_hi(d0, kerb_top, kOuterWidth, kerb_top, terrain);
    }
  }
}

}  // namespace landmarker::sim
