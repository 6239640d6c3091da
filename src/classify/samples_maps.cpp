// Training objects from an accumulated map with ground-truth landmark positions (a simulated
// drive after build-map): the candidate clusters `detect` would classify on that map, labelled
// the way `eval` scores them. A forest trained only on single scans meets a different object on
// a map (denser, seen from many sides, merged with its neighbours), so maps are samples too.
#include "samples_internal.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/segmentation/segment.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <tuple>

namespace landmarker {
namespace fs = std::filesystem;

std::vector<std::string> LabelClustersByPositions(const std::vector<Eigen::Vector2d>& clusters,
                                                  const std::vector<Eigen::Vector2d>& truth,
                                                  const std::vector<std::string>& truth_classes,
                                                  double max_distance) {
  // Greedy one-to-one matching, closest pair first (eval's rule; ties by index).
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const double d = (clusters[c] - truth[t]).norm();
      if (d <= max_distance) pairs.emplace_back(d, c, t);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::string> labels(clusters.size(), "none");
  std::vector<char> cluster_used(clusters.size(), 0), truth_used(truth.size(), 0);
  for (const auto& [d, c, t] : pairs) {
    if (cluster_used[c] || truth_used[t]) continue;
    cluster_used[c] = truth_used[t] = 1;
    labels[c] = truth_classes[t];
  }
  return labels;
}

fs::path MapGroundTruthPath(const fs::path& map_file) {
  return map_file.parent_path() / "ground_truth" / "landmarks.json";
}

std::vector<LabelledObject> LoadMapSamples(const fs::path& map_file, const SampleOptions& options,
                                           const ScanClusterSource& source) {
  if (!fs::is_regular_file(map_file)) {
    throw InputError(map_file.string(), "expected a map file (with ground_truth/landmarks.json beside it)");
  }
  const fs::path truth_path = MapGroundTruthPath(map_file);
  if (!fs::is_regular_file(truth_path)) {
    throw InputError(truth_path.string(), "not found: a map sample needs its ground truth there");
  }
  const LandmarkSet truth = ReadLandmarksJson(truth_path);
  CloudReadResult read = ReadCloudFile(map_file);
  const PointCloud& map = read.cloud;
  if (map.empty()) throw InputError(map_file.string(), "the map has no (valid) points");

  std::vector<Eigen::Vector2d> truth_xy;
  std::vector<std::string> truth_classes;
  for (const Landmark& l : truth.landmarks) {
    truth_xy.push_back((truth.map_offset + l.centroid).head<2>());
    truth_classes.push_back(l.class_name);
  }

  const SegmentationResult seg = Segment(map, source.segmentation);
  std::vector<std::size_t> candidates;
  std::vector<Eigen::Vector2d> candidate_xy;
  for (std::size_t c = 0; c < seg.clusters.size(); ++c) {
    const ClusterGeometry& g = seg.clusters[c].geometry;
    if (g.height < source.min_height || g.xy_extent > source.max_xy_extent ||
        !StandsOnGround(g, source.max_base_gap, source.max_hidden_base_gap)) {
      continue;
    }
    candidates.push_back(c);
    candidate_xy.push_back((map.origin + g.centroid).head<2>());
  }
  const std::vector<std::string> labels =
      LabelClustersByPositions(candidate_xy, truth_xy, truth_classes, options.max_offset);

  std::vector<LabelledObject> objects;
  std::map<std::string, int> per_class;
  const std::string prefix = map_file.string();
  int ignored = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    // A person labelling a real scan marks what they could not check (outside the camera's
    // view, unsure) as "ignore": left out rather than taught as none.
    if (labels[k] == kIgnoreClass) {
      ++ignored;
      continue;
    }
    const Cluster& cluster = seg.clusters[candidates[k]];
    LabelledObject o;
    o.cloud.origin = map.origin;
    o.cloud.points.reserve(cluster.indices.size());
    for (std::uint32_t i : cluster.indices) o.cloud.points.push_back(map.points[i]);
    o.class_name = labels[k];
    o.group = CellGroup(prefix, candidate_xy[k].x(), candidate_xy[k].y(), options.group_cell);
    o.source = fmt::format("{}#cluster{}", prefix, candidates[k] + 1);
    ++per_class[o.class_name];
    objects.push_back(std::move(o));
  }
  std::string summary;
  for (const auto& [name, n] : per_class) summary += fmt::format(" {} {}", name, n);
  LogInfo("{}: {} clusters, {} candidates -> objects ({} ), {} ignored, {} ground-truth landmarks",
          map_file.string(), seg.clusters.size(), objects.size(), summary, ignored,
          truth.landmarks.size());
  return objects;
}

}  // namespace landmarker
