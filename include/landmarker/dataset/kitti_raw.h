#pragma once
// KITTI raw `_sync` drives: <date>/calib_{cam_to_cam,velo_to_cam,imu_to_velo}.txt and
// <date>/<date>_drive_NNNN_sync/{image_00..03, velodyne_points, oxts}/ (layout in DOMAIN.md).
// The body frame is the IMU (OXTS); cameras are the rectified image_xx streams, projecting as
// P_rect_xx * R_rect_00 * [R|T]_velo_to_cam, folded into K and cam_from_lidar.

#include "landmarker/dataset/camera.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/geo/ins_pose.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker {

struct KittiRawCalibration {
  Eigen::Isometry3d velo_from_imu = Eigen::Isometry3d::Identity();  ///< calib_imu_to_velo.txt
  Eigen::Isometry3d cam0_from_velo =
      Eigen::Isometry3d::Identity();  ///< calib_velo_to_cam (unrectified cam 0)
  Eigen::Matrix3d rect00_from_cam0 = Eigen::Matrix3d::Identity();  ///< R_rect_00
  std::vector<CameraModel> cameras;  ///< image_00..image_03, rectified (no frames)
};

/// Reads and validates the date folder's calibration triple.
KittiRawCalibration ReadKittiRawCalibration(const std::filesystem::path& date_folder);

/// The fix of one OXTS line (30 values: lat lon alt roll pitch yaw ...); throws InputError
/// naming `file` for a malformed line.
InsFix ParseOxtsLine(const std::string& line, const std::string& file);

/// Opens a drive folder (or a date folder plus dataset.drive).
Drive OpenKittiRaw(const std::filesystem::path& input, const DatasetOptions& dataset,
                   const PoseOptions& poses);

}  // namespace landmarker
