#pragma once
// Euclidean clustering: connected components of the points under "closer than tolerance", on a
// sorted grid of cells with edge tolerance / sqrt(3) (all points of a cell are connected, so
// dense cells cost no pair tests). Components are unique, so the result does not depend on the
// order of work; clusters are ordered by their smallest point index.

#include "landmarker/config/fields.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace landmarker {

struct ClusteringOptions {
  static constexpr const char* kSectionDoc =
      "Euclidean clustering of the DoN points. tolerance is the trade-off of the method: large\n"
      "enough to keep a sparse pole (far from the sensor: vertical ring spacing) in one piece,\n"
      "small enough not to join it to a hedge or wall beside it; the paper explored\n"
      "0.15-0.4 m. min_points drops clutter; max_points drops huge merged blobs.";
  /// Points closer than this are in the same cluster [m].
  double tolerance = 0.25;
  /// Clusters with fewer points are dropped [count].
  int min_points = 50;
  /// Clusters with more points are dropped [count] (PCL's rule: they are not split).
  int max_points = 200000;

  void Visit(FieldVisitor& v) {
    v.Field("tolerance", tolerance,
            "points closer than this join a cluster [m]; larger keeps sparse poles whole, "
            "smaller separates a pole from a hedge next to it",
            Bounds{0.01, 10.0});
    v.Field("min_points", min_points, "smallest cluster kept [points]", Bounds{1, 1e9});
    v.Field("max_points", max_points, "largest cluster kept [points]; larger ones are dropped",
            Bounds{1, 2e9});
  }
  std::vector<std::string> Check() {
    auto problems = CheckFields(*this);
    if (max_points < min_points) problems.push_back("max_points: must be >= min_points");
    return problems;
  }
};

/// Clusters of the points `subset` (indices into `points`) as lists of indices into `points`
/// (ascending within a cluster, clusters ordered by their first index). Deterministic.
std::vector<std::vector<std::uint32_t>> EuclideanClusters(
    const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint32_t>& subset,
    const ClusteringOptions& options = {});
/// Clusters of all `points`.
std::vector<std::vector<std::uint32_t>> EuclideanClusters(
    const std::vector<Eigen::Vector3f>& points, const ClusteringOptions& options = {});

}  // namespace landmarker
