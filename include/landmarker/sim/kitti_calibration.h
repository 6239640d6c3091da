#pragma once
// The simulated rig's calibration: KITTI's 2011_09_26 numbers (rotations made exactly
// orthonormal, P_rect scaled with the image size), written as the three KITTI calibration files
// and parsed back, so that the simulator renders with exactly the values a reader will see.

#include <Eigen/Geometry>

#include <array>
#include <string>

namespace landmarker::sim {

struct SimCalibration {
  std::string cam_to_cam_text;   ///< calib_cam_to_cam.txt
  std::string velo_to_cam_text;  ///< calib_velo_to_cam.txt
  std::string imu_to_velo_text;  ///< calib_imu_to_velo.txt

  int width = 1242;              ///< rectified image size [px]
  int height = 375;
  Eigen::Matrix3d rect_from_cam0 = Eigen::Matrix3d::Identity();       ///< R_rect_00
  std::array<Eigen::Matrix<double, 3, 4>, 4> projection;               ///< P_rect_00..03
  Eigen::Isometry3d cam0_from_velo = Eigen::Isometry3d::Identity();   ///< calib_velo_to_cam
  Eigen::Isometry3d velo_from_imu = Eigen::Isometry3d::Identity();    ///< calib_imu_to_velo

  /// The rectified cam-0 frame in the velodyne frame: inverse(R_rect_00 * cam0_from_velo).
  Eigen::Isometry3d VeloFromRect() const;
  Eigen::Isometry3d ImuFromVelo() const { return velo_from_imu.inverse(); }
};

/// Builds the calibration for images scaled by `image_scale` (1 = 1242x375); `calib_time` is
/// the "DD-Mon-YYYY HH:MM:SS" written on the calib_time lines.
SimCalibration MakeSimCalibration(double image_scale, const std::string& calib_time);

}  // namespace landmarker::sim
