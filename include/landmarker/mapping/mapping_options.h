#pragma once
// The `mapping` configuration section: how scans are cleaned, motion-compensated, accumulated
// and voxel-downsampled into a map, and how the map's cross-scan consistency is measured.

#include "landmarker/config/fields.h"

#include <string>
#include <vector>

namespace landmarker {

/// The cross-scan consistency figure (median nearest-neighbour distance between non-ground
/// points of different scans), measured on the accumulated points before downsampling.
struct ConsistencyOptions {
  /// Measure it when the map has at most this many scans (0 = never) [scans].
  int max_scans = 30;
  /// Ground removal: cell size of the lowest-point grid [m].
  double ground_cell = 1.0;
  /// Points less than this above their cell's lowest point are ground [m].
  double ground_height = 0.3;
  /// Neighbours further than this are not overlap and are not counted [m].
  double max_distance = 1.0;
  /// At most this many query points (an even, deterministic subsample) [points].
  int max_queries = 100000;
  /// Each scan is compared with this many scans nearest to it in time order (bounds the cost
  /// on long drives; 4 compares all pairs of 5 scans) [scans].
  int neighbour_scans = 4;

  void Visit(FieldVisitor& v) {
    v.Field("max_scans", max_scans, "measure when the map has at most this many scans (0 = never)",
            Bounds{0, 1e6});
    v.Field("ground_cell", ground_cell, "ground removal grid cell [m]", Bounds{0.05, 100.0});
    v.Field("ground_height", ground_height,
            "points less than this above their cell's lowest point are ground [m]", kPositive);
    v.Field("max_distance", max_distance,
            "nearest neighbours further than this are not overlap and are ignored [m]", kPositive);
    v.Field("max_queries", max_queries, "query points at most (even subsample)", Bounds{1, 1e9});
    v.Field("neighbour_scans", neighbour_scans,
            "compare each scan with this many scans nearest to it in time order", Bounds{1, 1000});
  }
};

struct MappingOptions {
  /// Per-point motion compensation: auto = when the drive times its points (KITTI raw), on
  /// (an error if it cannot), off.
  std::string deskew = "auto";
  /// Points further than this from the LiDAR are dropped [m].
  double max_range = 50.0;
  /// Ego-vehicle box in the LiDAR frame [xmin, xmax, ymin, ymax, zmin, zmax] (m); points inside
  /// are dropped. The default fits KITTI's Passat; a rig.yaml lidar.ego_box takes precedence.
  std::vector<double> ego_box = {-3.0, 2.8, -1.7, 1.7, -3.0, 0.5};
  /// Voxel edge of the downsampling grid (0 = keep every point) [m].
  double voxel_size = 0.05;
  ConsistencyOptions consistency;

  void Visit(FieldVisitor& v) {
    v.Field("deskew", deskew,
            "per-point motion compensation: auto (when points are timed), on, off",
            {"auto", "on", "off"});
    v.Field("max_range", max_range, "drop points further than this from the LiDAR [m]", kPositive);
    v.Field("ego_box", ego_box,
            "ego vehicle box in the LiDAR frame [xmin, xmax, ymin, ymax, zmin, zmax] (m); "
            "rig.yaml lidar.ego_box overrides",
            6, kAnyValue);
    v.Field("voxel_size", voxel_size,
            "voxel edge of the downsampling hash grid; each voxel keeps its centroid (0 = off) [m]",
            Bounds{0.0, 100.0});
    v.Section("consistency",
              "cross-scan consistency: median nearest-neighbour distance between non-ground\n"
              "points of different scans, before downsampling (a pose-quality figure)",
              [&](FieldVisitor& s) { consistency.Visit(s); });
  }

  std::vector<std::string> Check() {
    auto problems = CheckFields(*this);
    if (ego_box.size() == 6 &&
        (ego_box[0] > ego_box[1] || ego_box[2] > ego_box[3] || ego_box[4] > ego_box[5])) {
      problems.push_back("ego_box: each min must be <= its max");
    }
    if (voxel_size > 0.0 && voxel_size < 0.001)
      problems.push_back("voxel_size: must be 0 (off) or >= 0.001 m");
    return problems;
  }
};

}  // namespace landmarker
