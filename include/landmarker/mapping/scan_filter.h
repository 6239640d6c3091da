#pragma once
// Per-scan cleaning before accumulation, in the LiDAR frame: the ego vehicle's own points (a
// box around the sensor) and points beyond the maximum range are dropped.

#include "landmarker/core/point_cloud.h"

#include <vector>

namespace landmarker {

/// Keeps the points of `scan` outside `ego_box` ([xmin, xmax, ymin, ymax, zmin, zmax] in the
/// LiDAR frame [m]; empty = no box) and within `max_range` [m] of the sensor; channels follow.
PointCloud CropScan(const PointCloud& scan, const std::vector<double>& ego_box, double max_range);

}  // namespace landmarker
