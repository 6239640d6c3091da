#pragma once
// A camera: pinhole intrinsics with optional radial-tangential distortion, image size, and where
// it sits relative to the LiDAR. KITTI's rectified P_rect = K [I | t] is folded into K and the
// extrinsic (cam_from_lidar includes t), so every camera projects the same way.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace landmarker {

struct CameraModel {
  std::string name;              ///< stream name, e.g. "image_02" or "CAM_FRONT"
  int width = 0;                 ///< image width [px]
  int height = 0;                ///< image height [px]
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  ///< intrinsics [px]
  /// Distortion k1 k2 p1 p2 [k3] (OpenCV radial-tangential); empty = none (rectified images).
  std::vector<double> distortion;
  /// Extrinsic: a point in the LiDAR frame -> the camera frame (x right, y down, z forward) [m].
  Eigen::Isometry3d cam_from_lidar = Eigen::Isometry3d::Identity();
  /// Camera timestamp minus the image file's stamp [ns] (a rig's known trigger delay).
  std::int64_t time_offset_ns = 0;

  /// Pixel coordinates of a point given in the camera frame (OpenCV convention: the centre of the
  /// top-left pixel is (0, 0)), or nothing when it is behind the camera (z <= min_depth [m]).
  /// Distortion is applied as is: callers reject points far outside the field of view first,
  /// where the polynomial folds back into the image.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point_in_camera,
                                         double min_depth = 0.1) const;
  /// True if pixel `p` lies inside the image.
  bool Contains(const Eigen::Vector2d& p) const {
    return p.x() >= -0.5 && p.y() >= -0.5 && p.x() < width - 0.5 && p.y() < height - 0.5;
  }
};

/// Splits a KITTI rectified projection P = K [I | t] into K and t (t = K^-1 * P.col(3)) [m].
void DecomposeRectifiedProjection(const Eigen::Matrix<double, 3, 4>& P, Eigen::Matrix3d& K,
                                  Eigen::Vector3d& t);

}  // namespace landmarker
