#pragma once
// Stitching of vertically fragmented clusters (a pole cut by an occluding car, a trunk whose
// middle the DoN threshold removed): two near-vertical clusters stacked in xy with a small gap in
// z become one; with `any_shape_above`, the upper one may also be a sign board or a crown.
// Candidate pairs come from a 2-D grid (no all-pairs test); merging is transitive.

#include "landmarker/config/fields.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace landmarker {

struct StitchingOptions {
  static constexpr const char* kSectionDoc =
      "stitching of vertically fragmented clusters (a pole cut by an occluding car): two\n"
      "near-vertical fragments whose facing ends are within max_xy_distance in xy and\n"
      "max_gap in z are joined; with any_shape_above the upper one may be wider (a sign\n"
      "board or a crown over its shaft). Raise max_gap for maps with long occlusions.";
  bool enabled = true;
  /// Horizontal distance between the facing ends' centroids [m].
  double max_xy_distance = 0.4;
  /// Vertical gap between the lower fragment's top and the upper one's bottom [m]; overlaps up
  /// to 0.5 m count as gap 0.
  double max_gap = 1.5;
  /// The lower fragment's principal axis (and the upper one's, without any_shape_above)
  /// within this of vertical [deg]; fragments shorter than 0.5 m or narrower than
  /// max_xy_distance count as vertical.
  double max_tilt_deg = 20.0;
  /// Clustering keeps fragments of at least this size for stitching; the clustering min_points
  /// applies after stitching [points].
  int min_fragment_points = 10;
  /// The upper fragment may have any shape when the lower one is near-vertical: a post's
  /// shaft under its sign board, a trunk under its crown (the board's or crown's lowest
  /// points must still lie within max_xy_distance of the shaft's top).
  bool any_shape_above = true;

  void Visit(FieldVisitor& v) {
    v.Field("enabled", enabled, "join vertically fragmented clusters");
    v.Field("max_xy_distance", max_xy_distance,
            "largest horizontal offset between the facing ends of two fragments [m]",
            Bounds{0.0, 10.0});
    v.Field("max_gap", max_gap, "largest vertical gap between fragments (overlaps up to 0.5 m accepted) [m]",
            Bounds{0.0, 20.0});
    v.Field("max_tilt_deg", max_tilt_deg, "fragments must be within this of vertical [deg]",
            Bounds{0.0, 90.0});
    v.Field("min_fragment_points", min_fragment_points,
            "smallest fragment considered for stitching [points]", Bounds{1, 1e9});
    v.Field("any_shape_above", any_shape_above,
            "a near-vertical fragment also joins a wider one above it (a shaft under its sign "
            "board, a trunk under its crown)");
  }
};

/// Merges fragments of `clusters` (index lists into `points`); returns the new clusters
/// (ascending indices, ordered by first index). Deterministic.
std::vector<std::vector<std::uint32_t>> StitchClusters(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, const StitchingOptions& options = {});

}  // namespace landmarker
