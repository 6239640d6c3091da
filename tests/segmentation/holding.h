#pragma once
// How the clusters of a segmentation hold a given set of points (a labelled landmark, a post):
// shared by the tests that check a stage cuts nothing apart.

#include "landmarker/segmentation/segment.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <vector>

namespace landmarker::test {

struct Holding {
  int pieces = 0;              ///< clusters holding at least 20 % of the part
  double best_share = 0.0;     ///< the largest share of the part one cluster holds
  std::size_t best_size = 0;   ///< that cluster's size [points]
};

/// `part`: ascending point indices.
inline Holding HoldingOf(const SegmentationResult& r, const std::vector<std::uint32_t>& part) {
  Holding h;
  for (const auto& c : r.clusters) {
    std::vector<std::uint32_t> common;
    std::set_intersection(c.indices.begin(), c.indices.end(), part.begin(), part.end(),
                          std::back_inserter(common));
    const double share = static_cast<double>(common.size()) / static_cast<double>(part.size());
    h.pieces += share >= 0.2;
    if (share > h.best_share) h.best_share = share, h.best_size = c.indices.size();
  }
  return h;
}

}  // namespace landmarker::test
