// Training objects from labelled scans (SemanticKITTI, simulated drives): the clusters the
// detection front end finds, labelled by the majority of their points' semantic labels; or, as
// clean positives, the pole/tree instances cut out by the labels alone.
#include "samples_internal.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/segmentation/label_instances.h"
#include "landmarker/segmentation/segment.h"

#include <fmt/format.h>

#include <cstring>
#include <map>

namespace landmarker {
namespace fs = std::filesystem;

namespace {

struct ScanFiles {
  fs::path cloud;
  fs::path labels;
  std::string drive;  // group prefix: the folder the scan belongs to
};

// SemanticKITTI: DIR/velodyne + DIR/labels. KITTI raw (the simulator): any velodyne_points
// folder under DIR with data/ and labels/.
std::vector<ScanFiles> FindScans(const fs::path& dir) {
  std::vector<std::pair<fs::path, fs::path>> folders;  // (clouds, labels)
  if (fs::is_directory(dir / "velodyne") && fs::is_directory(dir / "labels")) {
    folders.emplace_back(dir / "velodyne", dir / "labels");
  } else if (fs::is_directory(dir / "data") && fs::is_directory(dir / "labels")) {
    folders.emplace_back(dir / "data", dir / "labels");
  } else {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (ec) break;
      if (it->is_directory() && it->path().filename() == "velodyne_points" &&
          fs::is_directory(it->path() / "data") && fs::is_directory(it->path() / "labels")) {
        folders.emplace_back(it->path() / "data", it->path() / "labels");
      }
    }
    std::sort(folders.begin(), folders.end());
  }
  std::vector<ScanFiles> scans;
  for (const auto& [clouds, labels] : folders) {
    for (const fs::path& cloud : CloudFilesIn(clouds)) {
      const fs::path label = labels / (cloud.stem().string() + ".label");
      if (!fs::is_regular_file(label)) continue;
      scans.push_back({cloud, label, clouds.parent_path().string()});
    }
  }
  return scans;
}

std::vector<std::uint32_t> ReadLabels(const fs::path& path, std::size_t expected) {
  const std::string bytes = ReadFileToString(path);
  if (bytes.size() % 4 != 0) throw InputError(path.string(), "size is not a multiple of 4 bytes");
  if (bytes.size() / 4 != expected) {
    throw InputError(path.string(), fmt::format("has {} labels but the scan has {} points",
                                                bytes.size() / 4, expected));
  }
  std::vector<std::uint32_t> labels(expected);
  std::memcpy(labels.data(), bytes.data(), bytes.size());  // little-endian, as the files are
  return labels;
}

PointCloud PointsOf(const PointCloud& scan, const std::vector<std::uint32_t>& indices) {
  PointCloud object;
  object.origin = scan.origin;
  object.points.reserve(indices.size());
  for (std::uint32_t i : indices) object.points.push_back(scan.points[i]);
  return object;
}

// An object's group: its instance id when the labels carry one, else the cell it stands in.
std::string GroupOf(const ScanFiles& scan, const PointCloud& cloud,
                    const std::vector<std::uint32_t>& indices, const Eigen::Vector3d& centroid,
                    double cell) {
  std::map<std::uint32_t, std::size_t> count;
  for (std::uint32_t i : indices) ++count[cloud.label[i] >> 16];
  std::uint32_t best = 0;
  std::size_t best_count = 0;
  for (const auto& [id, c] : count) {
    if (c > best_count) best = id, best_count = c;
  }
  if (best != 0) return fmt::format("{}:instance:{}", scan.drive, best);
  const Eigen::Vector3d world = cloud.origin + centroid;
  return CellGroup(scan.drive, world.x(), world.y(), cell);
}

bool InList(std::uint32_t semantic, const std::vector<double>& list) {
  for (double v : list) {
    if (static_cast<std::uint32_t>(v) == semantic) return true;
  }
  return false;
}

}  // namespace

std::string ClassFromInstances(const std::vector<std::uint32_t>& cluster,
                               const Eigen::Vector3d& cluster_centroid,
                               const std::vector<LabelledInstance>& instances,
                               const std::vector<int>& core_instance,
                               const std::vector<int>& core_size, const SampleOptions& options) {
  std::map<int, int> overlap;
  for (std::uint32_t i : cluster) {
    if (core_instance[i] >= 0) ++overlap[core_instance[i]];
  }
  int best = -1, best_overlap = 0;
  for (const auto& [k, n] : overlap) {
    const LabelledInstance& inst = instances[static_cast<std::size_t>(k)];
    const double share = static_cast<double>(n) / std::max(core_size[static_cast<std::size_t>(k)], 1);
    const double offset = (cluster_centroid.head<2>() - inst.position.head<2>()).norm();
    if (share >= options.min_instance_share && offset <= options.max_offset && n > best_overlap) {
      best = k;
      best_overlap = n;
    }
  }
  return best >= 0 ? instances[static_cast<std::size_t>(best)].class_name : "none";
}

