#pragma once
// Internal: the state shared by the scene generation steps (ground, buildings, clutter,
// landmarks): the scene being filled, seeded random streams, ground height queries and a
// footprint register that keeps objects from overlapping unless asked to.

#include "landmarker/sim/scene.h"

#include <Eigen/Geometry>

#include <memory>
#include <random>
#include <string>
#include <vector>

namespace landmarker::sim {

/// SplitMix64: decorrelates seeds (and is the per-ray noise hash).
std::uint64_t Mix64(std::uint64_t x);

/// A portable random stream (the distributions are ours, not the standard library's, so the
/// output does not depend on the library implementation).
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(Mix64(seed)) {}
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  int Int(int lo, int hi) {  ///< inclusive
    return lo + static_cast<int>(Uniform() * (hi - lo + 1) * 0.999999999);
  }
  bool Chance(double p) { return Uniform() < p; }
  double Normal() {
    const double u1 = 1.0 - Uniform(), u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 engine_;
};

/// Vertical extent of a placed object's footprint, for the near-wall queries.
struct Wall {
  int side = 1;         ///< +1 left, -1 right
  double s0 = 0, s1 = 0;
  double front = 0;     ///< |d| of the face towards the street [m]
};

class SceneBuilder {
 public:
  SceneBuilder(SimScene& scene, std::uint64_t seed);

  SimScene& scene;
  const StreetGeometry& street() const { return scene.street; }

  /// An independent random stream per generation step.
  RandomStream Stream(std::uint64_t step) const { return RandomStream(seed_ ^ Mix64(step)); }

  int AddSurface(const Surface& surface);
  int AddShape(const Shape& shape);
  /// Surface helper.
  int NewSurface(const Eigen::Vector3f& albedo, float reflectance, std::uint16_t semantic_class,
                 Pattern pattern = Pattern::kPlain, int landmark = 0);

  /// Builds the ground BVH (call after the ground mesh is complete).
  void FinishGround();
  /// Height of the ground mesh under world (x, y) (exact: a vertical ray against the mesh).
  double GroundZ(const Eigen::Vector2d& xy) const;
  /// World rotation whose x axis follows the street at s, y to the left, z up.
  Eigen::Matrix3d StreetFrame(double s) const;
  /// World xy of street coordinates (s, d).
  Eigen::Vector2d Xy(double s, double d) const { return street().Centre(s) + d * street().Left(s); }

  /// Footprints: true if a disc of `radius` at xy keeps `margin` from every registered one.
  bool Free(const Eigen::Vector2d& xy, double radius, double margin) const;
  void Occupy(const Eigen::Vector2d& xy, double radius);

  std::vector<Wall> walls;  ///< building fronts and fences, for near-wall placement
  /// |d| of the nearest wall face on `side` at s (infinity when there is none).
  double WallAt(int side, double s) const;

  /// Landmarks: starts one (id assigned later, ordered along the street) and adds parts to it.
  SimLandmark& NewLandmark(const std::string& class_name, const std::string& subtype, double s);
  /// Adds a shape to the landmark being built; `semantic_class` goes into its surface.
  int AddPart(SimLandmark& landmark, const Shape& shape, const std::string& role,
              const Eigen::Vector3f& albedo, float reflectance, std::uint16_t semantic_class,
              Pattern pattern = Pattern::kPlain);

  /// Trees already placed (world xy of the trunk, crown reach), for near-tree poles.
  struct TreeSpot {
    Eigen::Vector2d xy;
    double trunk_radius;
    double crown_radius;
    double crown_base;  ///< above ground [m]
    double s;
    int side;
  };
  std::vector<TreeSpot> tree_spots;

 private:
  std::uint64_t seed_;
  std::vector<Shape> ground_shapes_;
  std::unique_ptr<Bvh> ground_bvh_;
  struct Footprint {
    Eigen::Vector2d xy;
    double radius;
  };
  std::vector<Footprint> footprints_;
};

// The generation steps, in the order GenerateScene runs them.
void AddGround(SceneBuilder& builder);
void AddBuildingsAndFences(SceneBuilder& builder);
void AddTrees(SceneBuilder& builder);
void AddPoles(SceneBuilder& builder);
void AddCars(SceneBuilder& builder);
void AddBushes(SceneBuilder& builder);
void AddFootWeeds(SceneBuilder& builder);
void AddPoleClutter(SceneBuilder& builder);
void AddPedestrians(SceneBuilder& builder);

}  // namespace landmarker::sim
