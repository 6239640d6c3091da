#pragma once
// The `sim` configuration section: how `landmarker simulate` drives and records (seed, frames,
// timing, LiDAR and camera models, OXTS noise). What the street looks like is the scene file's
// job (scene_options.h). Header-only so that the config module can hold it without linking sim.

#include "landmarker/config/fields.h"

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker::sim {

struct LidarSimOptions {
  int azimuth_steps = 4000;         ///< firings per revolution (0.09 deg); HDL-64E at 10 Hz: ~2083
  double range_noise = 0.02;        ///< [m] Gaussian sigma along the beam
  double dropout = 0.01;            ///< chance that a return is lost (more on dark or far surfaces)
  double outlier_rate = 0.0003;     ///< chance per beam of a spurious return (label 99)
  double max_range = 120.0;         ///< [m]
  double min_range = 0.9;           ///< [m]
  double reflectance_noise = 0.02;  ///< sigma of the reflectance channel
  double foliage_depth = 0.5;       ///< [m] mean depth a beam enters foliage (0 = surface)

  void Visit(FieldVisitor& v) {
    v.Field("azimuth_steps", azimuth_steps,
            "firings per revolution (4000 = 0.09 deg; a real HDL-64E at 10 Hz gives ~2083); "
            "points per scan grow linearly with it",
            Bounds{16, 20000});
    v.Field("range_noise", range_noise, "Gaussian range noise along the beam, sigma [m]",
            Bounds{0, 1});
    v.Field("dropout", dropout,
            "chance that a return is lost (raised further on dark and far surfaces)", kUnit);
    v.Field("outlier_rate", outlier_rate, "chance per beam of a spurious return (label 99)", kUnit);
    v.Field("max_range", max_range, "maximum range [m]", Bounds{5, 1000});
    v.Field("min_range", min_range, "minimum range [m]", Bounds{0, 5});
    v.Field("reflectance_noise", reflectance_noise, "Gaussian noise of the reflectance, sigma",
            Bounds{0, 1});
    v.Field("foliage_depth", foliage_depth,
            "mean depth a beam enters crowns and bushes before it returns (exponentially "
            "distributed; beams that leave the foliage go on to what lies behind); 0 = a solid "
            "surface [m]",
            Bounds{0, 10});
  }
};

struct CameraSimOptions {
  bool enabled = true;       ///< render image_02/03 with masks and COCO
  bool grey = false;         ///< also render the grey image_00/01
  double scale = 1.0;        ///< image size factor (1 = 1242x375); P_rect is scaled to match
  int png_compression = 1;   ///< zlib level of every PNG (0-9)

  void Visit(FieldVisitor& v) {
    v.Field("enabled", enabled,
            "render the colour cameras image_02/03 with instance masks and COCO ground truth");
    v.Field("grey", grey, "also render the grey cameras image_00/01");
    v.Field("scale", scale,
            "image size factor (1 = KITTI's 1242x375); P_rect in the calibration is scaled to match",
            Bounds{0.05, 2.0});
    v.Field("png_compression", png_compression,
            "zlib compression level of every PNG (higher = smaller and slower)", Bounds{0, 9});
  }
};

struct OxtsSimOptions {
  double position_noise = 0.0;  ///< [m] Gaussian sigma added to the written lat/lon/alt
  double angle_noise = 0.0;     ///< [rad] Gaussian sigma added to the written roll/pitch/yaw

  void Visit(FieldVisitor& v) {
    v.Field("position_noise", position_noise,
            "GNSS noise added to the written OXTS positions, sigma per axis [m] (0 = exact)",
            Bounds{0, 100});
    v.Field("angle_noise", angle_noise,
            "noise added to the written OXTS roll/pitch/yaw, sigma [rad] (0 = exact)", Bounds{0, 1});
  }
};

struct SimOptions {
  static constexpr const char* kSectionDoc =
      "the simulator ('landmarker simulate'): seed, frames, timing and the sensor models. What\n"
      "the street looks like is set by the scene file (sim.scene, datasets/street_default.yaml).\n"
      "Lower lidar.azimuth_steps or cameras.scale for faster, smaller drives; set the noise\n"
      "levels to 0 for exact known-answer data.";
  std::int64_t seed = 1;         ///< layout and noise seed
  int frames = 50;               ///< frames to record
  std::string scene;             ///< scene YAML; "" = the built-in default street
  std::string start_time = "2024-06-14 10:00:00";  ///< UTC time of frame 0's sweep start
  int drive_number = 1;          ///< NNNN of <date>_drive_NNNN_sync
  double frame_rate = 10.0;      ///< [Hz] LiDAR revolutions per second = camera rate
  LidarSimOptions lidar;
  CameraSimOptions cameras;
  OxtsSimOptions oxts;

  void Visit(FieldVisitor& v) {
    v.Field("seed", seed, "seed of the street layout and of all sensor noise", Bounds{0, 9.0e15});
    v.Field("frames", frames, "frames to record (LiDAR sweeps = camera images = OXTS samples)",
            Bounds{1, 100000});
    v.Field("scene", scene,
            "scene file (YAML, see datasets/street_default.yaml); \"\" = the built-in default street");
    v.Field("start_time", start_time, "UTC time of the first sweep start, YYYY-MM-DD HH:MM:SS");
    v.Field("drive_number", drive_number, "drive number NNNN in the folder name <date>_drive_NNNN_sync",
            Bounds{0, 9999});
    v.Field("frame_rate", frame_rate, "LiDAR revolutions per second = camera frame rate [Hz]",
            Bounds{1, 50});
    v.Section("lidar", "HDL-64E-like LiDAR: 64 beams from +2 to -24.9 deg, turning while the car moves",
              [&](FieldVisitor& s) { lidar.Visit(s); });
    v.Section("cameras", "ray-traced rectified cameras with KITTI's calibration",
              [&](FieldVisitor& s) { cameras.Visit(s); });
    v.Section("oxts", "GNSS/INS output", [&](FieldVisitor& s) { oxts.Visit(s); });
  }
};

}  // namespace landmarker::sim
