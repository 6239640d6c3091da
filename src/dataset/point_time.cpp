#include "landmarker/dataset/point_time.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace landmarker {

LidarRotation ParseLidarRotation(const std::string& name) {
  if (name == "counter_clockwise") return LidarRotation::kCounterClockwise;
  if (name == "clockwise") return LidarRotation::kClockwise;
  throw ConfigError(
      fmt::format("lidar rotation must be clockwise or counter_clockwise, got '{}'", name));
}

std::string LidarRotationName(LidarRotation rotation) {
  return rotation == LidarRotation::kClockwise ? "clockwise" : "counter_clockwise";
}

double SweepFraction(double x, double y, LidarRotation rotation) {
  const double a = std::atan2(y, x);
  const double f = rotation == LidarRotation::kCounterClockwise ? (a + M_PI) / (2.0 * M_PI)
                                                                : (M_PI - a) / (2.0 * M_PI);
  return std::clamp(f, 0.0, 1.0);
}

void StampPointsByAzimuth(PointCloud& scan, std::int64_t start_ns, std::int64_t end_ns,
                          std::int64_t stamp_ns, LidarRotation rotation) {
  const double start = static_cast<double>(start_ns - stamp_ns) * 1e-9;
  const double duration = static_cast<double>(end_ns - start_ns) * 1e-9;
  scan.time.resize(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const auto& p = scan.points[i];
    scan.time[i] = start + SweepFraction(p.x(), p.y(), rotation) * duration;
  }
}

}  // namespace landmarker
