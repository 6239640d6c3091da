#pragma once
// What detection needs to know about a cluster's shape and where it stands: centroid, base on
// the local ground, height above it, extents, a robust cross-section diameter and the principal
// axis, and how crowded its surroundings are. The local ground and the surroundings come from the
// map around the cluster (the DoN step removes the ground and walls from the clusters themselves).

#include "landmarker/config/fields.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace landmarker {

struct ClusterGeometryOptions {
  static constexpr const char* kSectionDoc =
      "per-cluster geometry: the local ground is a low percentile of the map's z in a ring\n"
      "around the cluster's base (the DoN step removed the ground under it). Lower the\n"
      "percentiles on maps with much clutter near the ground, raise them with noise below it.";
  /// Cell edge of the ground grid [m].
  double ground_cell = 0.5;
  /// Per cell, the ground is this percentile of its points' z [%] (low, to skip what stands on it).
  double cell_percentile = 10.0;
  /// The ring of cells that gives a cluster's ground starts this far outside its base [m].
  double ring_margin = 0.3;
  /// Width of that ring [m]; doubled (twice) when the ring holds no map points.
  double ring_width = 2.0;
  /// The cluster's ground is this percentile of the ring cells' values [%].
  double ring_percentile = 30.0;
  /// Height of the horizontal slices used for the base and the diameter [m].
  double slice_height = 0.25;
  /// An object this far around a floating cluster (outside its radius) that rises to where the
  /// cluster starts may hide its foot (foot_occluded) [m].
  double occluder_radius = 8.0;

  void Visit(FieldVisitor& v) {
    v.Field("ground_cell", ground_cell, "cell edge of the local ground grid [m]",
            Bounds{0.05, 20.0});
    v.Field("cell_percentile", cell_percentile,
            "ground of a cell = this percentile of its points' z [%]", Bounds{0.0, 100.0});
    v.Field("ring_margin", ring_margin,
            "the ground ring starts this far outside the cluster's base [m]", Bounds{0.0, 20.0});
    v.Field("ring_width", ring_width, "width of the ground ring [m] (widened when empty)",
            Bounds{0.1, 50.0});
    v.Field("ring_percentile", ring_percentile,
            "ground of a cluster = this percentile of the ring cells' ground [%]",
            Bounds{0.0, 100.0});
    v.Field("slice_height", slice_height,
            "slice height for the base point and the cross-section diameter [m]",
            Bounds{0.01, 10.0});
    v.Field("occluder_radius", occluder_radius,
            "an object within this distance rising to where a floating cluster starts may hide "
            "its foot [m]", Bounds{0.5, 50.0});
  }
};

struct ClusterGeometry {
  int num_points = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< mean of the points [m]
  /// Lowest ground contact: xy of the lowest slice's centroid, z of the local ground [m].
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  double z_min = 0.0, z_max = 0.0;  ///< [m]
  double ground_z = 0.0;            ///< local ground under the cluster [m]
  bool ground_found = false;        ///< false: no map points around; ground_z = z_min
  double height = 0.0;              ///< z_max - ground_z [m]
  double base_gap = 0.0;            ///< z_min - ground_z: how far the cluster floats [m]
  double extent_x = 0.0, extent_y = 0.0, extent_z = 0.0;  ///< axis-aligned bounding box [m]
  /// Horizontal extent along the cluster's main horizontal direction (rotation invariant) [m].
  double xy_extent = 0.0;
  /// Median over slices of the horizontal width (cross-section of a pole or trunk) [m].
  double diameter = 0.0;
  Eigen::Vector3d principal_axis = Eigen::Vector3d::UnitZ();  ///< unit, z >= 0
  double tilt_deg = 0.0;            ///< angle of the principal axis to vertical [deg]
  /// Covariance eigenvalues l1 >= l2 >= l3 [m^2].
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  /// Map points standing around the cluster (horizontally 0.2-0.7 m outside its radius, higher
  /// than 0.5 m above the ground) per cluster point at those heights: about 0 for a free-standing
  /// pole, large for the corner of a building or a post in a hedge. NaN for clusters wider
  /// than 2 m.
  double clutter = 0.0;
  /// Something stands near the cluster (within occluder_radius, at the heights just below its lowest
  /// point) that could hide its foot from the sensor: a parked car in front of a pole. Only
  /// looked at when base_gap > 0.5 m; false otherwise.
  bool foot_occluded = false;
  /// |z| of the principal axis: 1 = vertical.
  double verticality() const { return principal_axis.z(); }
};

/// What the map says about a cluster's surroundings, built once per map (O(n log n)): a 2-D grid
/// of low z values for the local ground, and the map points sorted by grid cell for counting
/// what stands around a cluster (the DoN step removed walls and ground from the clusters).
class MapContext {
 public:
  MapContext() = default;
  /// `subset` empty = all points.
  MapContext(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint32_t>& subset,
             const ClusterGeometryOptions& options);
  /// Ground z under a disc of `radius` at `xy`: the ring percentile of the cell values in the
  /// ring around it; false when no cell in the (widened) ring has points.
  bool GroundAt(const Eigen::Vector2d& xy, double radius, double& z) const;
  /// Map points whose horizontal distance to `xy` is in [r0, r1] and whose z is in [z0, z1].
  std::size_t CountInRing(const Eigen::Vector2d& xy, double r0, double r1, double z0,
                          double z1) const;

 private:
  ClusterGeometryOptions options_;
  std::vector<std::uint64_t> keys_;     ///< occupied cells, sorted (sparse: long drives stay small)
  std::vector<float> cell_z_;           ///< ground z per occupied cell
  std::vector<std::uint32_t> begin_;    ///< cell c holds points_[begin_[c], begin_[c + 1])
  std::vector<Eigen::Vector3f> points_; ///< the map points in cell order
};

/// Geometry of the points `indices` of `points`.
ClusterGeometry ComputeClusterGeometry(const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<std::uint32_t>& indices,
                                       const MapContext& context,
                                       const ClusterGeometryOptions& options = {});

/// The base-gap half of "standing on the ground": the cluster starts at most `max_gap` above
/// the local ground, or at most `max_hidden_gap` when its foot may be hidden (foot_occluded).
bool StandsOnGround(const ClusterGeometry& geometry, double max_gap, double max_hidden_gap);

}  // namespace landmarker
