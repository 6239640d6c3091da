#pragma once
// One camera at one pose, prepared for projecting many points fast: cam_from_map in float, the
// intrinsics, the view frustum as planes in the map frame (for culling grid cells) and, for
// distorted cameras, the normalised-coordinate region where the distortion polynomial is valid.
// Outside that region (far outside the field of view) the polynomial folds back into the image,
// so points there are rejected before it is applied.

#include "landmarker/dataset/camera.h"
#include "landmarker/projection/map_index.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>

namespace landmarker {

/// A point projected into the image.
struct ProjectedPoint {
  float u = 0.0f;      ///< column, pixel centres at integers (OpenCV convention) [px]
  float v = 0.0f;      ///< row [px]
  float depth = 0.0f;  ///< camera z [m]; distance from the camera = depth * |(x, y, 1)|
  float x = 0.0f;      ///< normalised (undistorted) image coordinates x/z, y/z [-]
  float y = 0.0f;
};

class CameraView {
 public:
  /// `margin_px`: how far outside the image a point may project and still be kept (its splat
  /// can reach into the image).
  CameraView(const CameraModel& camera, const Eigen::Isometry3d& cam_from_map,
             const ProjectionOptions& options, double margin_px);

  /// Projects a map point; false when it is behind the near plane, beyond max range, or outside
  /// the (margin-extended) field of view.
  bool Project(const Eigen::Vector3f& point_in_map, ProjectedPoint& out) const {
    const Eigen::Vector3f c = R_ * point_in_map + t_;
    if (c.z() < min_depth_) return false;
    const float inv_z = 1.0f / c.z();
    float x = c.x() * inv_z;
    float y = c.y() * inv_z;
    if (x < x_lo_ || x > x_hi_ || y < y_lo_ || y > y_hi_) return false;
    const float range2 = c.squaredNorm();
    if (range2 > max_range2_) return false;
    out.x = x;
    out.y = y;
    if (distorted_) {
      const float r2 = x * x + y * y;
      if (r2 > max_r2_) return false;
      const float radial = 1.0f + r2 * (k1_ + r2 * (k2_ + r2 * k3_));
      const float xd = x * radial + 2.0f * p1_ * x * y + p2_ * (r2 + 2.0f * x * x);
      const float yd = y * radial + p1_ * (r2 + 2.0f * y * y) + 2.0f * p2_ * x * y;
      x = xd;
      y = yd;
    }
    out.u = fx_ * x + skew_ * y + cx_;
    out.v = fy_ * y + cy_;
    out.depth = c.z();
    return true;
  }

  /// A direction (e.g. a surface normal) from the map frame into the camera frame, as a lazy
  /// Eigen expression (evaluated only where used; `direction_in_map` must outlive it).
  auto RotateToCamera(const Eigen::Vector3f& direction_in_map) const { return R_ * direction_in_map; }

  /// False when no point inside the box [lo, hi] (map frame) can be in view and range.
  bool BoxMayBeVisible(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) const;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Mean focal length [px] (splat sizes, point spacing in pixels).
  float focal() const { return focal_; }
  bool distorted() const { return distorted_; }
  /// Largest normalised radius at which distortion is applied (distorted cameras) [-].
  float max_normalised_radius() const { return std::sqrt(max_r2_); }
  const Eigen::Vector3d& centre_in_map() const { return centre_; }
  bool InImage(float u, float v) const {
    return u >= -0.5f && v >= -0.5f && u < width_ - 0.5f && v < height_ - 0.5f;
  }

 private:
  int width_ = 0, height_ = 0;
  Eigen::Matrix3f R_;
  Eigen::Vector3f t_;
  float fx_ = 1, fy_ = 1, skew_ = 0, cx_ = 0, cy_ = 0, focal_ = 1;
  bool distorted_ = false;
  float k1_ = 0, k2_ = 0, p1_ = 0, p2_ = 0, k3_ = 0, max_r2_ = 0;
  float x_lo_ = 0, x_hi_ = 0, y_lo_ = 0, y_hi_ = 0;
  float min_depth_ = 0.1f, max_range2_ = 1.0f;
  double max_range_ = 1.0;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector4d, 5> planes_;  ///< n . p + d >= 0 inside (map frame)
};

/// The normalised coordinates (x/z, y/z) of pixel (u, v) of a distorted camera, by fixed-point
/// inversion of the distortion (as OpenCV's undistortPoints); exact for undistorted cameras.
Eigen::Vector2d NormalisedFromPixel(const CameraModel& camera, const Eigen::Vector2d& pixel);

}  // namespace landmarker
