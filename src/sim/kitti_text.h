#pragma once
// Internal: the text files of the KITTI raw layout the simulator writes (timestamps, OXTS
// lines and their dataformat.txt).

#include "landmarker/geo/geodetic.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace landmarker::sim {

/// "YYYY-MM-DD HH:MM:SS" (optionally ".fffffffff") in UTC -> nanoseconds since the epoch;
/// throws ConfigError naming `key` when malformed.
std::int64_t ParseUtcTime(const std::string& text, const std::string& key);
/// Nanoseconds since the epoch -> "YYYY-MM-DD HH:MM:SS.fffffffff" (KITTI timestamps.txt).
std::string FormatKittiTimestamp(std::int64_t ns);
/// "YYYY_MM_DD" of a time.
std::string FormatDateFolder(std::int64_t ns);
/// "DD-Mon-YYYY HH:MM:SS" (KITTI calib_time).
std::string FormatCalibTime(std::int64_t ns);

/// One OXTS record (units as in dataformat.txt).
struct OxtsRecord {
  GeoPoint position;
  double roll = 0, pitch = 0, yaw = 0;
  double vn = 0, ve = 0, vf = 0, vl = 0, vu = 0;
  Eigen::Vector3d accel_body = Eigen::Vector3d::Zero();     ///< ax ay az
  Eigen::Vector3d accel_level = Eigen::Vector3d::Zero();    ///< af al au
  Eigen::Vector3d rate_body = Eigen::Vector3d::Zero();      ///< wx wy wz
  Eigen::Vector3d rate_level = Eigen::Vector3d::Zero();     ///< wf wl wu
  double pos_accuracy = 0.01, vel_accuracy = 0.01;
  int navstat = 4, numsats = 11, posmode = 6, velmode = 6, orimode = 6;
};
/// The 30 values on one line (shortest round-trip decimal for every real number).
std::string FormatOxtsLine(const OxtsRecord& record);
/// KITTI's oxts/dataformat.txt, verbatim.
const std::string& OxtsDataFormat();

}  // namespace landmarker::sim
