#pragma once
// How well the scans of a map agree: for non-ground points of each scan, the distance to the
// nearest non-ground point of another scan (of its options.neighbour_scans nearest scans in time;
// neighbours beyond max_distance are not overlap and are left out). Its median is the map's
// pose-quality figure: a few centimetres when poses and deskew are right, growing with pose error.
// Measured on accumulated points before voxel downsampling (the grid itself would add up to a voxel
// of distance).

#include "landmarker/core/point_cloud.h"
#include "landmarker/mapping/mapping_options.h"

#include <cstdint>
#include <vector>

namespace landmarker {

/// Ground points by a lowest-point grid in the x-y plane (z up): a point is ground when it is
/// less than `height` [m] above the lowest point of its `cell` [m] square.
std::vector<bool> GroundMask(const PointCloud& cloud, double cell, double height);

struct ConsistencyResult {
  double median = 0.0;  ///< median nearest-neighbour distance [m]
  double mean = 0.0;    ///< mean of the same distances [m]
  double p90 = 0.0;     ///< 90th percentile [m]
  /// Median distance of the query points to the plane through their 10 nearest neighbours in
  /// that other scan (planar neighbourhoods only): unlike the nearest-neighbour distance it does
  /// not grow with the scan's sampling gaps, so it shows pose and deskew errors better [m].
  double plane_median = 0.0;
  std::size_t plane_matched = 0;  ///< queries with a planar neighbourhood
  std::size_t queries = 0;        ///< query points tried
  std::size_t matched = 0;        ///< queries with a neighbour within max_distance
  std::size_t non_ground = 0;     ///< non-ground points of all scans
  std::size_t scans = 0;          ///< scans with non-ground points
};

/// `cloud` must carry `source` (the scan of each point). Deterministic (an even subsample of at
/// most options.max_queries query points).
ConsistencyResult MeasureCrossScanConsistency(const PointCloud& cloud,
                                              const ConsistencyOptions& options);

}  // namespace landmarker
