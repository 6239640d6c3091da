#pragma once
// Which ground-truth landmarks a map actually observed. A simulator's ground truth lists every
// landmark that got a LiDAR return, but a map is cropped (mapping.max_range) and a landmark seen
// only from far away leaves nothing in it; scoring those as misses measures the map, not the
// detector. A landmark counts as observed when enough map points stand in a disc around it.

#include "landmarker/core/point_cloud.h"
#include "landmarker/io/landmarks_json.h"

namespace landmarker {

struct ObservedOptions {
  /// Horizontal radius of the disc around a landmark's centroid [m].
  double radius = 0.5;
  /// Points count only this far above the lowest point of the disc (the ground) [m].
  double min_height = 0.5;
  /// A landmark is observed with at least this many counted points [points].
  int min_points = 20;
};

/// The landmarks of `truth` (same order, ids kept) that `map` observed. Both in the map frame
/// (each set's map_offset / the cloud's origin applied). Non-finite points are ignored.
LandmarkSet ObservedLandmarks(const LandmarkSet& truth, const PointCloud& map,
                              const ObservedOptions& options = {});

}  // namespace landmarker
