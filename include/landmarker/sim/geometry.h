#pragma once
// The analytic primitives the simulated world is made of (triangles, oriented boxes, capped
// cylinders, ellipsoids): exact ray intersection, the surface normal at a hit, exact signed
// distance, and bounds. Everything is double precision so that ground truth is exact to far
// below a millimetre; the BVH (bvh.h) only uses the bounds.

#include <Eigen/Core>

#include <cstdint>
#include <limits>

namespace landmarker::sim {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// A ray with a unit direction; points are origin + t * direction, t in metres.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

enum class ShapeType : std::uint8_t { kTriangle, kBox, kCylinder, kEllipsoid };

/// One primitive. Field use by type:
/// - triangle: p0 p1 p2 vertices; uv0 uv1 uv2 per-vertex street coordinates (s, d) [m]
/// - box: p0 centre, rotation (world_from_local), extent = half sizes [m]
/// - cylinder: p0 bottom-cap centre, p1 top-cap centre, extent.x() = radius [m]
/// - ellipsoid: p0 centre, rotation (world_from_local), extent = semi-axes [m]
struct Shape {
  ShapeType type = ShapeType::kTriangle;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  Eigen::Vector2d uv0 = Eigen::Vector2d::Zero();
  Eigen::Vector2d uv1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d uv2 = Eigen::Vector2d::Zero();
  int surface = 0;  ///< index into SimScene::surfaces (material, labels, owner)
};

Shape MakeTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   int surface);
Shape MakeBox(const Eigen::Vector3d& center, const Eigen::Matrix3d& world_from_local,
              const Eigen::Vector3d& half_size, int surface);
Shape MakeCylinder(const Eigen::Vector3d& bottom, const Eigen::Vector3d& top, double radius,
                   int surface);
Shape MakeEllipsoid(const Eigen::Vector3d& center, const Eigen::Matrix3d& world_from_local,
                    const Eigen::Vector3d& semi_axes, int surface);

/// Distance t in (t_min, t_max) of the first crossing of the shape's surface, or kNoHit.
double IntersectShape(const Shape& shape, const Ray& ray, double t_min, double t_max);

/// What a hit point looks like: outward unit normal and shape-local coordinates
/// (box/ellipsoid: the point in the local frame; cylinder: (angle, height above p0, radius);
/// triangle: (s, d, 0) interpolated street coordinates).
struct SurfacePoint {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
};
SurfacePoint SurfaceAt(const Shape& shape, const Eigen::Vector3d& point);

/// Exact signed distance to the surface (negative inside; triangles are unsigned) [m].
double SignedDistance(const Shape& shape, const Eigen::Vector3d& point);

/// Axis-aligned bounds (lo, hi) of the shape [m].
void ShapeBounds(const Shape& shape, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

/// Exact distance from a point to the ellipsoid surface x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 (local
/// frame, any axis order), by Eberly's robust bisection; `closest` receives the nearest point.
double DistanceToEllipsoidSurface(const Eigen::Vector3d& semi_axes, const Eigen::Vector3d& point,
                                  Eigen::Vector3d* closest = nullptr);

}  // namespace landmarker::sim
