#pragma once
// Statistical outlier removal: a point whose mean distance to its k nearest neighbours exceeds
// mean + s * sigma of that statistic over the whole cloud is an outlier (PCL's
// StatisticalOutlierRemoval rule, same numbers). Exact duplicates are merged before the k-NN
// search and counted with their multiplicity, so clouds with many repeated points stay fast.

#include "landmarker/config/fields.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace landmarker {

struct OutlierOptions {
  static constexpr const char* kSectionDoc =
      "statistical outlier removal before the normals (PCL's rule: drop points whose mean\n"
      "distance to their mean_k neighbours exceeds mean + std_multiplier * sigma). Raise\n"
      "std_multiplier (or disable) on sparse maps where thin poles lose points; lower it for\n"
      "noisy clouds with many isolated returns.";
  /// Run the filter at all.
  bool enabled = true;
  /// Neighbours whose distances are averaged [count] (the point itself excluded).
  int mean_k = 20;
  /// Keep points whose mean neighbour distance is <= mean + std_multiplier * sigma [sigmas].
  double std_multiplier = 2.0;

  void Visit(FieldVisitor& v) {
    v.Field("enabled", enabled, "remove statistical outliers before the normals");
    v.Field("mean_k", mean_k, "neighbours averaged per point (the point itself excluded) [count]",
            Bounds{1, 1000});
    v.Field("std_multiplier", std_multiplier,
            "keep points with mean neighbour distance <= mean + this * sigma [sigmas]",
            Bounds{0.0, 100.0});
  }
};

struct OutlierResult {
  std::vector<std::uint32_t> kept;    ///< input positions of the inliers, ascending
  std::vector<float> mean_distance;   ///< per input point: mean distance to its k neighbours [m]
  double threshold = 0.0;             ///< mean + s * sigma [m]
};

/// Parallel (OpenMP) and deterministic. Clouds with at most mean_k points are kept whole.
OutlierResult RemoveOutliers(const std::vector<Eigen::Vector3f>& points,
                             const OutlierOptions& options = {});

}  // namespace landmarker