std::vector<LabelledObject> LoadScanSamples(const fs::path& dir, const SampleOptions& options,
                                            const ScanClusterSource& scan_source,
                                            bool label_instances) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "expected a folder of labelled scans");
  const std::vector<ScanFiles> all = FindScans(dir);
  if (all.empty()) {
    throw InputError(dir.string(), "no labelled scans (velodyne/ + labels/, or velodyne_points/"
                                   "data/ + velodyne_points/labels/)");
  }
  std::vector<ScanFiles> scans;
  for (std::size_t i = 0; i < all.size(); i += static_cast<std::size_t>(options.scan_step)) {
    scans.push_back(all[i]);
  }
  std::vector<LabelledObject> objects;
  std::map<std::string, int> per_class;
  int ambiguous = 0, out_of_range = 0, filtered = 0;
  Progress progress("labelled scans", scans.size());
  for (const ScanFiles& scan : scans) {
    ThrowIfCancelled();
    CloudReadResult read = ReadCloudFile(scan.cloud);
    if (read.invalid_points > 0) {
      throw InputError(scan.cloud.string(), fmt::format("{} invalid points: labels cannot be "
                                                        "matched to points",
                                                        read.invalid_points));
    }
    PointCloud& cloud = read.cloud;
    cloud.label = ReadLabels(scan.labels, cloud.size());
    const double range2 = options.scan_range * options.scan_range;
    auto in_range = [&](const Eigen::Vector3d& local) {
      // The sensor is at the scan's own origin (world 0).
      const Eigen::Vector3d world = cloud.origin + local;
      return options.scan_range <= 0.0 || world.head<2>().squaredNorm() <= range2;
    };

    LabelGroundTruthOptions gt = scan_source.ground_truth;
    gt.range = 0.0;  // the scan range applies below, to the objects
    const std::vector<LabelledInstance> instances = InstancesFromLabels(cloud.points, cloud.label, gt);
    if (label_instances) {
      for (const LabelledInstance& inst : instances) {
        if (!in_range(inst.geometry.centroid)) {
          ++out_of_range;
          continue;
        }
        LabelledObject o;
        o.cloud = PointsOf(cloud, inst.indices);
        o.class_name = inst.class_name;
        o.group = GroupOf(scan, cloud, inst.indices, inst.geometry.centroid, options.group_cell);
        o.source = fmt::format("{}#{}", scan.cloud.string(), inst.class_name);
        ++per_class[o.class_name];
        objects.push_back(std::move(o));
      }
    } else {
      // Point -> instance whose pole/trunk points it is (crowns do not count for the share).
      std::vector<int> core_instance(cloud.size(), -1);
      std::vector<int> core_size(instances.size(), 0);
      for (std::size_t k = 0; k < instances.size(); ++k) {
        for (std::uint32_t i : instances[k].indices) {
          const std::uint32_t semantic = cloud.label[i] & 0xFFFFu;
          if (InList(semantic, gt.pole_labels) || InList(semantic, gt.trunk_labels)) {
            core_instance[i] = static_cast<int>(k);
            ++core_size[k];
          }
        }
      }
      const SegmentationResult seg = Segment(cloud, scan_source.segmentation);
      for (std::size_t c = 0; c < seg.clusters.size(); ++c) {
        const Cluster& cluster = seg.clusters[c];
        if (!in_range(cluster.geometry.centroid)) {
          ++out_of_range;
          continue;
        }
        const ClusterGeometry& g = cluster.geometry;
        if (g.height < scan_source.min_height || g.xy_extent > scan_source.max_xy_extent ||
            !StandsOnGround(g, scan_source.max_base_gap, scan_source.max_hidden_base_gap)) {
          ++filtered;
          continue;
        }
        std::vector<std::uint32_t> labels;
        labels.reserve(cluster.indices.size());
        for (std::uint32_t i : cluster.indices) labels.push_back(cloud.label[i]);
        const std::string class_name =
            options.label_rule == "majority"
                ? ClassFromSemanticLabels(labels, options)
                : ClassFromInstances(cluster.indices, cluster.geometry.centroid, instances,
                                     core_instance, core_size, options);
        if (class_name.empty()) {
          ++ambiguous;
          continue;
        }
        LabelledObject o;
        o.cloud = PointsOf(cloud, cluster.indices);
        o.class_name = class_name;
        o.group = GroupOf(scan, cloud, cluster.indices, cluster.geometry.centroid, options.group_cell);
        o.source = fmt::format("{}#cluster{}", scan.cloud.string(), c + 1);
        ++per_class[class_name];
        objects.push_back(std::move(o));
      }
    }
    progress.Add();
  }
  progress.Finish();
  std::string summary;
  for (const auto& [name, n] : per_class) summary += fmt::format(" {} {}", name, n);
  LogInfo("{}: {} scans -> {} objects ({} ); skipped: {} ambiguous, {} out of range, {} filtered",
          dir.string(), scans.size(), objects.size(), summary, ambiguous, out_of_range, filtered);
  return objects;
}

}  // namespace landmarker
