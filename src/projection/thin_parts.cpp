#include "landmarker/projection/thin_parts.h"

#include "landmarker/core/cell_key.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace landmarker {
namespace {

// Points sorted into cubes of the search radius, each cube a contiguous run of a reordered
// copy: a neighbourhood lies within the 27 cubes around a point's own.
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

}  // namespace

ThinParts FindThinParts(const std::vector<Eigen::Vector3f>& points, const ThinPartOptions& o) {
  ThinParts parts;
  const std::size_t n = points.size();
  parts.thin.assign(n, 0);
  if (o.radius_m <= 0.0 || n == 0) return parts;
  const float radius = static_cast<float>(o.radius_m);
  const CubeGrid grid(points, radius);

  // 1. Shape of each neighbourhood: thin when its spread across the main axis is small, the
  //    spread along it several times larger and the axis not vertical.
  std::vector<Eigen::Vector3f> axis(n, Eigen::Vector3f::Zero());
  for (std::uint32_t i = 0; i < n; ++i) {
    // Moments about the point itself (offsets are small: no cancellation in float sums).
    int count = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    grid.ForEachNeighbour(points[i], radius, [&](std::uint32_t, const Eigen::Vector3f& d) {
      const Eigen::Vector3d e = d.cast<double>();
      ++count;
      sum += e;
      outer += e * e.transpose();
    });
    if (count < o.min_neighbours) continue;
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d cov = outer / count - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);  // ascending eigenvalues
    const double across = std::sqrt(std::max(eig.eigenvalues()(1), 0.0));
    const double along = std::sqrt(std::max(eig.eigenvalues()(2), 0.0));
    const double tilt_deg =
        std::acos(std::min(1.0, std::abs(eig.eigenvectors()(2, 2)))) * 180.0 / M_PI;
    if (across <= o.max_spread_m && along >= o.min_elongation * std::max(across, 1e-6) &&
        tilt_deg >= o.min_tilt_deg) {
      parts.thin[i] = 1;
      axis[i] = eig.eigenvectors().col(2).cast<float>();
    }
  }

  // 2. Segments: each thin point to its nearest thin neighbour ahead and behind along its axis.
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!parts.thin[i]) continue;
    std::uint32_t best[2] = {0, 0};
    float best_d2[2] = {std::numeric_limits<float>::infinity(),
                        std::numeric_limits<float>::infinity()};
    grid.ForEachNeighbour(points[i], radius, [&](std::uint32_t j, const Eigen::Vector3f& d) {
      if (j == i || !parts.thin[j]) return;
      const float d2 = d.squaredNorm();
      const int side = d.dot(axis[i]) >= 0.0f ? 0 : 1;
      if (d2 < best_d2[side] || (d2 == best_d2[side] && j < best[side])) {
        best_d2[side] = d2;
        best[side] = j;
      }
    });
    for (int side = 0; side < 2; ++side) {
      if (std::isfinite(best_d2[side]))
        parts.links.emplace_back(std::min(i, best[side]), std::max(i, best[side]));
    }
  }
  std::sort(parts.links.begin(), parts.links.end());
  parts.links.erase(std::unique(parts.links.begin(), parts.links.end()), parts.links.end());
  return parts;
}

}  // namespace landmarker
