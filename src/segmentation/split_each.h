#pragma once
// Runs a per-cluster split over all clusters in parallel and flattens the pieces (private to
// segmentation): shared by column extraction and stem splitting.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace landmarker::seg {

/// `split(cluster)` returns the pieces of one non-empty cluster. The result holds every piece,
/// ordered by first index; deterministic for any thread count.
template <class Split>
std::vector<std::vector<std::uint32_t>> SplitEach(
    const std::vector<std::vector<std::uint32_t>>& clusters, Split&& split) {
  std::vector<std::vector<std::vector<std::uint32_t>>> parts(clusters.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t c = 0; c < static_cast<std::int64_t>(clusters.size()); ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (!clusters[k].empty()) parts[k] = split(clusters[k]);
  }
  std::vector<std::vector<std::uint32_t>> out;
  for (auto& p : parts) {
    for (auto& piece : p) out.push_back(std::move(piece));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return out;
}

}  // namespace landmarker::seg
