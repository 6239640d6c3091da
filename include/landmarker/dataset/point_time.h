#pragma once
// When each point of a spinning-LiDAR sweep was measured, for motion compensation (deskew).
//
// The azimuth model (KITTI raw's HDL-64E, and the simulator, which stamps points the same way):
// in the LiDAR frame (x forward, y left, z up) the azimuth is a = atan2(y, x) in (-pi, pi].
// A sweep starts and ends facing backwards (-x, a = +-pi) at `start_ns` / `end_ns` and faces
// forward (a = 0) half-way, which is the scan timestamp `stamp_ns` (the moment the KITTI cameras
// are triggered). The head turns at a constant rate, so a point's sweep fraction is
//   counter-clockwise seen from above (a increases with time): f = (a + pi) / (2 pi)
//   clockwise seen from above        (a decreases with time): f = (pi - a) / (2 pi)
// and its time is start_ns + f * (end_ns - start_ns). Points carry that time in
// PointCloud::time as seconds relative to stamp_ns (negative before the stamp).
//
// KITTI's HDL-64E turns CLOCKWISE seen from above (Velodyne's documented spin; KISS-ICP's KITTI
// raw reader uses the same model). Measured on the shared drive (frames 0-4, 13 m/s): the
// median point-to-plane distance between scans within 12 m is 14.1 mm with the clockwise model,
// 14.4 mm without deskew and 16.3 mm with the counter-clockwise model (the wrong direction
// doubles the skew instead of removing it). dataset.lidar_rotation defaults to clockwise; a
// simulator writing the KITTI raw layout must stamp its points the same way (SweepFraction).

#include "landmarker/core/point_cloud.h"

#include <cstdint>
#include <string>

namespace landmarker {

enum class LidarRotation { kCounterClockwise, kClockwise };  ///< seen from above (z up)

/// "counter_clockwise" / "clockwise"; throws ConfigError otherwise.
LidarRotation ParseLidarRotation(const std::string& name);
std::string LidarRotationName(LidarRotation rotation);

/// Fraction of the sweep in [0, 1] at which a point at (x, y) in the LiDAR frame was measured.
double SweepFraction(double x, double y, LidarRotation rotation);

/// Fills scan.time with the azimuth model's time of each point, in seconds relative to stamp_ns.
void StampPointsByAzimuth(PointCloud& scan, std::int64_t start_ns, std::int64_t end_ns,
                          std::int64_t stamp_ns, LidarRotation rotation);

}  // namespace landmarker
