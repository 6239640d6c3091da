#pragma once
// Column extraction: a pole that touches a hedge, a fence or a parked car ends up in one
// cluster with it, since no single clustering tolerance can separate touching objects. But its
// top rises above them with free space around it. This stage finds such columns in wide
// clusters (a narrow top whose surroundings in the top band are empty), cuts a vertical cylinder
// around each out as a cluster of its own, and re-clusters what is left. Two posts closer than
// 2 x radius (a pair under one board) are each other's clutter; where nothing but such twin
// tops surrounds a top, it is cut out with the narrower radius.

#include "landmarker/config/fields.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace landmarker {

struct ColumnOptions {
  static constexpr const char* kSectionDoc =
      "column extraction from wide clusters: a narrow top (radius) with free space around it\n"
      "(nothing between radius and 2 x radius in the top band) is cut out as a cylinder of\n"
      "that radius. Separates poles from the hedges, fences and cars they touch. A top free\n"
      "within 2 x narrow_radius whose surroundings within 2 x radius hold only other such tops\n"
      "(two posts under one board) is cut out with narrow_radius. Raise radius for wide signs;\n"
      "raise top_band to demand more free space.";
  bool enabled = true;
  /// Radius of the cylinder cut out around a column's axis [m].
  double radius = 0.4;
  /// A top that is not free within 2 x radius is tried again with this radius (0 = never):
  /// two posts 0.7 m apart under one board are each other's clutter at 0.4 m [m].
  double narrow_radius = 0.2;
  /// Height of the top band that must be free around the column [m].
  double top_band = 0.5;
  /// Largest share of the top band's points (within 2 x radius of the axis) that may lie
  /// outside the radius [0-1].
  double max_clutter = 0.1;
  /// A column must span at least this height [m].
  double min_height = 1.0;
  /// A column needs at least this many points [points].
  int min_points = 10;

  void Visit(FieldVisitor& v) {
    v.Field("enabled", enabled, "cut pole-like columns out of wide clusters");
    v.Field("radius", radius, "radius of the cut-out cylinder around a column's axis [m]",
            Bounds{0.05, 5.0});
    v.Field("narrow_radius", narrow_radius,
            "a top not free at radius is tried again with this radius (0 = never) [m]",
            Bounds{0.0, 5.0});
    v.Field("top_band", top_band, "height of the top band that must be free around it [m]",
            Bounds{0.05, 10.0});
    v.Field("max_clutter", max_clutter,
            "share of the top band's points allowed between radius and 2 x radius [0-1]", kUnit);
    v.Field("min_height", min_height, "a column spans at least this height [m]",
            Bounds{0.0, 100.0});
    v.Field("min_points", min_points, "a column has at least this many points", Bounds{1, 1e9});
  }
};

/// Splits columns off the clusters wider than 2 x radius; the rest of a split cluster is
/// re-clustered with `tolerance` [m]. Returns the new cluster list (ascending indices, ordered
/// by first index). Deterministic.
std::vector<std::vector<std::uint32_t>> SplitColumns(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, double tolerance,
    const ColumnOptions& options = {});

}  // namespace landmarker
