#pragma once
// Points sorted into cubes of a search radius, for radius-neighbour queries on a local cloud
// (a landmark's points, one cluster): each cube is a contiguous run of a reordered copy, and a
// neighbourhood lies within the 27 cubes around a point's own. Deterministic visiting order.

#include "landmarker/core/cell_key.h"

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace landmarker {

class CubeGrid {
 public:
  CubeGrid(const std::vector<Eigen::Vector3f>& points, float side) : side_(side) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
    for (std::uint32_t i = 0; i < points.size(); ++i) keyed[i] = {CellKey(Cube(points[i])), i};
    std::sort(keyed.begin(), keyed.end());  // by cube, then by index: deterministic
    sorted_.reserve(points.size());
    index_.reserve(points.size());
    for (std::size_t n = 0; n < keyed.size(); ++n) {
      if (n == 0 || keyed[n].first != keyed[n - 1].first)
        runs_[keyed[n].first] = {static_cast<std::uint32_t>(n), 0};
      runs_[keyed[n].first].second = static_cast<std::uint32_t>(n + 1);
      sorted_.push_back(points[keyed[n].second]);
      index_.push_back(keyed[n].second);
    }
  }

  // Calls visit(j, offset) for every point j within `radius` of p (offset = point - p), in a
  // fixed order.
  template <class Visit>
  void ForEachNeighbour(const Eigen::Vector3f& p, float radius, Visit&& visit) const {
    const Eigen::Vector3i c = Cube(p);
    const float r2 = radius * radius;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = runs_.find(CellKey(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == runs_.end()) continue;
          for (std::uint32_t n = it->second.first; n < it->second.second; ++n) {
            const Eigen::Vector3f d = sorted_[n] - p;
            if (d.squaredNorm() <= r2) visit(index_[n], d);
          }
        }
      }
    }
  }

 private:
  Eigen::Vector3i Cube(const Eigen::Vector3f& p) const {
    return (p / side_).array().floor().cast<int>();
  }

  float side_;
  std::vector<Eigen::Vector3f> sorted_;  // points cube by cube
  std::vector<std::uint32_t> index_;     // their indices in the input
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> runs_;
};

}  // namespace landmarker
