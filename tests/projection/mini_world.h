#pragma once
// A tiny analytic world for known-answer projection tests: a ground plane, vertical cylinders,
// spheres, axis-aligned boxes and capsules (rods between any two points: branches, lamp arms),
// each with an instance id. A simulated LiDAR samples it by ray casting (so points exist only
// where a sensor could see them, like a real map), and the exact instance mask of a camera is
// obtained by casting one ray through every pixel centre.

#include "landmarker/core/point_cloud.h"
#include "landmarker/dataset/camera.h"
#include "landmarker/export/mask.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace landmarker::test {

struct MiniShape {
  enum Kind { kGround, kCylinder, kSphere, kBox, kCapsule } kind = kGround;
  /// cylinder base centre / sphere centre / box lo / capsule axis start
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  ///< box hi / capsule axis end
  double radius = 0.0;
  double height = 0.0;
  int instance = 0;                             ///< 0 = background
};

class MiniWorld {
 public:
  // Unused corners are zero ({} would leave an Eigen vector uninitialised).
  static inline const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();
  void AddGround() { shapes_.push_back({MiniShape::kGround, kZero, kZero, 0, 0, 0}); }
  void AddCylinder(const Eigen::Vector3d& base, double radius, double height, int instance) {
    shapes_.push_back({MiniShape::kCylinder, base, kZero, radius, height, instance});
  }
  void AddSphere(const Eigen::Vector3d& centre, double radius, int instance) {
    shapes_.push_back({MiniShape::kSphere, centre, kZero, radius, 0, instance});
  }
  void AddBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int instance) {
    shapes_.push_back({MiniShape::kBox, lo, hi, 0, 0, instance});
  }
  /// A cylinder of `radius` around the segment from `start` to `end`, with round ends.
  void AddCapsule(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double radius,
                  int instance) {
    shapes_.push_back({MiniShape::kCapsule, start, end, radius, 0, instance});
  }

  /// Nearest hit along origin + t dir (dir unit); returns t (inf if none) and the instance.
  double Cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, int& instance) const {
    double best = std::numeric_limits<double>::infinity();
    instance = -1;
    for (const auto& s : shapes_) {
      const double t = Hit(s, o, d);
      if (t < best) {
        best = t;
        instance = s.instance;
      }
    }
    return best;
  }

  /// A LiDAR at `position` scanning azimuths [az0, az1] and elevations [el0, el1] (deg) with the
  /// given steps; points up to max_range. Labels carry the instance id in the high 16 bits.
  void Scan(const Eigen::Vector3d& position, double az0, double az1, double az_step, double el0,
            double el1, double el_step, double max_range, PointCloud& out) const {
    const double deg = M_PI / 180.0;
    for (double el = el0; el <= el1 + 1e-9; el += el_step) {
      for (double az = az0; az <= az1 + 1e-9; az += az_step) {
        const Eigen::Vector3d d(std::cos(el * deg) * std::cos(az * deg),
                                std::cos(el * deg) * std::sin(az * deg), std::sin(el * deg));
        int instance = 0;
        const double t = Cast(position, d, instance);
        if (!(t < max_range)) continue;
        out.points.push_back((position + t * d).cast<float>());
        out.label.push_back(static_cast<std::uint32_t>(std::max(instance, 0)) << 16);
      }
    }
  }

  /// Exact instance image: id of the first surface hit through every pixel centre (0 = none).
  std::vector<int> Render(const CameraModel& camera, const Eigen::Isometry3d& cam_from_map) const {
    const Eigen::Isometry3d map_from_cam = cam_from_map.inverse();
    const Eigen::Vector3d o = map_from_cam.translation();
    std::vector<int> ids(static_cast<std::size_t>(camera.width) * camera.height, 0);
    const Eigen::Matrix3d K_inv = camera.K.inverse();
    for (int y = 0; y < camera.height; ++y) {
      for (int x = 0; x < camera.width; ++x) {
        const Eigen::Vector3d ray_cam = K_inv * Eigen::Vector3d(x, y, 1.0);
        const Eigen::Vector3d d = (map_from_cam.linear() * ray_cam).normalized();
        int instance = 0;
        Cast(o, d, instance);
        ids[static_cast<std::size_t>(y) * camera.width + x] = std::max(instance, 0);
      }
    }
    return ids;
  }

 private:
  static double Hit(const MiniShape& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kEps = 1e-9;
    switch (s.kind) {
      case MiniShape::kGround: {
        if (d.z() >= -kEps) return kInf;
        const double t = -o.z() / d.z();
        return t > kEps ? t : kInf;
      }
      case MiniShape::kSphere:
        return SphereHit(s.a, s.radius, o, d);
      case MiniShape::kCylinder: {
        const double ox = o.x() - s.a.x(), oy = o.y() - s.a.y();
        const double A = d.x() * d.x() + d.y() * d.y();
        double best = kInf;
        if (A > kEps) {
          const double B = ox * d.x() + oy * d.y(), C = ox * ox + oy * oy - s.radius * s.radius;
          const double disc = B * B - A * C;
          if (disc >= 0) {
            const double t = (-B - std::sqrt(disc)) / A;
            const double z = o.z() + t * d.z();
            if (t > kEps && z >= s.a.z() && z <= s.a.z() + s.height) best = t;
          }
        }
        if (std::abs(d.z()) > kEps) {  // top cap
          const double t = (s.a.z() + s.height - o.z()) / d.z();
          const double x = ox + t * d.x(), y = oy + t * d.y();
          if (t > kEps && x * x + y * y <= s.radius * s.radius) best = std::min(best, t);
        }
        return best;
      }
      case MiniShape::kBox: {
        double t0 = -kInf, t1 = kInf;
        for (int i = 0; i < 3; ++i) {
          if (std::abs(d[i]) < kEps) {
            if (o[i] < s.a[i] || o[i] > s.b[i]) return kInf;
            continue;
          }
          double ta = (s.a[i] - o[i]) / d[i], tb = (s.b[i] - o[i]) / d[i];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        return (t0 <= t1 && t0 > kEps) ? t0 : kInf;
      }
      case MiniShape::kCapsule: {
        // The side: distance to the axis line is the radius, between the ends; else the caps.
        const Eigen::Vector3d axis = s.b - s.a;
        const double length = axis.norm();
        const Eigen::Vector3d u = axis / length, w = o - s.a;
        const Eigen::Vector3d dp = d - d.dot(u) * u, wp = w - w.dot(u) * u;
        const double A = dp.squaredNorm(), B = wp.dot(dp);
        const double disc = B * B - A * (wp.squaredNorm() - s.radius * s.radius);
        double best = kInf;
        if (A > kEps && disc >= 0) {
          const double t = (-B - std::sqrt(disc)) / A;
          const double along = (w + t * d).dot(u);
          if (t > kEps && along >= 0 && along <= length) best = t;
        }
        return std::min({best, SphereHit(s.a, s.radius, o, d), SphereHit(s.b, s.radius, o, d)});
      }
    }
    return kInf;
  }

  static double SphereHit(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& o,
                          const Eigen::Vector3d& d) {
    const Eigen::Vector3d oc = o - centre;
    const double b = oc.dot(d), c = oc.squaredNorm() - radius * radius;
    const double disc = b * b - c;
    if (disc < 0) return std::numeric_limits<double>::infinity();
    const double t = -b - std::sqrt(disc);
    return t > 1e-9 ? t : std::numeric_limits<double>::infinity();
  }

  std::vector<MiniShape> shapes_;
};

