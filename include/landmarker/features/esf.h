#pragma once
// Ensemble of Shape Functions (Wohlkinger & Vincze 2011): a 640-bin global shape descriptor of one
// object cloud, built from random point triplets whose connecting lines are classified as inside,
// outside or partly on the object's surface using a 64^3 voxel grid. Our own seeded
// implementation of the published algorithm with the reference implementation's constants and bin
// layout, so it is deterministic, thread-safe and guarded against degenerate clouds (unlike
// pcl::ESFEstimation, which reseeds the global rand() from the clock and loops forever on clouds
// it cannot sample).

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace landmarker {

/// Number of histograms and bins per histogram of the descriptor.
inline constexpr int kEsfHistograms = 10;
inline constexpr int kEsfBinsPerHistogram = 64;
inline constexpr int kEsfSize = kEsfHistograms * kEsfBinsPerHistogram;

struct EsfOptions {
  /// Random point triplets to draw [count]; 20000 as in the paper. Fewer is faster and noisier.
  int samples = 20000;
  /// Seed of the triplet sampler; the cloud's content is mixed in (see seed_from_content).
  std::uint64_t seed = 1;
  /// Mix a hash of the points into the seed, so different objects draw independent triplets
  /// while the same cloud always gives the same descriptor.
  bool seed_from_content = true;
};

struct EsfResult {
  /// Histograms in the reference order: angle (A3) in/out/mixed, area (D3) in/out/mixed,
  /// distance (D2) in/out/mixed, D2 on-surface ratio of mixed lines; weighted and summing to 1
  /// when valid, all zero otherwise.
  std::array<float, kEsfSize> histogram{};
  /// False when no non-degenerate triplet exists (fewer than 3 distinct points, all points on a
  /// line) or none was found within the attempt budget.
  bool valid = false;
  int triplets = 0;  ///< accepted triplets
  int attempts = 0;  ///< drawn triplets, accepted or not (bounded by 20 x samples)
};

/// Computes the descriptor of one object. Deterministic for a given input and options, safe to
/// call from many threads at once, O(samples x 64) time, O(64^3) bytes of scratch memory.
EsfResult ComputeEsf(const std::vector<Eigen::Vector3f>& points, const EsfOptions& options = {});

}  // namespace landmarker
