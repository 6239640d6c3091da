#include "landmarker/segmentation/stems.h"

#include "landmarker/core/cell_key.h"
#include "landmarker/core/cube_grid.h"
#include "landmarker/core/log.h"
#include "split_each.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <utility>

namespace landmarker {
namespace {

struct Stem {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  std::vector<std::uint32_t> seeds;  ///< the slice points of its cells (indices into the map)
};

struct SliceCell {
  float z_lo = std::numeric_limits<float>::max();
  float z_hi = -std::numeric_limits<float>::max();
  std::vector<std::uint32_t> points;
};

using CellXy = std::pair<std::int64_t, std::int64_t>;

std::vector<Stem> StemsOf(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<std::uint32_t>& cluster, const StemOptions& o) {
  if (cluster.empty()) return {};
  Eigen::Vector3f lo = points[cluster[0]], hi = lo;
  for (std::uint32_t i : cluster) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  if ((hi - lo).head<2>().maxCoeff() < o.min_cluster_width || hi.z() - lo.z() < o.min_cluster_height) {
    return {};
  }
  // Far larger than any street scene's cluster; keeps the cell coordinates of the path search
  // (cubes of the clustering tolerance, >= 1 cm) well inside their 21 bits.
  constexpr float kMaxExtent = 10000.0f;
  if ((hi - lo).maxCoeff() > kMaxExtent) return {};

  const float z0 = lo.z() + static_cast<float>(o.slice_low);
  const float z1 = lo.z() + static_cast<float>(o.slice_high);
  std::map<CellXy, SliceCell> cells;  // ordered: the result does not depend on hashing
  for (std::uint32_t i : cluster) {
    const Eigen::Vector3f& p = points[i];
    if (p.z() < z0 || p.z() > z1) continue;
    SliceCell& c = cells[{CellOf<double>(p.x(), o.cell), CellOf<double>(p.y(), o.cell)}];
    c.z_lo = std::min(c.z_lo, p.z());
    c.z_hi = std::max(c.z_hi, p.z());
    c.points.push_back(i);
  }
  // A vertical shaft covers its cells over the whole slice; a leaning branch or a scattered
  // leaf passes through a cell over a short stretch of height only.
  const float min_span = static_cast<float>(o.min_span * (o.slice_high - o.slice_low));
  std::map<CellXy, int> group;  // stem cell -> connected group
  for (const auto& [key, c] : cells) {
    if (c.points.size() >= 2 && c.z_hi - c.z_lo >= min_span) group[key] = -1;
  }
  std::vector<std::vector<CellXy>> groups;
  for (auto& [key, g] : group) {
    if (g >= 0) continue;
    const int id = static_cast<int>(groups.size());
    groups.emplace_back();
    std::vector<CellXy> stack{key};
    g = id;
    while (!stack.empty()) {
      const CellXy at = stack.back();
      stack.pop_back();
      groups.back().push_back(at);
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const auto it = group.find({at.first + dx, at.second + dy});
          if (it == group.end() || it->second >= 0) continue;
          it->second = id;
          stack.push_back(it->first);
        }
      }
    }
  }

  // Groups whose centres are closer than min_separation are one stem (a trunk seen as two
  // arcs); then the width and size tests.
  std::vector<Stem> candidates;
  for (const auto& cells_of_group : groups) {
    Stem s;
    for (const CellXy& key : cells_of_group) {
      const auto& list = cells.at(key).points;
      s.seeds.insert(s.seeds.end(), list.begin(), list.end());
    }
    for (std::uint32_t i : s.seeds) s.centre += points[i].head<2>().cast<double>();
    s.centre /= static_cast<double>(s.seeds.size());
    candidates.push_back(std::move(s));
  }
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t a = 0; a < candidates.size() && !merged; ++a) {
      for (std::size_t b = a + 1; b < candidates.size() && !merged; ++b) {
        if ((candidates[a].centre - candidates[b].centre).norm() >= o.min_separation) continue;
        const double na = static_cast<double>(candidates[a].seeds.size());
        const double nb = static_cast<double>(candidates[b].seeds.size());
        candidates[a].centre = (na * candidates[a].centre + nb * candidates[b].centre) / (na + nb);
        candidates[a].seeds.insert(candidates[a].seeds.end(), candidates[b].seeds.begin(),
                                   candidates[b].seeds.end());
        candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(b));
        merged = true;
      }
    }
  }
  std::vector<Stem> stems;
  for (Stem& s : candidates) {
    if (static_cast<int>(s.seeds.size()) < o.min_stem_points) continue;
    Eigen::Vector2f s_lo = points[s.seeds[0]].head<2>(), s_hi = s_lo;
    for (std::uint32_t i : s.seeds) {
      s_lo = s_lo.cwiseMin(points[i].head<2>());
      s_hi = s_hi.cwiseMax(points[i].head<2>());
    }
    if ((s_hi - s_lo).maxCoeff() > o.max_stem_width) continue;
    std::sort(s.seeds.begin(), s.seeds.end());
    stems.push_back(std::move(s));
  }
  std::sort(stems.begin(), stems.end(), [](const Stem& a, const Stem& b) {
    return a.centre.x() != b.centre.x() ? a.centre.x() < b.centre.x() : a.centre.y() < b.centre.y();
  });
  return stems;
}

