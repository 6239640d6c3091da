#pragma once
// How the clusters of a segmentation hold a given set of points (a labelled landmark, a post):
// shared by the tests that check a stage cuts nothing apart.

#include "landmarker/segmentation/segment.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace landmarker::test {

struct Holding {
  int pieces = 0;              ///< clusters holding at least 20 % of the part
  double best_share = 0.0;     ///< the largest share of the part one cluster holds
  std::size_t best_size = 0;   ///< that cluster's size [points]
};

/// `clusters`: index lists in any order; `part`: ascending point indices.
inline Holding HoldingOf(const std::vector<std::vector<std::uint32_t>>& clusters,
                         const std::vector<std::uint32_t>& part) {
  Holding h;
  for (const auto& c : clusters) {
    const auto common = std::count_if(c.begin(), c.end(), [&](std::uint32_t i) {
      return std::binary_search(part.begin(), part.end(), i);
    });
    const double share = static_cast<double>(common) / static_cast<double>(part.size());
    h.pieces += share >= 0.2;
    if (share > h.best_share) h.best_share = share, h.best_size = c.size();
  }
  return h;
}

inline Holding HoldingOf(const SegmentationResult& r, const std::vector<std::uint32_t>& part) {
  std::vector<std::vector<std::uint32_t>> clusters;
  clusters.reserve(r.clusters.size());
  for (const auto& c : r.clusters) clusters.push_back(c.indices);
  return HoldingOf(clusters, part);
}

}  // namespace landmarker::test
