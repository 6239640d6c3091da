#pragma once
// Ground-truth landmarks from a labelled scan (a SemanticKITTI .bin + .label pair): the label
// file reader and the conversion of label instances (segmentation/label_instances.h) into a
// landmarks.json set that `eval` takes as ground truth.

#include "landmarker/core/point_cloud.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/segmentation/label_instances.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace landmarker {

/// The uint32 words of a SemanticKITTI .label file; throws InputError when it cannot be read or
/// does not hold exactly `expected_count` words.
std::vector<std::uint32_t> ReadLabelFile(const std::filesystem::path& path,
                                         std::size_t expected_count);

/// Landmarks (ids 1.., class, centroid = the pole/trunk points' centroid, base, height,
/// diameter, num_points) of the labelled instances of `cloud` (which needs its label channel).
LandmarkSet GroundTruthFromLabels(const PointCloud& cloud, const LabelGroundTruthOptions& options);

}  // namespace landmarker
