#pragma once
// The ego car's continuous motion along the right lane: distance s(t) with a slow speed change,
// a small lane-keeping sway, yaw along the velocity, pitch from the road gradient and roll from
// the camber. Poses are of the IMU (x forward, y left, z up) in the scene's world frame, defined
// for any time, so every LiDAR firing gets its own exact pose.

#include "landmarker/sim/scene_options.h"
#include "landmarker/sim/street.h"

#include <Eigen/Geometry>

#include <cstdint>

namespace landmarker::sim {

/// Height of the KITTI OXTS unit above the road [m] (the velodyne sits 0.80 m higher).
inline constexpr double kImuHeight = 0.93;

class DriveTrajectory {
 public:
  DriveTrajectory() = default;
  /// `street` must outlive the trajectory; phases of the speed and sway waves come from `seed`.
  DriveTrajectory(const StreetGeometry& street, const DriveOptions& options, std::uint64_t seed);

  /// world_from_imu at t seconds after the first frame's stamp.
  Eigen::Isometry3d WorldFromImu(double t) const;
  /// Distance along the street [m].
  double DistanceAt(double t) const;
  /// Lateral offset from the centreline [m] (negative: right of it).
  double LateralAt(double t) const;
  /// World-frame velocity [m/s] and acceleration [m/s^2] of the IMU (central differences).
  Eigen::Vector3d Velocity(double t) const;
  Eigen::Vector3d Acceleration(double t) const;
  /// Angular rate in the IMU frame [rad/s].
  Eigen::Vector3d AngularRateBody(double t) const;

 private:
  const StreetGeometry* street_ = nullptr;
  DriveOptions options_;
  double speed_phase_ = 0.0;
  double sway_phase_ = 0.0;
};

}  // namespace landmarker::sim
