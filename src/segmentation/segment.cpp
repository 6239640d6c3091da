#include "landmarker/segmentation/segment.h"

#include "landmarker/core/log.h"

#include <chrono>
#include <limits>

namespace landmarker {
namespace {

class Stopwatch {
 public:
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// Maps positions of a subset back to the indices of the set it was taken from.
std::vector<std::uint32_t> Compose(const std::vector<std::uint32_t>& outer,
                                   const std::vector<std::uint32_t>& positions) {
  std::vector<std::uint32_t> out(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) out[i] = outer[positions[i]];
  return out;
}

}  // namespace

SegmentationResult Segment(const PointCloud& map, const SegmentationOptions& options) {
  SegmentationResult result;
  result.don_magnitude.assign(map.size(), 0.0f);
  Stopwatch clock;
  auto report = [&](const char* name, double seconds, std::size_t in, std::size_t out) {
    result.stages.push_back({name, seconds, in, out});
    LogInfo("{}: {} -> {} in {:.2f} s", name, in, out, seconds);
  };

  // Finite points only; `valid[i]` is the map index of the i-th of them.
  std::vector<std::uint32_t> valid;
  valid.reserve(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (map.points[i].allFinite()) valid.push_back(static_cast<std::uint32_t>(i));
  }
  result.invalid_points = map.size() - valid.size();
  if (result.invalid_points > 0) LogWarn("{} map points are NaN/Inf and are ignored", result.invalid_points);
  if (valid.empty()) return result;
  std::vector<Eigen::Vector3f> points(valid.size());
  for (std::size_t i = 0; i < valid.size(); ++i) points[i] = map.points[valid[i]];

  const OutlierResult outliers = RemoveOutliers(points, options.outliers);
  report("outliers", clock.Lap(), points.size(), outliers.kept.size());
  // From here on, positions refer to the inliers.
  const std::vector<std::uint32_t> inlier_index = Compose(valid, outliers.kept);
  std::vector<Eigen::Vector3f> inliers(outliers.kept.size());
  for (std::size_t i = 0; i < inliers.size(); ++i) inliers[i] = points[outliers.kept[i]];
  points.clear();
  points.shrink_to_fit();

  const DonResult don = ComputeDon(inliers, options.don);
  clock.Lap();
  result.stages.push_back({"normals_small", don.seconds_small, inliers.size(), inliers.size()});
  result.stages.push_back({"normals_large", don.seconds_large, inliers.size(), inliers.size()});
  LogInfo("don: normals r={} m in {:.2f} s, r={} m in {:.2f} s; {} of {} points kept ({} above "
          "{}, {} on vertical lines)",
          options.don.radius_small, don.seconds_small, options.don.radius_large,
          don.seconds_large, don.kept.size(), inliers.size(), don.kept.size() - don.kept_as_line,
          options.don.threshold, don.kept_as_line);
  for (std::size_t i = 0; i < inliers.size(); ++i) result.don_magnitude[inlier_index[i]] = don.magnitude[i];

  // With stitching, small fragments survive clustering and the size limits apply afterwards.
  ClusteringOptions clustering = options.clustering;
  if (options.stitching.enabled) {
    clustering.min_points = std::min(options.stitching.min_fragment_points, clustering.min_points);
    clustering.max_points = std::numeric_limits<int>::max();
  }
  auto clusters = EuclideanClusters(inliers, don.kept, clustering);
  report("clustering", clock.Lap(), don.kept.size(), clusters.size());
  if (options.columns.enabled) {
    const std::size_t before = clusters.size();
    clusters = SplitColumns(inliers, clusters, options.clustering.tolerance, options.columns);
    report("columns", clock.Lap(), before, clusters.size());
  }
  if (options.stitching.enabled) {
    const std::size_t before = clusters.size();
    clusters = StitchClusters(inliers, clusters, options.stitching);
    report("stitching", clock.Lap(), before, clusters.size());
  }
  if (options.shafts.enabled) {
    const std::size_t before = clusters.size();
    clusters = ContinueShafts(inliers, clusters, options.clustering.tolerance, options.shafts);
    report("shafts", clock.Lap(), before, clusters.size());
  }
  if (options.stems.enabled) {
    const std::size_t before = clusters.size();
    clusters = SplitStems(inliers, clusters, options.clustering.tolerance, options.stems);
    report("stems", clock.Lap(), before, clusters.size());
  }
  // Size limits apply to the final clusters (stitching let small fragments through).
  std::erase_if(clusters, [&](const auto& c) {
    const auto size = static_cast<std::int64_t>(c.size());
    return size < options.clustering.min_points || size > options.clustering.max_points;
  });

  // The local ground comes from every finite point, not only the inliers: outlier removal drops
  // the sparse ground far from the sensor, and the ring around a far tree then holds only its
  // low branches, which lifted its ground (and shortened it) by 1.3 m on a simulated drive.
  const MapContext context(map.points, valid, options.geometry);
  result.clusters.resize(clusters.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t c = 0; c < static_cast<std::int64_t>(clusters.size()); ++c) {
    const auto k = static_cast<std::size_t>(c);
    result.clusters[k].geometry =
        ComputeClusterGeometry(inliers, clusters[k], context, options.geometry);
    result.clusters[k].indices = Compose(inlier_index, clusters[k]);
  }
  report("geometry", clock.Lap(), clusters.size(), clusters.size());
  return result;
}

}  // namespace landmarker
