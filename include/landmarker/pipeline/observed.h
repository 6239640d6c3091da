#pragma once
// Which ground-truth landmarks a map actually observed. A simulator's ground truth lists every
// landmark that got a LiDAR return, but a map is cropped (mapping.max_range) and a landmark seen
// only from far away leaves nothing in it; scoring those as misses measures the map, not the
// detector. A landmark counts as observed when enough map points stand in a disc around it.
// Likewise a LiDAR that looks at most 2 degrees up never scans the tops of tall landmarks, so a
// detected height can only be checked against the part the map saw: with a map whose points
// carry their landmark's id (SemanticKITTI labels, id in the upper 16 bits, as the simulator
// writes them), seen_heights cuts each ground-truth height down to that part.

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
  /// Replace each kept landmark's height by the height the map saw of it: from its base to the
  /// highest map point labelled with its id (never more than its true height). Landmarks
  /// without labelled points keep their height. Needs map.label.
  bool seen_heights = false;
};

/// The landmarks of `truth` (same order, ids kept) that `map` observed. Both in the map frame
/// (each set's map_offset / the cloud's origin applied). Non-finite points are ignored.
/// Throws an input Error when seen_heights is asked for and the map has no labels.
LandmarkSet ObservedLandmarks(const LandmarkSet& truth, const PointCloud& map,
                              const ObservedOptions& options = {});

}  // namespace landmarker
