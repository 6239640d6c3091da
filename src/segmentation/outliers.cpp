#include "landmarker/segmentation/outliers.h"

#include "landmarker/core/cancel.h"
#include "landmarker/core/log.h"
#include "kd_tree.h"

#include <atomic>
#include <chrono>
#include <cmath>

namespace landmarker {
namespace {

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

OutlierResult RemoveOutliers(const std::vector<Eigen::Vector3f>& points,
                             const OutlierOptions& options) {
  OutlierResult result;
  const std::size_t n = points.size();
  result.mean_distance.assign(n, 0.0f);
  const auto k = static_cast<std::uint64_t>(std::max(options.mean_k, 1));
  if (!options.enabled || n <= k) {
    if (options.enabled && n > 0) LogDebug("outliers: {} points, not more than mean_k: kept all", n);
    result.kept.resize(n);
    for (std::size_t i = 0; i < n; ++i) result.kept[i] = static_cast<std::uint32_t>(i);
    return result;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const seg::KdTree tree(points);  // merges exact duplicates into weighted points
  const auto t1 = std::chrono::steady_clock::now();

  // Mean distance to the k nearest others = sum over the k + 1 nearest (the point itself, at
  // distance 0, among them) divided by k; duplicates count with their multiplicity.
  std::vector<float> unique_mean(tree.points().size());
  std::atomic<bool> cancelled{false};
#pragma omp parallel
  {
    std::vector<seg::KdTree::Neighbour> heap;
    heap.reserve(k + 2);
#pragma omp for schedule(dynamic, 512)
    for (std::int64_t u = 0; u < static_cast<std::int64_t>(tree.points().size()); ++u) {
      if (cancelled.load(std::memory_order_relaxed)) continue;
      if ((u & 65535) == 0 && CancelRequested()) cancelled = true;
      // In tree order: consecutive queries walk the same nodes.
      const auto position = static_cast<std::size_t>(u);
      tree.Nearest(tree.points()[position], k + 1, heap);
      double sum = 0.0;
      std::uint64_t remaining = k + 1;
      for (const auto& [d2, w] : heap) {
        const std::uint64_t take = std::min<std::uint64_t>(w, remaining);
        sum += static_cast<double>(take) * std::sqrt(static_cast<double>(d2));
        remaining -= take;
        if (remaining == 0) break;
      }
      unique_mean[position] = static_cast<float>(sum / static_cast<double>(k));
    }
  }
  ThrowIfCancelled();
  const auto t2 = std::chrono::steady_clock::now();
  LogDebug("outliers: {} distinct of {} points; k-d tree {:.2f} s, queries {:.2f} s",
           tree.points().size(), n, Seconds(t0, t1), Seconds(t1, t2));

  double sum = 0.0, sq_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const float d = unique_mean[tree.position_of_input()[i]];
    result.mean_distance[i] = d;
    sum += d;
    sq_sum += static_cast<double>(d) * d;
  }
  const double mean = sum / static_cast<double>(n);
  const double variance = std::max(0.0, (sq_sum - sum * sum / static_cast<double>(n)) /
                                            static_cast<double>(n - 1));
  result.threshold = mean + options.std_multiplier * std::sqrt(variance);
  result.kept.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (result.mean_distance[i] <= result.threshold) result.kept.push_back(static_cast<std::uint32_t>(i));
  }
  return result;
}

}  // namespace landmarker