/// A KITTI-like rectified camera (1242 x 375, f = 721 px).
inline CameraModel KittiLikeCamera() {
  CameraModel c;
  c.name = "image_02";
  c.width = 1242;
  c.height = 375;
  c.K << 721.5, 0, 609.6, 0, 721.5, 172.9, 0, 0, 1;
  return c;
}

/// cam_from_map of a camera at `position` looking along map +x (map z up, camera y down).
inline Eigen::Isometry3d ForwardCamera(const Eigen::Vector3d& position, double yaw_rad = 0.0) {
  Eigen::Matrix3d map_from_cam_rot;
  // camera x = -map y, camera y = -map z, camera z = map x (before yaw).
  map_from_cam_rot << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d map_from_cam = Eigen::Isometry3d::Identity();
  map_from_cam.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                          map_from_cam_rot;
  map_from_cam.translation() = position;
  return map_from_cam.inverse();
}

/// The binary mask of one instance id in an instance image.
inline BinaryMask InstanceOf(const std::vector<int>& ids, int width, int height, int instance) {
  BinaryMask m(width, height);
  for (std::size_t i = 0; i < ids.size(); ++i) m.pixels[i] = ids[i] == instance ? 1 : 0;
  return m;
}

inline double MaskIou(const BinaryMask& a, const BinaryMask& b) {
  std::int64_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    inter += (a.pixels[i] && b.pixels[i]) ? 1 : 0;
    uni += (a.pixels[i] || b.pixels[i]) ? 1 : 0;
  }
  return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

inline double BoxIou(const PixelBox& a, const PixelBox& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.w, b.x + b.w), y1 = std::min(a.y + a.h, b.y + b.h);
  const double inter = std::max(0, x1 - x0) * static_cast<double>(std::max(0, y1 - y0));
  const double uni = static_cast<double>(a.w) * a.h + static_cast<double>(b.w) * b.h - inter;
  return uni <= 0 ? 0.0 : inter / uni;
}

}  // namespace landmarker::test
