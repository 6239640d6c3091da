#include "landmarker/mapping/map_builder.h"

#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/dataset/timestamps.h"
#include "landmarker/mapping/deskew.h"
#include "landmarker/mapping/scan_filter.h"
#include "landmarker/mapping/voxel_grid.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>

namespace landmarker {
namespace {

// Points go into the map relative to an origin near the drive, so float32 keeps millimetres even
// when the map frame has large coordinates (a rig's UTM poses): the first scan's position,
// rounded to 100 m, once it is more than 1 km from zero.
Eigen::Vector3d MapOrigin(const Drive& drive) {
  for (const auto& frame : drive.scans) {
    const auto pose = MapFromLidarAt(drive, frame.stamp_ns);
    if (!pose) continue;
    const Eigen::Vector3d t = pose->translation();
    if (t.cwiseAbs().maxCoeff() < 1000.0) return Eigen::Vector3d::Zero();
    return (t / 100.0).array().round().matrix() * 100.0;
  }
  return Eigen::Vector3d::Zero();
}

void Append(PointCloud& to, const PointCloud& from, std::uint32_t source) {
  to.Reserve(to.size() + from.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    to.points.push_back(from.points[i]);
    to.source.push_back(source);
  }
}

}  // namespace

bool ShouldDeskew(const Drive& drive, const MappingOptions& options) {
  const bool timed = drive.lidar.point_time != PointTimeSource::kNone;
  if (options.deskew == "off") return false;
  if (options.deskew == "on" && !timed) {
    throw ConfigError(fmt::format(
        "mapping.deskew=on but {} has no per-point times (dataset.point_time)", drive.name));
  }
  return timed;
}

MapBuildResult BuildMap(const Drive& drive, const MappingOptions& options_in) {
  MappingOptions options = options_in;
  if (const auto problems = options.Check(); !problems.empty()) {
    throw ConfigError(fmt::format("mapping.{}", fmt::join(problems, "; mapping.")));
  }
  if (drive.scans.empty()) {
    throw InputError(drive.source.string(), "no usable scans (see the skipped frames above)");
  }
  const auto start = std::chrono::steady_clock::now();
  MapBuildResult result;
  result.deskewed = ShouldDeskew(drive, options);
  const std::vector<double>& ego_box =
      drive.lidar.ego_box.size() == 6 ? drive.lidar.ego_box : options.ego_box;
  const Eigen::Vector3d origin = MapOrigin(drive);
  const bool measure =
      options.consistency.max_scans > 0 &&
      drive.scans.size() <= static_cast<std::size_t>(options.consistency.max_scans) &&
      drive.scans.size() >= 2;
  const bool voxelize = options.voxel_size > 0.0;
  std::optional<VoxelAccumulator> grid;
  if (voxelize) grid.emplace(options.voxel_size);
  PointCloud accumulated;  // every kept point, when not voxelizing or when measuring consistency
  accumulated.origin = origin;
  PointCloud raw_map;  // voxel_size 0: the map itself
  raw_map.origin = origin;
  bool any_intensity = false;
  const PoseAtTime pose_at = [&](std::int64_t t) { return MapFromLidarAt(drive, t); };

  Progress progress("build-map", drive.scans.size());
  for (const ScanFrame& frame : drive.scans) {
    ThrowIfCancelled();
    PointCloud scan = LoadScan(drive, frame);
    const std::size_t read = scan.size();
    scan = CropScan(scan, ego_box, options.max_range);
    scan.label.clear();  // labels are per-scan data, not map data
    auto moved = TransformSweep(scan, frame.stamp_ns, pose_at, origin, result.deskewed);
    PointCloud& cloud = moved.cloud;
    cloud.time.clear();
    cloud.ring.clear();
    cloud.extra.clear();
    cloud.source.assign(cloud.size(), static_cast<std::uint32_t>(frame.index));
    if (moved.dropped > 0)
      LogWarn("scan {}: {} points had no pose and were dropped", frame.index, moved.dropped);
    if (cloud.empty()) {
      result.skipped.push_back({drive.lidar.name, frame.index, "no points left after cropping"});
      progress.Add();
      continue;
    }
    any_intensity = any_intensity || cloud.has_intensity();
    if (voxelize) {
      grid->Add(cloud);
    } else {
      if (raw_map.empty() && cloud.has_intensity()) raw_map.intensity.reserve(cloud.size());
      for (std::size_t i = 0; i < cloud.size(); ++i) raw_map.PushFrom(cloud, i);
    }
    if (measure) Append(accumulated, cloud, static_cast<std::uint32_t>(frame.index));
    result.points_accumulated += cloud.size();
    result.scans.push_back({frame.index, frame.stamp_ns, read, cloud.size()});
    LogDebug("scan {}: {} points read, {} kept", frame.index, read, cloud.size());
    progress.Add();
  }
  progress.Finish();
  if (result.scans.empty())
    throw InputError(drive.source.string(), "no scan has points left after cropping");

  result.map = voxelize ? grid->Centroids(origin) : std::move(raw_map);
  if (!any_intensity) result.map.intensity.clear();
  if (measure) {
    result.consistency = MeasureCrossScanConsistency(accumulated, options.consistency);
    LogInfo(
        "cross-scan consistency: median nearest-neighbour distance {:.4f} m over {} of {} "
        "non-ground "
        "query points ({} scans); median point-to-plane {:.4f} m ({} planar)",
        result.consistency->median, result.consistency->matched, result.consistency->queries,
        result.consistency->scans, result.consistency->plane_median,
        result.consistency->plane_matched);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string MapJson(const Drive& drive, const MapBuildResult& result, const MappingOptions& options,
                    const std::string& map_file) {
  nlohmann::ordered_json j;
  j["map"] = map_file;
  j["drive"] = {{"name", drive.name}, {"kind", drive.kind}, {"source", drive.source.string()}};
  j["frame"] = drive.map_frame;
  j["frame_description"] = drive.map_frame_description;
  if (drive.origin) {
    j["origin"] = {{"latitude", drive.origin->latitude},
                   {"longitude", drive.origin->longitude},
                   {"altitude", drive.origin->altitude}};
  } else {
    j["origin"] = nullptr;
  }
  j["map_offset"] = {result.map.origin.x(), result.map.origin.y(), result.map.origin.z()};
  j["point_count"] = result.map.size();
  j["points_accumulated"] = result.points_accumulated;
  j["voxel_size"] = options.voxel_size;
  j["voxel_point"] = "centroid";
  j["deskew"] = result.deskewed;
  j["max_range"] = options.max_range;
  j["ego_box"] = drive.lidar.ego_box.size() == 6 ? drive.lidar.ego_box : options.ego_box;
  nlohmann::ordered_json scans = nlohmann::ordered_json::array();
  for (const auto& s : result.scans) {
    scans.push_back({{"index", s.index},
                     {"stamp_ns", s.stamp_ns},
                     {"stamp", FormatTimestamp(s.stamp_ns)},
                     {"points_read", s.points_read},
                     {"points_kept", s.points_kept}});
  }
  j["scans_used"] = scans.size();
  j["scans"] = scans;
  std::vector<SkippedFrame> skipped = drive.skipped;
  skipped.insert(skipped.end(), result.skipped.begin(), result.skipped.end());
  j["skipped_count"] = skipped.size();
  j["skipped"] = SummarizeSkipped(skipped);
  if (result.consistency) {
    const auto& c = *result.consistency;
    j["consistency"] = {{"median_nn_m", c.median},
                        {"mean_nn_m", c.mean},
                        {"p90_nn_m", c.p90},
                        {"median_point_to_plane_m", c.plane_median},
                        {"planar_queries", c.plane_matched},
                        {"queries", c.queries},
                        {"matched", c.matched},
                        {"non_ground_points", c.non_ground},
                        {"scans", c.scans},
                        {"max_distance_m", options.consistency.max_distance}};
  } else {
    j["consistency"] = nullptr;
  }
  j["seconds"] = result.seconds;
  return j.dump(2) + "\n";
}

}  // namespace landmarker
