#pragma once
// `landmarker simulate` as a library call: generates the scene, drives through it and writes a
// KITTI raw drive with exact ground truth:
//   <folder>/<date>/calib_cam_to_cam.txt, calib_velo_to_cam.txt, calib_imu_to_velo.txt
//   <folder>/<date>/<date>_drive_NNNN_sync/{velodyne_points,image_02,image_03,oxts}/ (+ image_00/01)
//     velodyne_points/labels/NNNNNNNNNN.label   SemanticKITTI labels (class | landmark id << 16)
//   <folder>/ground_truth/landmarks.json (observed), landmarks_all.json, objects.json, scene.yaml,
//     instances/image_0X/NNNNNNNNNN.png (16-bit landmark ids), coco_image_0X.json
// The map frame of the ground truth is ENU at the first OXTS fix, as build-map uses it.

#include "landmarker/sim/scene_options.h"
#include "landmarker/sim/sim_options.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace landmarker::sim {

/// Wall-clock seconds per stage (for the benchmark and the log).
struct SimStageTimes {
  double scene = 0;         ///< scene generation and BVH build
  double lidar = 0;         ///< LiDAR ray casting
  double cameras = 0;       ///< camera ray casting and shading
  double annotations = 0;   ///< COCO masks
  double encode_write = 0;  ///< PNG encoding and file writing
  double total = 0;
};

struct SimSummary {
  std::filesystem::path drive_folder;  ///< <folder>/<date>/<date>_drive_NNNN_sync
  int frames = 0;
  std::size_t lidar_points = 0;
  std::size_t lidar_beams = 0;
  std::size_t camera_rays = 0;
  int landmarks = 0;            ///< in the scene
  int landmarks_observed = 0;   ///< with at least one LiDAR return
  int annotations = 0;          ///< COCO annotations over all cameras
  SimStageTimes times;
};

/// The scene of `options.scene` ("" = the built-in default street).
SceneOptions ResolveScene(const SimOptions& options);

/// Writes the drive into `folder` (created if needed; normally an empty staging folder).
/// Throws ConfigError for options that cannot work (the drive runs off the street), IoError on
/// write failures, Error(kRuntime) when cancelled.
SimSummary SimulateDrive(const SimOptions& options, const SceneOptions& scene,
                         const std::filesystem::path& folder);

}  // namespace landmarker::sim
