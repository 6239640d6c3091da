#pragma once
// Stem splitting: a lamp post beside a tree, or a sign post under a crown, touches it through
// branches, leaves or weeds and ends up in the tree's cluster, and the merged cluster is neither
// class. But at trunk height the two still stand apart as separate vertical stems. This stage
// looks at a horizontal slice of each wide cluster, finds its stems (small xy cells whose points
// span most of the slice's height, joined into connected groups that are narrow enough to be a
// trunk or a shaft) and, when there are two or more, gives every point of the cluster to the stem
// it is connected to by the shortest path through the cluster's points.

#include "landmarker/config/fields.h"

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace landmarker {

struct StemOptions {
  static constexpr const char* kSectionDoc =
      "stem splitting of wide clusters (a pole beside a tree, a sign post under a crown): in the\n"
      "slice slice_low..slice_high above a cluster's lowest point, xy cells whose points span\n"
      "min_span of the slice's height are stem cells; connected stem cells no wider than\n"
      "max_stem_width form a stem. A cluster with two or more stems at least min_separation\n"
      "apart is split, each point going to the stem nearest along the cluster's points. Raise\n"
      "slice_low above the weeds and kerbs at the foot; lower max_stem_width if bushes split off.";
  bool enabled = true;
  /// Only clusters at least this wide in x or y are looked at [m].
  double min_cluster_width = 0.6;
  /// ... and at least this tall: the stems of lower ones are shrubs and saplings [m].
  double min_cluster_height = 2.5;
  /// The slice starts this far above the cluster's lowest point [m].
  double slice_low = 0.6;
  /// ... and ends this far above it [m].
  double slice_high = 1.6;
  /// Edge of the xy cells of the slice [m].
  double cell = 0.1;
  /// A stem cell's points span at least this share of the slice's height [0-1].
  double min_span = 0.6;
  /// A stem is at most this wide in x and y: thicker groups are walls, hedges, crowns [m].
  double max_stem_width = 0.8;
  /// Two stems' centres are at least this far apart in xy [m].
  double min_separation = 0.6;
  /// A stem has at least this many slice points [points].
  int min_stem_points = 10;

  void Visit(FieldVisitor& v) {
    v.Field("enabled", enabled, "split wide clusters that stand on two or more stems");
    v.Field("min_cluster_width", min_cluster_width,
            "only clusters at least this wide in x or y are looked at [m]", Bounds{0.0, 100.0});
    v.Field("min_cluster_height", min_cluster_height,
            "... and at least this tall (lower ones' stems are shrubs) [m]", Bounds{0.0, 100.0});
    v.Field("slice_low", slice_low, "the slice starts this far above the cluster's lowest point [m]",
            Bounds{0.0, 50.0});
    v.Field("slice_high", slice_high, "the slice ends this far above the cluster's lowest point [m]",
            Bounds{0.05, 50.0});
    v.Field("cell", cell, "edge of the slice's xy cells [m]", Bounds{0.01, 2.0});
    v.Field("min_span", min_span,
            "a stem cell's points span at least this share of the slice's height [0-1]", kUnit);
    v.Field("max_stem_width", max_stem_width, "a stem is at most this wide in x and y [m]",
            Bounds{0.01, 10.0});
    v.Field("min_separation", min_separation, "two stems' centres are at least this far apart [m]",
            Bounds{0.0, 10.0});
    v.Field("min_stem_points", min_stem_points, "a stem has at least this many slice points",
            Bounds{1, 1e9});
  }
  std::vector<std::string> Check() {
    auto problems = CheckFields(*this);
    if (slice_high <= slice_low) problems.push_back("slice_high: must be > slice_low");
    return problems;
  }
};

/// The stems of one cluster: the xy centre of each (ordered by x, then y). Empty when the
/// cluster is narrower than min_cluster_width or lower than min_cluster_height.
std::vector<Eigen::Vector2d> FindStems(const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<std::uint32_t>& cluster,
                                       const StemOptions& options = {});

/// Splits every cluster with two or more stems; `link` is the largest step between points of
/// one part [m] (the clustering tolerance). Points no stem reaches that way go to the stem
/// nearest in xy. Returns the new clusters (ascending indices, ordered by first index).
/// Deterministic.
std::vector<std::vector<std::uint32_t>> SplitStems(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, double link,
    const StemOptions& options = {});

}  // namespace landmarker
