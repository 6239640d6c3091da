#include "landmarker/pipeline/detect_outputs.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace landmarker {

std::string ClusterCsv(const DetectionResult& result) {
  // The forest's vote fraction per model class, after the fixed columns: how sure it was of
  // each class (empty for clusters it did not see).
  std::string text = fmt::format("{}", fmt::join(kClusterCsvColumns, ","));
  for (const std::string& name : result.model_classes) text += ",vote_" + name;
  text += "\n";
  for (std::size_t c = 0; c < result.decisions.size(); ++c) {
    const ClusterDecision& d = result.decisions[c];
    const ClusterGeometry& g = result.segmentation.clusters[c].geometry;
    const double linearity = g.eigenvalues[0] > 0 ? (g.eigenvalues[0] - g.eigenvalues[1]) / g.eigenvalues[0] : 0.0;
    const char* status = d.piece_of != 0 ? "stem_piece"
                         : d.by_rules      ? "rule_pole"
                         : d.class_index >= 0 ? "classified"
                         : !d.candidate ? "filtered"
                         : (result.method == "rules" ? "rejected" : "classified");
    text += fmt::format(
        "{},{},{:.3f},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},"
        "{:.2f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{},{}",
        d.cluster_id, d.class_name, d.score, g.num_points, g.centroid.x(), g.centroid.y(),
        g.centroid.z(), g.height, g.diameter, g.extent_x, g.extent_y, g.extent_z, g.xy_extent,
        g.verticality(), g.tilt_deg, linearity, g.base.x(), g.base.y(), g.base.z(), g.base_gap,
        g.ground_found ? 1 : 0, g.foot_occluded ? 1 : 0,
        std::isfinite(g.clutter) ? fmt::format("{:.3f}", g.clutter) : std::string(), status);
    for (std::size_t k = 0; k < result.model_classes.size(); ++k) {
      text += k < d.per_class.size() ? fmt::format(",{:.3f}", d.per_class[k]) : std::string(",");
    }
    text += "\n";
  }
  return text;
}

std::string LandmarksGeoJson(const LandmarkSet& landmarks, const GeoPoint& origin) {
  nlohmann::json features = nlohmann::json::array();
  for (const Landmark& l : landmarks.landmarks) {
    const GeoPoint p = GeodeticFromEnu(origin, l.centroid + landmarks.map_offset);
    features.push_back({{"type", "Feature"},
                        {"geometry",
                         {{"type", "Point"}, {"coordinates", {p.longitude, p.latitude, p.altitude}}}},
                        {"properties",
                         {{"id", l.id},
                          {"class", l.class_name},
                          {"score", l.score},
                          {"height", l.height},
                          {"diameter", l.diameter},
                          {"num_points", l.num_points}}}});
  }
  const nlohmann::json root = {{"type", "FeatureCollection"}, {"features", features}};
  return root.dump(1) + "\n";
}

PointCloud ClusterCloud(const PointCloud& map, const DetectionResult& result) {
  PointCloud cloud;
  cloud.origin = map.origin;
  ExtraChannel cluster{"cluster", {}}, cls{"class", {}};
  std::size_t total = 0;
  for (const auto& c : result.segmentation.clusters) total += c.indices.size();
  cloud.points.reserve(total);
  cluster.values.reserve(total);
  cls.values.reserve(total);
  for (std::size_t c = 0; c < result.segmentation.clusters.size(); ++c) {
    const ClusterDecision& d = result.decisions[c];
    for (std::uint32_t i : result.segmentation.clusters[c].indices) {
      cloud.points.push_back(map.points[i]);
      cluster.values.push_back(static_cast<float>(d.cluster_id));
      cls.values.push_back(static_cast<float>(d.class_index));
    }
  }
  cloud.extra.push_back(std::move(cluster));
  cloud.extra.push_back(std::move(cls));
  return cloud;
}

void WriteDetectionOutputs(const std::filesystem::path& folder, const PointCloud& map,
                           const DetectionResult& result, const std::optional<GeoPoint>& origin) {
  LandmarkSet landmarks = result.landmarks;
  landmarks.origin = origin;
  WriteLandmarksJson(folder / "landmarks.json", landmarks);
  LandmarkSet candidates = result.candidates;
  candidates.origin = origin;
  WriteLandmarksJson(folder / "candidates.json", candidates);
  if (origin) {
    WriteFileAtomic(folder / "landmarks.geojson", LandmarksGeoJson(landmarks, *origin));
  } else {
    std::error_code ignored;
    std::filesystem::remove(folder / "landmarks.geojson", ignored);  // stale from an earlier run
  }
  WriteCloud(folder / "clusters.pcd", ClusterCloud(map, result));
  WriteFileAtomic(folder / "clusters.csv", ClusterCsv(result));
}

std::optional<GeoPoint> ReadMapOrigin(const std::filesystem::path& map_path) {
  std::filesystem::path meta = map_path;
  meta.replace_extension(".json");
  if (!std::filesystem::exists(meta)) meta = map_path.parent_path() / "map.json";
  if (!std::filesystem::exists(meta) || meta == map_path) return std::nullopt;
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(ReadFileToString(meta));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(meta.string(), fmt::format("not valid JSON ({})", e.what()));
  }
  if (!root.is_object() || !root.contains("origin") || root["origin"].is_null()) return std::nullopt;
  const auto& o = root["origin"];
  auto number = [&](const char* key) {
    if (!o.is_object() || !o.contains(key) || !o[key].is_number()) {
      throw InputError(meta.string(), fmt::format("origin.{} must be a number", key));
    }
    const double x = o[key].get<double>();
    if (!std::isfinite(x)) throw InputError(meta.string(), fmt::format("origin.{} is not finite", key));
    return x;
  };
  GeoPoint p;
  p.latitude = number("latitude");
  p.longitude = number("longitude");
  p.altitude = o.contains("altitude") ? number("altitude") : 0.0;
  if (std::abs(p.latitude) > 90.0 || std::abs(p.longitude) > 180.0) {
    throw InputError(meta.string(), "origin latitude/longitude out of range");
  }
  return p;
}

}  // namespace landmarker
