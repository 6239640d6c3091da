#pragma once
// Building a map from a drive: for every usable scan (in time order) read it, drop the ego
// vehicle and far points, move it into the map frame with per-point motion compensation, and
// accumulate it into the voxel hash grid. The map keeps intensity and, in `source`, the frame
// number of the scan each point came from. Also writes map.json, the map's description.

#include "landmarker/core/point_cloud.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/mapping/consistency.h"
#include "landmarker/mapping/mapping_options.h"

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace landmarker {

/// What happened to one scan.
struct MapScanRecord {
  int index = 0;  ///< frame number (the `source` value of its points)
  std::int64_t stamp_ns = 0;
  std::size_t points_read = 0;
  std::size_t points_kept = 0;  ///< after cropping and pose lookup
};

struct MapBuildResult {
  PointCloud map;                     ///< map frame, map = map.origin + point; intensity + source
  std::vector<MapScanRecord> scans;   ///< scans used
  std::vector<SkippedFrame> skipped;  ///< scans dropped while building (empty after cropping)
  bool deskewed = false;
  std::size_t points_accumulated = 0;            ///< before voxel downsampling
  std::optional<ConsistencyResult> consistency;  ///< when measured (see ConsistencyOptions)
  double seconds = 0.0;                          ///< wall time of the whole build [s]
};

/// Resolves mapping.deskew for a drive: true if points are timed (auto/on); throws ConfigError
/// for "on" when the drive has no per-point times.
bool ShouldDeskew(const Drive& drive, const MappingOptions& options);

/// Builds the map of all of `drive.scans`; throws InputError when there is no usable scan.
MapBuildResult BuildMap(const Drive& drive, const MappingOptions& options = {});

/// map.json: frame, geodetic origin, map offset, scans used, point count, skipped frames (from
/// opening and building), deskew, voxel size, consistency. `map_file` is the cloud's file name.
std::string MapJson(const Drive& drive, const MapBuildResult& result, const MappingOptions& options,
                    const std::string& map_file);

}  // namespace landmarker
