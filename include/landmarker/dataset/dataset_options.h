#pragma once
// The `dataset` configuration section: which drive to open, which frames, and how the LiDAR
// sweep is timed. Poses are configured in the `poses` section (geo/pose_options.h).

#include "landmarker/config/fields.h"

#include <string>
#include <vector>

namespace landmarker {

struct DatasetOptions {
  /// Drive kind; auto = by layout (rig.yaml / velodyne_points+oxts / calib.txt+velodyne).
  std::string kind = "auto";
  /// KITTI raw: the drive to open when the input is a date folder ("0001" or the folder name).
  std::string drive;
  /// Frame selection "A:B[:S]" (frame numbers A..B inclusive, every S-th); "" = all.
  std::string frames;
  /// KITTI odometry: poses file (3x4 cam0 poses per line); "" = dataset/poses/NN.txt or
  /// the sequence's poses.txt.
  std::string poses_file;
  /// Per-point time within a sweep: auto (KITTI raw: azimuth; odometry: none, its scans are
  /// treated as already compensated; rig: as its rig.yaml says), azimuth or none.
  std::string point_time = "auto";
  /// Spin direction seen from above of a LiDAR timed by azimuth. KITTI's HDL-64E turns
  /// clockwise (measured on the shared drive, see dataset/point_time.h).
  std::string lidar_rotation = "clockwise";
  /// Sweep duration when a format has no sweep start/end stamps (KITTI odometry, rigs) [s].
  double sweep_period = 0.1;
  /// Check every image's size (header only) against its camera's calibrated size.
  bool check_image_size = true;

  void Visit(FieldVisitor& v) {
    v.Field("kind", kind, "drive layout; auto = detect from the folder",
            {"auto", "kitti_raw", "kitti_odometry", "rig"});
    v.Field("drive", drive,
            "KITTI raw: drive to open when --input is a date folder (\"0001\" or the folder name)");
    v.Field("frames", frames,
            "frames A:B[:S] (frame numbers A..B inclusive, every S-th); \"\" = all");
    v.Field("poses_file", poses_file,
            "KITTI odometry poses (3x4 per line, cam0 frame); \"\" = dataset/poses/NN.txt");
    v.Field("point_time", point_time,
            "per-point sweep time for deskew: auto (KITTI raw azimuth, odometry none, rig as "
            "declared), azimuth, none",
            {"auto", "azimuth", "none"});
    v.Field("lidar_rotation", lidar_rotation,
            "spin direction seen from above of an azimuth-timed LiDAR (KITTI's HDL-64E: clockwise)",
            {"counter_clockwise", "clockwise"});
    v.Field("sweep_period", sweep_period,
            "sweep duration for formats without sweep start/end stamps [s]", Bounds{1e-3, 10.0});
    v.Field("check_image_size", check_image_size,
            "compare every image's size (from its header) with the calibrated camera size");
  }
};

}  // namespace landmarker
