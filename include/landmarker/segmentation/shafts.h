#pragma once
// Shaft continuation: a sign post under a tree, cut by a gap in its shaft (an occluded band, a
// stretch the DoN threshold removed), leaves its lower part as a cluster of its own, while its
// upper part and its plate touch the tree's low branches and join the tree's cluster. Stitching
// cannot mend it (the tree's cluster starts at the tree's foot, not above the shaft), nor can
// stem splitting (the upper part has no stem of its own). This stage gives such a fragment back
// what continues its shaft: the points of another cluster, one that stands elsewhere, that rise
// from just above the fragment's top inside a cylinder around its axis.

#include "landmarker/config/fields.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace landmarker {

struct ShaftOptions {
  static constexpr const char* kSectionDoc =
      "shaft continuation (a sign post under a tree whose upper part joined the tree's cluster):\n"
      "a thin, upright fragment (at most max_width wide, at least min_height tall) takes from\n"
      "another cluster the points that continue its shaft: starting within seed_radius of its\n"
      "axis and at most max_gap above its top, grown by clustering-tolerance steps inside a\n"
      "cylinder of radius around the axis. The other cluster must stand elsewhere (its foot at\n"
      "least min_separation from the axis); what is left of it is clustered again.";
  bool enabled = true;
  /// The fragment is at most this wide in x and y: a shaft, not a trunk with a crown [m].
  double max_width = 0.3;
  /// ... and at least this tall [m].
  double min_height = 0.5;
  /// The continuation starts with points within this xy distance of the fragment's top [m].
  double seed_radius = 0.15;
  /// ... at most this far above the fragment's top [m].
  double max_gap = 1.0;
  /// The continuation grows inside this xy distance of the axis (a sign plate's half width) [m].
  double radius = 0.4;
  /// The other cluster's foot (centroid of its lowest 0.5 m) is at least this far from the
  /// fragment's axis in xy; nearer, it stands on the fragment (stitching's case) [m].
  double min_separation = 1.0;
  /// The continuation needs at least this many points [points].
  int min_points = 5;

  void Visit(FieldVisitor& v) {
    v.Field("enabled", enabled, "give a shaft fragment the points that continue it in another cluster");
    v.Field("max_width", max_width, "a fragment is at most this wide in x and y [m]",
            Bounds{0.01, 5.0});
    v.Field("min_height", min_height, "... and at least this tall [m]", Bounds{0.0, 20.0});
    v.Field("seed_radius", seed_radius,
            "the continuation starts within this xy distance of the fragment's top [m]",
            Bounds{0.01, 5.0});
    v.Field("max_gap", max_gap, "... at most this far above the fragment's top [m]",
            Bounds{0.0, 10.0});
    v.Field("radius", radius, "the continuation grows inside this xy distance of the axis [m]",
            Bounds{0.01, 5.0});
    v.Field("min_separation", min_separation,
            "the other cluster's foot is at least this far from the fragment's axis [m]",
            Bounds{0.0, 100.0});
    v.Field("min_points", min_points, "smallest continuation [points]", Bounds{1, 1e9});
  }
};

/// Moves shaft continuations between `clusters` (index lists into `points`); `link` is the
/// clustering tolerance (growth step, and the re-clustering of what a cluster keeps). Returns
/// the new clusters (ascending indices, ordered by first index). Deterministic.
std::vector<std::vector<std::uint32_t>> ContinueShafts(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, double link,
    const ShaftOptions& options = {});

}  // namespace landmarker
