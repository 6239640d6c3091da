#pragma once
// One interface for every kind of drive (KITTI raw, KITTI odometry, a generic rig.yaml, and the
// simulator's output, which uses the KITTI raw layout): the usable LiDAR scans and camera images
// with int64 nanosecond timestamps, the calibration, and the trajectory. Frames whose files,
// timestamps or poses are missing are listed in Drive::skipped with the reason, never guessed.
//
// Frames and naming (transforms are target_from_source):
//   lidar  the scanner's own frame (x forward, y left, z up for KITTI); scans load in it.
//   body   the frame the trajectory moves: the IMU for KITTI raw (OXTS), the LiDAR itself for
//          KITTI odometry, the rig's GNSS/INS or pose frame for rigs.
//   map    the frame the map is built in (Drive::map_frame):
//          "enu"            KITTI raw / GNSS rigs: WGS84 tangent plane at Drive::origin (x east,
//                           y north, z up), origin = the first fix used or poses.origin;
//          "kitti_mercator" the same with poses.convention = kitti_mercator (pykitti poses);
//          "first_lidar"    KITTI odometry: the LiDAR frame of the first scan used;
//          "rig"            a rig's pose file: whatever frame its poses are given in;
//          "lidar"          a rig without trajectory: the (static) LiDAR/body frame.
//   cam    a camera (x right, y down, z forward); CameraModel::cam_from_lidar.
// map_from_lidar(t) = trajectory.PoseAt(t) * body_from_lidar;
// cam_from_map(t)   = cam_from_lidar * inverse(map_from_lidar(t)).
// A map cloud stores local coordinates: map = cloud.origin + point.

#include "landmarker/core/point_cloud.h"
#include "landmarker/dataset/camera.h"
#include "landmarker/dataset/dataset_options.h"
#include "landmarker/dataset/point_time.h"
#include "landmarker/geo/geodetic.h"
#include "landmarker/geo/pose_options.h"
#include "landmarker/geo/trajectory.h"
#include "landmarker/io/cloud_io.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace landmarker {

/// One LiDAR sweep.
struct ScanFrame {
  int index = 0;               ///< frame number (KITTI file number; rig: list position)
  std::filesystem::path path;  ///< the scan file
  std::int64_t stamp_ns = 0;   ///< reference time: the LiDAR faces forward (KITTI camera trigger)
  std::int64_t start_ns = 0;   ///< sweep start (= stamp_ns when the sweep is not timed)
  std::int64_t end_ns = 0;     ///< sweep end
  std::filesystem::path label_path;  ///< per-point labels (SemanticKITTI labels/NNNNNN.label, the
                                     ///< simulator's velodyne_points/labels/), if present
};

/// One camera image.
struct ImageFrame {
  int index = 0;  ///< frame number
  std::filesystem::path path;
  std::int64_t stamp_ns = 0;  ///< the image's stamp; exposure = stamp_ns + model.time_offset_ns
};

/// A camera and its images in time order.
struct CameraStream {
  CameraModel model;
  std::vector<ImageFrame> frames;
};

/// A frame that is not usable, and why.
struct SkippedFrame {
  std::string stream;  ///< "velodyne_points", "image_02", "lidar", ...
  int index = 0;       ///< frame number
  std::string reason;  ///< "no OXTS file", "no scan file", ...
};

/// Where per-point sweep times come from.
enum class PointTimeSource {
  kNone,          ///< untimed: every point at the scan stamp (no deskew possible)
  kAzimuth,       ///< from the azimuth (dataset/point_time.h)
  kFileRelative,  ///< the file's time field, seconds since the sweep start
  kFileAbsolute,  ///< the file's time field, seconds since the epoch
};

struct LidarSpec {
  std::string name = "lidar";
  CloudReadOptions read;  ///< how scan files are read
  PointTimeSource point_time = PointTimeSource::kNone;
  LidarRotation rotation = LidarRotation::kClockwise;  ///< for kAzimuth
  /// The ego vehicle's box in the LiDAR frame [xmin, xmax, ymin, ymax, zmin, zmax] (m) when the
  /// drive knows it (rig.yaml); empty = use mapping.ego_box.
  std::vector<double> ego_box;
};

struct Drive {
  std::string name;                   ///< e.g. "2011_09_26_drive_0001_sync"
  std::string kind;                   ///< "kitti_raw", "kitti_odometry" or "rig"
  std::filesystem::path root;         ///< the drive folder (rig: the data root)
  std::filesystem::path source;       ///< what was opened (folder or rig.yaml)
  std::vector<ScanFrame> scans;       ///< usable scans, in time order
  std::vector<CameraStream> cameras;  ///< every camera stream present, usable frames only
  Trajectory trajectory;              ///< map_from_body over time
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();
  std::string body_frame = "lidar";   ///< "imu", "lidar", "body"
  std::optional<GeoPoint> origin;     ///< geodetic origin of the map frame (georeferenced drives)
  std::string map_frame;              ///< see the header comment
  std::string map_frame_description;  ///< one line for humans
  LidarSpec lidar;
  std::vector<SkippedFrame> skipped;  ///< unusable frames with reasons

  /// The camera stream named `name` (nullptr if none).
  const CameraStream* FindCamera(const std::string& name) const;
};

/// Opens any supported drive. `input`: a KITTI raw `_sync` folder (or its date folder with
/// dataset.drive), a KITTI odometry `sequences/NN` folder, a rig.yaml or a folder holding one.
/// Throws InputError naming the file (and key) for missing or malformed data, ConfigError for
/// bad options.
Drive OpenDrive(const std::filesystem::path& input, const DatasetOptions& dataset = {},
                const PoseOptions& poses = {});

/// "kitti_raw", "kitti_odometry" or "rig" from the folder layout; throws InputError otherwise.
std::string DetectDriveKind(const std::filesystem::path& input);

/// Reads a scan in the LiDAR frame. PointCloud::time holds each point's time in seconds relative
/// to frame.stamp_ns when the drive times its points (empty otherwise); labels are attached
/// when the frame has a label file.
PointCloud LoadScan(const Drive& drive, const ScanFrame& frame);

/// map_from_lidar at time t_ns; nothing where the trajectory has no pose.
std::optional<Eigen::Isometry3d> MapFromLidarAt(const Drive& drive, std::int64_t t_ns);
/// cam_from_map of `camera` at its exposure time t_ns (time offset already applied).
std::optional<Eigen::Isometry3d> CamFromMapAt(const Drive& drive, const CameraStream& camera,
                                              std::int64_t t_ns);
/// cam_from_map for one image (exposure = frame.stamp_ns + camera.model.time_offset_ns).
std::optional<Eigen::Isometry3d> CamFromMapAt(const Drive& drive, const CameraStream& camera,
                                              const ImageFrame& frame);
/// The exposure time of an image [ns].
inline std::int64_t ExposureTime(const CameraStream& camera, const ImageFrame& frame) {
  return frame.stamp_ns + camera.model.time_offset_ns;
}

/// Skipped frames grouped by stream and reason with frame ranges, e.g.
/// "velodyne_points frames 6-24, 26-44 (38): no scan file".
std::vector<std::string> SummarizeSkipped(const std::vector<SkippedFrame>& skipped);
/// A few lines describing the drive (kind, frames, cameras, map frame) for logs.
std::string DescribeDrive(const Drive& drive);

}  // namespace landmarker
