// landmarker gt-from-labels: ground-truth landmarks from a labelled scan (SemanticKITTI).
#include "cli.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/pipeline/ground_truth.h"

#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <sstream>

namespace landmarker::cli {
namespace {

namespace fs = std::filesystem;

int RunGroundTruth(Invocation& invocation) {
  const fs::path cloud_path = invocation.Require("--cloud");
  const fs::path output = invocation.Require("--output");
  Config& config = invocation.config();
  LabelGroundTruthOptions& options = config.ground_truth;
  if (invocation.Has("--range")) options.range = invocation.GetDouble("--range", 0.0);
  if (options.range < 0.0) throw UsageError("--range must not be negative");
  if (auto center = invocation.Get("--center")) {
    std::stringstream s(*center);
    std::string x, y;
    if (!std::getline(s, x, ',') || !std::getline(s, y)) {
      throw UsageError(fmt::format("--center needs X,Y, got '{}'", *center));
    }
    try {
      options.center = {std::stod(x), std::stod(y)};
    } catch (const std::exception&) {
      throw UsageError(fmt::format("--center needs X,Y, got '{}'", *center));
    }
  }
  if (invocation.Has("--no-crowns")) options.attach_crowns = false;

  const CloudReadResult read = ReadCloudFile(cloud_path, config.io);
  PointCloud cloud = read.cloud;
  fs::path labels_path;
  if (auto given = invocation.Get("--labels")) {
    labels_path = *given;
  } else {
    // SemanticKITTI layout: sequences/NN/velodyne/X.bin -> sequences/NN/labels/X.label.
    labels_path = cloud_path.parent_path().parent_path() / "labels" / cloud_path.filename();
    labels_path.replace_extension(".label");
  }
  if (read.invalid_points > 0) {
    throw InputError(cloud_path.string(), "has NaN/Inf points: labels can no longer be matched to points");
  }
  cloud.label = ReadLabelFile(labels_path, static_cast<std::size_t>(read.points_in_file));
  const LandmarkSet truth = GroundTruthFromLabels(cloud, options);
  WriteLandmarksJson(output, truth);
  std::map<std::string, int> counts;
  for (const auto& l : truth.landmarks) ++counts[l.class_name];
  std::string summary;
  for (const auto& [name, count] : counts) summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", count, name);
  LogInfo("{}: {} ground-truth landmarks ({}) -> {}", cloud_path.string(), truth.landmarks.size(),
          summary.empty() ? "none" : summary, output.string());
  std::printf("%zu\n", truth.landmarks.size());
  return 0;
}

const bool kRegistered = Register({
    .name = "gt-from-labels",
    .summary = "ground-truth landmarks.json from a labelled scan (SemanticKITTI labels)",
    .description =
        "Clusters the points labelled pole/traffic-sign into pole instances and the trunk points\n"
        "into tree instances (crown points above a trunk give its height), keeps instances with\n"
        "enough points (only what the scan observed) within --range of --center, and writes them\n"
        "as landmarks.json for 'landmarker eval'. Labels: uint32 per point, semantic id in the low\n"
        "16 bits; by default <seq>/labels/<name>.label for <seq>/velodyne/<name>.bin. Tune with\n"
        "the ground_truth section. Prints the number of landmarks on stdout.",
    .options = {{"--cloud", "FILE", "the labelled scan (.bin, or any cloud file) (required)"},
                {"--labels", "FILE", "its .label file (default: ../labels/<name>.label)"},
                {"--output", "FILE", "ground-truth landmarks.json to write (required)"},
                {"--range", "M", "keep instances within M of --center (default ground_truth.range)"},
                {"--center", "X,Y", "center of the range (default 0,0 = the sensor of a scan)"},
                {"--no-crowns", "", "do not attach crown points to trunks"}},
    .run = RunGroundTruth,
});

}  // namespace
}  // namespace landmarker::cli
