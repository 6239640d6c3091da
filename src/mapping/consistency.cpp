#include "landmarker/mapping/consistency.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace landmarker {
namespace {

std::uint64_t CellKey(double x, double y, double cell) {
  const auto ix = static_cast<std::int64_t>(std::floor(x / cell));
  const auto iy = static_cast<std::int64_t>(std::floor(y / cell));
  return (static_cast<std::uint64_t>(ix) << 32) ^ (static_cast<std::uint64_t>(iy) & 0xffffffffULL);
}

}  // namespace

std::vector<bool> GroundMask(const PointCloud& cloud, double cell, double height) {
  std::unordered_map<std::uint64_t, float> lowest;
  lowest.reserve(cloud.size() / 8 + 1);
  std::vector<std::uint64_t> keys(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.origin + cloud.points[i].cast<double>();
    keys[i] = CellKey(p.x(), p.y(), cell);
    auto [it, inserted] = lowest.emplace(keys[i], cloud.points[i].z());
    if (!inserted) it->second = std::min(it->second, cloud.points[i].z());
  }
  std::vector<bool> ground(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ground[i] = cloud.points[i].z() < lowest[keys[i]] + height;
  }
  return ground;
}

ConsistencyResult MeasureCrossScanConsistency(const PointCloud& cloud,
                                              const ConsistencyOptions& options) {
  if (!cloud.has_source())
    throw std::invalid_argument("MeasureCrossScanConsistency needs a source channel");
  ConsistencyResult result;
  const auto ground = GroundMask(cloud, options.ground_cell, options.ground_height);
  // Non-ground points per scan.
  std::map<std::uint32_t, pcl::PointCloud<pcl::PointXYZ>::Ptr> scans;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (ground[i]) continue;
    auto& s = scans[cloud.source[i]];
    if (!s) s.reset(new pcl::PointCloud<pcl::PointXYZ>);
    const auto& p = cloud.points[i];
    s->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    ++result.non_ground;
  }
  result.scans = scans.size();
  if (scans.size() < 2) return result;
  std::map<std::uint32_t, pcl::KdTreeFLANN<pcl::PointXYZ>> trees;
  for (auto& [id, points] : scans) trees[id].setInputCloud(points);
  // The scans each scan is compared with: its neighbours in time (source) order.
  std::vector<std::uint32_t> ids;
  for (const auto& [id, points] : scans) ids.push_back(id);
  std::map<std::uint32_t, std::vector<std::uint32_t>> partners;
  for (std::size_t p = 0; p < ids.size(); ++p) {
    std::vector<std::size_t> order;
    for (std::size_t q = 0; q < ids.size(); ++q) {
      if (q != p) order.push_back(q);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto da = a > p ? a - p : p - a, db = b > p ? b - p : p - b;
      return da < db;
    });
    order.resize(
        std::min<std::size_t>(order.size(), static_cast<std::size_t>(options.neighbour_scans)));
    for (std::size_t q : order) partners[ids[p]].push_back(ids[q]);
  }

  const std::size_t stride = std::max<std::size_t>(
      1, (result.non_ground + static_cast<std::size_t>(options.max_queries) - 1) /
             static_cast<std::size_t>(options.max_queries));
  const double max_d2 = options.max_distance * options.max_distance;
  constexpr int kPlaneNeighbours = 10;
  std::vector<double> distances;
  std::vector<double> plane_distances;
  std::vector<int> index(kPlaneNeighbours);
  std::vector<float> d2(kPlaneNeighbours);
  std::size_t counter = 0;
  for (const auto& [id, points] : scans) {
    for (const auto& q : points->points) {
      if (counter++ % stride != 0) continue;
      ++result.queries;
      double best = std::numeric_limits<double>::infinity();
      std::uint32_t best_scan = id;
      for (const std::uint32_t other : partners[id]) {
        if (trees.at(other).nearestKSearch(q, 1, index, d2) == 1 && d2[0] < best) {
          best = d2[0];
          best_scan = other;
        }
      }
      if (best > max_d2) continue;
      distances.push_back(std::sqrt(best));
      // Plane through the neighbourhood in that scan: covariance, smallest eigenvector.
      const auto& other_points = *scans.at(best_scan);
      const int found = trees.at(best_scan).nearestKSearch(q, kPlaneNeighbours, index, d2);
      if (found < kPlaneNeighbours || d2[static_cast<std::size_t>(found - 1)] > max_d2) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int k = 0; k < found; ++k)
        mean += other_points[static_cast<std::size_t>(index[k])].getVector3fMap().cast<double>();
      mean /= found;
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (int k = 0; k < found; ++k) {
        const Eigen::Vector3d d =
            other_points[static_cast<std::size_t>(index[k])].getVector3fMap().cast<double>() - mean;
        cov += d * d.transpose();
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
      const Eigen::Vector3d l = eig.eigenvalues();  // ascending
      if (l.sum() <= 0.0 || l(0) > 0.05 * l.sum() || l(1) < 0.05 * l.sum())
        continue;  // not a plane
      plane_distances.push_back(
          std::abs(eig.eigenvectors().col(0).dot(q.getVector3fMap().cast<double>() - mean)));
    }
  }
  result.plane_matched = plane_distances.size();
  if (!plane_distances.empty()) {
    const auto mid =
        plane_distances.begin() + static_cast<std::ptrdiff_t>((plane_distances.size() - 1) / 2);
    std::nth_element(plane_distances.begin(), mid, plane_distances.end());
    result.plane_median = *mid;
  }
  result.matched = distances.size();
  if (distances.empty()) return result;
  auto nth = [&](double f) {
    const auto k =
        static_cast<std::size_t>(std::floor(f * static_cast<double>(distances.size() - 1)));
    std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k),
                     distances.end());
    return distances[k];
  };
  double sum = 0;
  for (double d : distances) sum += d;
  result.mean = sum / static_cast<double>(distances.size());
  result.p90 = nth(0.9);
  result.median = nth(0.5);
  return result;
}

}  // namespace landmarker
