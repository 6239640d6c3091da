#pragma once
// Exact 3D ground truth of a simulated drive in its map frame (ENU at the first OXTS fix, the
// frame build-map uses for KITTI raw): the primitives of every landmark as written to
// ground_truth/objects.json, reading them back, and exact point-to-surface distances, so tests of
// other modules can measure map and detection errors against the true geometry.

#include "landmarker/geo/geodetic.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/sim/geometry.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace landmarker::sim {

class SimScene;

struct GroundTruthPart {
  std::string role;  ///< "shaft", "arm", "lamp", "plate", "signal_head", "light", "cross_arm",
                     ///< "trunk", "branch", "crown"
  Shape shape;       ///< in the map frame
};

struct GroundTruthLandmark {
  int id = 0;
  std::string class_name;  ///< "pole" or "tree"
  std::string subtype;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  ///< map frame [m]
  double height = 0.0;
  double diameter = 0.0;
  std::vector<GroundTruthPart> parts;
};

struct LandmarkGeometry {
  GeoPoint origin;        ///< geodetic origin of the map frame (the first OXTS fix)
  GeoPoint scene_origin;  ///< geodetic origin of the simulator's world frame
  Eigen::Isometry3d map_from_world = Eigen::Isometry3d::Identity();
  std::vector<GroundTruthLandmark> landmarks;

  /// The landmark with this id, or nullptr.
  const GroundTruthLandmark* Find(int id) const;
};

/// The rigid transform between two ENU tangent frames (exact: both are rigid in ECEF), computed
/// through EnuFromGeodetic(map_origin, GeodeticFromEnu(world_origin, p)).
Eigen::Isometry3d MapFromWorld(const GeoPoint& world_origin, const GeoPoint& map_origin);
/// A shape moved by a rigid transform.
Shape TransformShape(const Shape& shape, const Eigen::Isometry3d& target_from_source);

/// The scene's landmarks expressed in the map frame at `map_origin`.
LandmarkGeometry LandmarkGeometryInMap(const SimScene& scene, const GeoPoint& map_origin);

/// objects.json text / file.
std::string LandmarkGeometryToJson(const LandmarkGeometry& geometry);
/// Throws InputError naming the file for a malformed file.
LandmarkGeometry ReadLandmarkGeometry(const std::filesystem::path& objects_json);

/// Signed distance from a map point to the union of the landmark's parts: exact outside, a lower
/// bound of the depth inside [m]. Throws std::out_of_range for an unknown id.
double SignedDistanceToLandmark(const LandmarkGeometry& geometry, int landmark_id,
                                const Eigen::Vector3d& p_map);
/// |SignedDistanceToLandmark| [m].
double DistanceToLandmarkSurface(const LandmarkGeometry& geometry, int landmark_id,
                                 const Eigen::Vector3d& p_map);
/// The same from the in-memory scene, for points in the map frame at `map_origin`.
double DistanceToLandmarkSurface(const SimScene& scene, const GeoPoint& map_origin, int landmark_id,
                                 const Eigen::Vector3d& p_map);

/// Everything a written drive's ground_truth/ folder holds in 3D.
struct DriveGroundTruth {
  LandmarkSet observed;   ///< landmarks.json: landmarks with at least one LiDAR return
  LandmarkSet all;        ///< landmarks_all.json: every landmark of the scene
  LandmarkGeometry geometry;  ///< objects.json
};
/// Reads `output_dir`/ground_truth/{landmarks.json, landmarks_all.json, objects.json}.
DriveGroundTruth ReadDriveGroundTruth(const std::filesystem::path& output_dir);

}  // namespace landmarker::sim