std::vector<std::vector<std::uint32_t>> SplitOne(const std::vector<Eigen::Vector3f>& points,
                                                 const std::vector<std::uint32_t>& cluster,
                                                 double link, const StemOptions& o) {
  const std::vector<Stem> stems = StemsOf(points, cluster, o);
  if (stems.size() < 2) return {cluster};

  // Multi-source shortest paths through the cluster's points, from every stem's slice points.
  std::vector<Eigen::Vector3f> local(cluster.size());
  for (std::size_t k = 0; k < cluster.size(); ++k) local[k] = points[cluster[k]];
  const float step_limit = static_cast<float>(link);
  const CubeGrid cells(local, step_limit);
  constexpr int kNobody = -1;
  std::vector<float> dist(cluster.size(), std::numeric_limits<float>::infinity());
  std::vector<int> owner(cluster.size(), kNobody);
  using Entry = std::pair<float, std::uint32_t>;  // (distance, cluster position)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t s = 0; s < stems.size(); ++s) {
    for (std::uint32_t i : stems[s].seeds) {
      const auto k = static_cast<std::uint32_t>(
          std::lower_bound(cluster.begin(), cluster.end(), i) - cluster.begin());
      dist[k] = 0.0f;
      owner[k] = static_cast<int>(s);
      queue.emplace(0.0f, k);
    }
  }
  while (!queue.empty()) {
    // Plain variables: lambdas may not capture structured bindings before C++20 in clang.
    const float d = queue.top().first;
    const std::uint32_t k = queue.top().second;
    queue.pop();
    if (d > dist[k]) continue;
    cells.ForEachNeighbour(local[k], step_limit, [&](std::uint32_t n, const Eigen::Vector3f& offset) {
      if (n == k) return;
      const float nd = d + offset.norm();
      if (nd < dist[n]) {
        dist[n] = nd;
        owner[n] = owner[k];
        queue.emplace(nd, n);
      }
    });
  }

  std::vector<std::vector<std::uint32_t>> parts(stems.size());
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    int s = owner[k];
    if (s == kNobody) {  // a stitched-on fragment: the stem nearest in xy
      double best = std::numeric_limits<double>::max();
      const Eigen::Vector2d xy = points[cluster[k]].head<2>().cast<double>();
      for (std::size_t t = 0; t < stems.size(); ++t) {
        const double d = (stems[t].centre - xy).squaredNorm();
        if (d < best) best = d, s = static_cast<int>(t);
      }
    }
    parts[static_cast<std::size_t>(s)].push_back(cluster[k]);
  }
  std::string split;
  for (std::size_t s = 0; s < stems.size(); ++s) {
    split += fmt::format(" ({:.2f}, {:.2f}): {}", stems[s].centre.x(), stems[s].centre.y(), parts[s].size());
  }
  LogDebug("stems: cluster of {} points split at{}", cluster.size(), split);
  return parts;
}

}  // namespace

std::vector<Eigen::Vector2d> FindStems(const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<std::uint32_t>& cluster,
                                       const StemOptions& options) {
  std::vector<Eigen::Vector2d> centres;
  for (const Stem& s : StemsOf(points, cluster, options)) centres.push_back(s.centre);
  return centres;
}

std::vector<std::vector<std::uint32_t>> SplitStems(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, double link,
    const StemOptions& options) {
  if (!options.enabled) return clusters;
  return seg::SplitEach(clusters, [&](const std::vector<std::uint32_t>& cluster) {
    return SplitOne(points, cluster, link, options);
  });
}

}  // namespace landmarker
