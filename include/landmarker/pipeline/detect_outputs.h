#pragma once
// The files `detect` writes into its output folder:
//   landmarks.json     the landmarks (schema of io/landmarks_json.h), with origin when known
//   landmarks.geojson  WGS84 points with id/class/score/height/diameter (georeferenced maps)
//   candidates.json    every candidate with its decision, none included, id = cluster id (the
//                      same schema: `label` draws it, so a person sees what to correct)
//   clusters.pcd       every cluster's points: x y z + float fields cluster (id) and class
//                      (index into the landmark classes, -1 for none / filtered)
//   clusters.csv       one row per cluster, columns kClusterCsvColumns (first two fixed:
//                      cluster_id,class, so a person can correct the class and train on it),
//                      then vote_<class> per model class (forest; empty for filtered clusters)

#include "landmarker/core/point_cloud.h"
#include "landmarker/geo/geodetic.h"
#include "landmarker/pipeline/detect.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace landmarker {

/// clusters.csv header, in order. class = landmark class or none; status = classified /
/// filtered (failed the forest filter) / rejected (failed the rules) / rule_pole (the forest
/// did not say pole but the pole rules did, detect.rule_poles) / stem_piece (classified, but it
/// stands in the stem of a larger landmark: no landmark of its own, detect.drop_stem_pieces);
/// extents in metres;
/// verticality = |z| of the principal axis; linearity = (l1 - l2) / l1; clutter = map points
/// standing right around the cluster per cluster point (empty for clusters wider than 2 m).
inline const std::vector<std::string> kClusterCsvColumns = {
    "cluster_id", "class",      "score",      "num_points", "centroid_x", "centroid_y",
    "centroid_z", "height",     "diameter",   "extent_x",   "extent_y",   "extent_z",
    "xy_extent",  "verticality", "tilt_deg",  "linearity",  "base_x",     "base_y",
    "base_z",     "base_gap",   "ground_found", "foot_occluded", "clutter", "status"};

/// The clusters.csv text of a detection.
std::string ClusterCsv(const DetectionResult& result);
/// The GeoJSON FeatureCollection of the landmarks (WGS84 lon/lat/alt).
std::string LandmarksGeoJson(const LandmarkSet& landmarks, const GeoPoint& origin);
/// Every cluster's points with `cluster` and `class` channels (origin = the map's).
PointCloud ClusterCloud(const PointCloud& map, const DetectionResult& result);

/// Writes all outputs (atomically each) into `folder`; landmarks.geojson only with an origin.
void WriteDetectionOutputs(const std::filesystem::path& folder, const PointCloud& map,
                           const DetectionResult& result, const std::optional<GeoPoint>& origin);

/// The geodetic origin of a map from the `map.json` beside it (written by build-map), if any.
/// Throws InputError when map.json exists but is malformed.
std::optional<GeoPoint> ReadMapOrigin(const std::filesystem::path& map_path);

}  // namespace landmarker
