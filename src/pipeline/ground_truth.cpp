#include "landmarker/pipeline/ground_truth.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <fstream>

namespace landmarker {

std::vector<std::uint32_t> ReadLabelFile(const std::filesystem::path& path,
                                         std::size_t expected_count) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw InputError(path.string(), "cannot read the label file");
  if (size % 4 != 0 || size / 4 != expected_count) {
    throw InputError(path.string(), fmt::format("holds {} bytes, expected {} labels ({} bytes) for "
                                                "the cloud's points",
                                                size, expected_count, 4 * expected_count));
  }
  std::vector<std::uint32_t> words(expected_count);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(size));
  if (!in) throw InputError(path.string(), "cannot read the label file");
  return words;
}

LandmarkSet GroundTruthFromLabels(const PointCloud& cloud, const LabelGroundTruthOptions& options) {
  if (cloud.label.size() != cloud.size()) {
    throw InputError("ground truth", "the cloud has no per-point labels");
  }
  LandmarkSet set;
  set.map_offset = cloud.origin;
  for (const LabelledInstance& instance : InstancesFromLabels(cloud.points, cloud.label, options)) {
    Landmark l;
    l.id = static_cast<int>(set.landmarks.size()) + 1;
    l.class_name = instance.class_name;
    l.centroid = instance.position;
    l.base = instance.geometry.base;
    l.height = instance.geometry.height;
    l.diameter = instance.geometry.diameter;
    l.num_points = static_cast<int>(instance.indices.size());
    set.landmarks.push_back(l);
  }
  return set;
}

}  // namespace landmarker
