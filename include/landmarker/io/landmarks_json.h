#pragma once
// landmarks.json, the hand-over between detection, labelling and evaluation (schema in the
// README): a frame name, an optional geodetic origin, the map's local origin shift, and one
// record per landmark. The same file format is the ground truth for `eval`, where only `class`
// and `centroid` are required.

#include "landmarker/geo/geodetic.h"

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace landmarker {

/// Ground-truth class for "don't care": an object a person could not check (outside the camera
/// they labelled with, or unsure). `eval` counts detections on it as neither right nor wrong,
/// and `train` leaves the candidate it matches out.
inline constexpr const char* kIgnoreClass = "ignore";

struct Landmark {
  int id = 0;                    ///< >= 1, unique in the file, stable across frames
  std::string class_name;        ///< "pole", "tree", ... (from the model's class list)
  std::string subtype;           ///< optional detail, e.g. "lamp_post" (ground truth)
  double score = 1.0;            ///< classifier vote fraction in [0, 1]
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< map frame, local coordinates [m]
  Eigen::Vector3d base = Eigen::Vector3d::Zero();      ///< lowest ground contact [m]
  double height = 0.0;           ///< above the local ground [m]
  double diameter = 0.0;         ///< horizontal extent (trunk/pole diameter estimate) [m]
  int num_points = 0;            ///< cluster size (0 if unknown)
  /// Optional cluster id in the clusters.pcd written with this file (-1 if none).
  int cluster_id = -1;
};

struct LandmarkSet {
  std::string frame = "map";
  std::optional<GeoPoint> origin;           ///< geodetic origin of the map frame, when georeferenced
  Eigen::Vector3d map_offset = Eigen::Vector3d::Zero();  ///< local = map - map_offset [m]
  std::vector<Landmark> landmarks;
};

/// Throws InputError naming the file and the problem (missing key, wrong type, duplicate id).
LandmarkSet ReadLandmarksJson(const std::filesystem::path& path);
/// Writes atomically.
void WriteLandmarksJson(const std::filesystem::path& path, const LandmarkSet& set);
/// Parses/serialises the JSON text (for tests and in-memory use); `source` names it in errors.
LandmarkSet ParseLandmarksJson(const std::string& text, const std::string& source);
std::string LandmarksToJson(const LandmarkSet& set);

}  // namespace landmarker
