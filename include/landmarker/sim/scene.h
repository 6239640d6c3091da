#pragma once
// The simulated world: every shape with its surface (colour, LiDAR reflectance, SemanticKITTI
// class, owning landmark), the landmarks (poles and trees) with their parts, the street and the
// light, plus the BVH used for ray casting. Coordinates are the scene's world frame: ENU at the
// scene origin (SceneOptions::origin). GenerateScene draws a layout from the scene options and a
// seed; the same inputs give the same scene on every run.

#include "landmarker/geo/geodetic.h"
#include "landmarker/sim/bvh.h"
#include "landmarker/sim/geometry.h"
#include "landmarker/sim/scene_options.h"
#include "landmarker/sim/street.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace landmarker::sim {

/// SemanticKITTI class ids used in the per-point labels (low 16 bits).
namespace semantic {
inline constexpr std::uint16_t kCar = 10;
inline constexpr std::uint16_t kPerson = 30;
inline constexpr std::uint16_t kRoad = 40;
inline constexpr std::uint16_t kSidewalk = 48;
inline constexpr std::uint16_t kBuilding = 50;
inline constexpr std::uint16_t kFence = 51;
inline constexpr std::uint16_t kVegetation = 70;
inline constexpr std::uint16_t kTrunk = 71;
inline constexpr std::uint16_t kTerrain = 72;
inline constexpr std::uint16_t kPole = 80;
inline constexpr std::uint16_t kTrafficSign = 81;
inline constexpr std::uint16_t kOther = 99;  ///< also spurious LiDAR outliers
}  // namespace semantic

/// Procedural detail a surface gets in the camera (and partly in LiDAR reflectance).
enum class Pattern : std::uint8_t { kPlain, kAsphalt, kPaving, kGrass, kFacade, kLeaves, kBark, kLamp };

struct Surface {
  Eigen::Vector3f albedo = Eigen::Vector3f::Constant(0.5f);  ///< linear RGB in [0, 1]
  float reflectance = 0.3f;           ///< LiDAR reflectance at normal incidence, [0, 1]
  std::uint16_t semantic = semantic::kOther;
  int landmark = 0;                   ///< landmark id owning the surface (0 = none)
  Pattern pattern = Pattern::kPlain;
};

/// One shape of a landmark and what it is ("shaft", "arm", "lamp", "plate", "signal_head",
/// "light", "cross_arm", "trunk", "branch", "crown").
struct LandmarkPart {
  int shape = 0;  ///< index into SimScene::shapes
  std::string role;
};

struct SimLandmark {
  int id = 0;                 ///< >= 1, ordered along the street
  std::string class_name;     ///< "pole" or "tree"
  std::string subtype;        ///< lamp_post, sign_post, traffic_light, utility_pole; broadleaf, columnar
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  ///< world: the main axis at ground level [m]
  double height = 0.0;        ///< top of the highest part above the base [m]
  double diameter = 0.0;      ///< shaft / trunk diameter [m]
  double s = 0.0;             ///< position along the street [m]
  std::vector<LandmarkPart> parts;
};

class SimScene {
 public:
  SimScene() = default;
  SimScene(SimScene&&) = default;
  SimScene& operator=(SimScene&&) = default;
  SimScene(const SimScene&) = delete;  // the BVH points into `shapes`
  SimScene& operator=(const SimScene&) = delete;

  SceneOptions options;
  std::uint64_t seed = 0;
  GeoPoint origin;                 ///< geodetic origin of the world frame
  StreetGeometry street;
  std::vector<Shape> shapes;
  std::vector<Surface> surfaces;
  std::vector<SimLandmark> landmarks;
  Eigen::Vector3d sun = Eigen::Vector3d::UnitZ();  ///< unit vector towards the sun
  double ambient = 0.4;

  /// Builds the BVH; call once after the last shape was added.
  void BuildIndex();
  const Bvh& bvh() const { return bvh_; }
  /// Closest hit of a world-frame ray.
  RayHit Cast(const Ray& ray, double t_min, double t_max) const { return bvh_.Cast(ray, t_min, t_max); }
  /// Closest hit among landmark shapes only: what the ray would meet with every non-landmark
  /// occluder removed (for amodal masks); the shape index refers to `shapes`.
  RayHit CastLandmarks(const Ray& ray, double t_min, double t_max) const;
  const Surface& SurfaceOf(int shape) const {
    return surfaces[static_cast<std::size_t>(shapes[static_cast<std::size_t>(shape)].surface)];
  }
  /// The landmark with this id, or nullptr.
  const SimLandmark* FindLandmark(int id) const;
  /// Signed distance from a world point to the union of the landmark's parts (exact outside,
  /// a lower bound of the depth inside) [m]; throws std::out_of_range for an unknown id.
  double LandmarkSignedDistance(int id, const Eigen::Vector3d& world_point) const;

 private:
  Bvh bvh_;
  std::vector<Shape> landmark_shapes_;     ///< copies of the landmark parts
  std::vector<int> landmark_shape_index_;  ///< their indices in `shapes`
  Bvh landmark_bvh_;
};

/// Draws a street scene from `options` with `seed` (deterministic).
SimScene GenerateScene(const SceneOptions& options, std::uint64_t seed);

}  // namespace landmarker::sim
