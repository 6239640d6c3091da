#include "landmarker/projection/top_seen.h"

#include "landmarker/core/log.h"
#include "landmarker/projection/scan_positions.h"

#include <algorithm>
#include <cmath>

namespace landmarker {
namespace {

// Share of points above the quantile that sets the reach (points merged from other scans).
constexpr double kTailShare = 0.001;
// Points nearer than this move most in elevation with their time within the sweep [m].
constexpr double kFarRange = 15.0;
// Far points needed before only they count.
constexpr std::size_t kMinFarPoints = 1000;
// Points the quantiles are taken over at most (an even subsample of larger maps): a million
// fixes the 99.9 % quantile to a few hundredths of a degree and keeps the memory small.
constexpr std::size_t kMaxSamples = 1'000'000;

double Quantile(std::vector<double>& values, double q) {
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

double Elevation(const Eigen::Vector3d& in_lidar) {
  return std::atan2(in_lidar.z(), std::hypot(in_lidar.x(), in_lidar.y()));
}

}  // namespace

std::optional<LidarReach> EstimateLidarReach(const PointCloud& map,
                                             const std::vector<std::optional<Eigen::Isometry3d>>& lidar_poses_by_index) {
  if (!map.has_source()) return std::nullopt;
  std::vector<Eigen::Isometry3d> lidar_from_map(lidar_poses_by_index.size());
  for (std::size_t s = 0; s < lidar_poses_by_index.size(); ++s) {
    if (lidar_poses_by_index[s]) lidar_from_map[s] = lidar_poses_by_index[s]->inverse();
  }
  std::vector<double> near_elevations, far_elevations, ranges;
  const std::size_t stride = std::max<std::size_t>(1, (map.size() + kMaxSamples - 1) / kMaxSamples);
  for (std::size_t i = 0; i < map.size(); i += stride) {
    const std::uint32_t s = map.source[i];
    if (s >= lidar_poses_by_index.size() || !lidar_poses_by_index[s]) continue;
    const Eigen::Vector3d p = lidar_from_map[s] * map.points[i].cast<double>();
    const double range = p.norm();
    (range >= kFarRange ? far_elevations : near_elevations).push_back(Elevation(p));
    ranges.push_back(range);
  }
  if (ranges.empty()) return std::nullopt;
  std::vector<double>* elevations = &far_elevations;
  if (far_elevations.size() < kMinFarPoints) {
    near_elevations.insert(near_elevations.end(), far_elevations.begin(), far_elevations.end());
    elevations = &near_elevations;
  }
  LidarReach reach;
  reach.up_rad = Quantile(*elevations, 1.0 - kTailShare);
  reach.range_m = Quantile(ranges, 1.0 - kTailShare);
  return reach;
}

bool LandmarkTopSeen(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Isometry3d>& lidar_poses,
                     const LidarReach& reach, const TopSeenMargin& margin) {
  const auto top = std::max_element(points.begin(), points.end(),
                                    [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return a.z() < b.z(); });
  const Eigen::Vector3d p_top = top->cast<double>();
  const double up = reach.up_rad - margin.elevation_deg * M_PI / 180.0;
  const double range = reach.range_m - margin.range_m;
  return std::any_of(lidar_poses.begin(), lidar_poses.end(), [&](const Eigen::Isometry3d& map_from_lidar) {
    const Eigen::Vector3d p = map_from_lidar.inverse() * p_top;
    return p.norm() <= range && Elevation(p) <= up;
  });
}

std::optional<LidarReach> MarkTopsSeen(LandmarkScene& scene, const PointCloud& map, const Drive& drive,
                                       const TopSeenMargin& margin) {
  scene.top_seen.assign(scene.clouds.size(), -1);
  const std::optional<LidarReach> reach = EstimateLidarReach(map, ScanPosesByIndex(drive, map));
  const std::vector<Eigen::Isometry3d> poses = ScanPoses(drive, map);
  if (!reach || poses.empty()) return std::nullopt;
  for (std::size_t k = 0; k < scene.clouds.size(); ++k) {
    if (scene.clouds[k].points.empty()) continue;
    scene.top_seen[k] = LandmarkTopSeen(scene.clouds[k].points, poses, *reach, margin) ? 1 : 0;
    LogDebug("landmark {}: top z {:.2f} (base {:.2f}), top seen {}", scene.landmarks[k].id,
             scene.clouds[k].hi.z(), scene.landmarks[k].base.z(), scene.top_seen[k]);
  }
  LogInfo("LiDAR reach from the map: up to {:+.2f} deg, {:.1f} m; the tops of {} of {} landmarks seen",
          reach->up_rad * 180.0 / M_PI, reach->range_m,
          std::count(scene.top_seen.begin(), scene.top_seen.end(), std::int8_t{1}), scene.top_seen.size());
  return reach;
}

}  // namespace landmarker
