#include "landmarker/pipeline/run.h"

#include "landmarker/classify/forest.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/cancel.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/mapping/map_builder.h"
#include "landmarker/pipeline/detect.h"
#include "landmarker/pipeline/detect_outputs.h"
#include "landmarker/projection/label_run.h"
#include "landmarker/projection/landmark_points.h"
#include "landmarker/projection/map_index.h"
#include "landmarker/projection/scan_positions.h"
#include "landmarker/projection/top_seen.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <optional>

namespace landmarker {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Fails before minutes of mapping when the model is missing or does not fit this build.
std::optional<ForestModel> LoadModelFor(const DetectOptions& detect) {
  if (detect.method != "forest") return std::nullopt;
  const fs::path path = detect.model.empty() ? DefaultForestModelPath() : fs::path(detect.model);
  if (!fs::exists(path)) {
    throw InputError(path.string(),
                     "model file not found (set detect.model, train one with 'landmarker train', "
                     "or use detect.method rules)");
  }
  ForestModel model = LoadForestModel(path);
  LogInfo("model {}: classes {}", path.string(), fmt::join(model.class_names(), ", "));
  return model;
}

}  // namespace

DetectionOptions DetectionOptionsFromConfig(const Config& config) {
  DetectionOptions options;
  options.segmentation.outliers = config.outliers;
  options.segmentation.don = config.don;
  options.segmentation.clustering = config.clustering;
  options.segmentation.columns = config.columns;
  options.segmentation.stitching = config.stitching;
  options.segmentation.shafts = config.shafts;
  options.segmentation.stems = config.stems;
  options.segmentation.geometry = config.geometry;
  options.rules = config.rules;
  options.detect = config.detect;
  return options;
}

RunResult RunDrive(const fs::path& input, const fs::path& output, const Config& config) {
  DetectionOptions detection = DetectionOptionsFromConfig(config);
  if (const auto problems = detection.Check(); !problems.empty()) {
    throw ConfigError(fmt::format("invalid configuration: {}", fmt::join(problems, "; ")));
  }
  ProjectionOptions projection = config.projection;
  if (const auto problems = projection.Check(); !problems.empty()) {
    throw ConfigError(
        fmt::format("invalid configuration: projection.{}", fmt::join(problems, "; projection.")));
  }
  const std::optional<ForestModel> model = LoadModelFor(config.detect);

  RunResult result;
  auto stage_start = Clock::now();
  Drive drive = OpenDrive(input, config.dataset, config.poses);
  drive.lidar.read.shift_threshold = config.io.shift_threshold;
  LogInfo("{}", DescribeDrive(drive));
  // Cameras are resolved before the long stages so a wrong --cameras fails at once.
  const LabelJob job = MakeLabelJob(drive, config.labels.cameras);
  result.seconds.emplace_back("open_drive", SecondsSince(stage_start));

  // 1. Map.
  stage_start = Clock::now();
  const MapBuildResult built = BuildMap(drive, config.mapping);
  const PointCloud& map = built.map;
  if (map.empty()) throw InputError(input.string(), "the map built from this drive has no points");
  const fs::path map_dir = output / "map";
  fs::create_directories(map_dir);
  WriteCloud(map_dir / "map.pcd", map);
  WriteFileAtomic(map_dir / "map.json", MapJson(drive, built, config.mapping, "map.pcd"));
  result.map_points = map.size();
  result.scans_used = static_cast<int>(built.scans.size());
  result.seconds.emplace_back("build_map", SecondsSince(stage_start));
  LogInfo("map: {} points from {} scans in {:.1f} s", map.size(), built.scans.size(),
          built.seconds);
  ThrowIfCancelled();

  // 2. Detection.
  stage_start = Clock::now();
  const DetectionResult detected = DetectLandmarks(map, detection, model ? &*model : nullptr);
  const fs::path detect_dir = output / "detect";
  fs::create_directories(detect_dir);
  WriteDetectionOutputs(detect_dir, map, detected, drive.origin);
  result.clusters = detected.segmentation.clusters.size();
  for (const auto& l : detected.landmarks.landmarks) ++result.landmarks_per_class[l.class_name];
  result.seconds.emplace_back("detect", SecondsSince(stage_start));
  LogInfo("detect ({}): {} landmarks from {} clusters", detected.method,
          detected.landmarks.landmarks.size(), detected.segmentation.clusters.size());
  ThrowIfCancelled();

  // 3. Labelling: the landmark points are the detected clusters themselves.
  stage_start = Clock::now();
  LandmarkSet landmarks = detected.landmarks;
  landmarks.origin = drive.origin;
  const PointCloud clusters = ClusterCloud(map, detected);
  if (projection.landmark_points == "auto") projection.landmark_points = "clusters";
  const MapIndex index = BuildMapIndex(map, projection);
  LandmarkScene scene =
      BuildLandmarkScene(landmarks, map, index, &clusters, projection, ScanPositions(drive, map),
                         ScanPositionsByIndex(drive, map));
  const std::optional<LidarReach> reach = MarkTopsSeen(scene, map, drive, TopSeenMarginOf(projection));
  result.seconds.emplace_back("label_setup", SecondsSince(stage_start));
  LabelRunSummary summary = LabelDrive(job, index, scene, output, projection, config.labels);
  summary.lidar_reach = reach;
  summary.seconds.insert(summary.seconds.begin(), result.seconds.begin(), result.seconds.end());
  result.seconds = summary.seconds;
  result.frames_processed = summary.frames_processed();
  result.frames_skipped = static_cast<int>(summary.skipped.size());
  result.annotations = summary.annotations();

  // run_summary.json: the labelling summary plus what the map and detection stages did.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(RunSummaryJson(summary));
  nlohmann::ordered_json head;
  head["input"] = fs::absolute(input).lexically_normal().string();
  head["sequence"] = job.sequence;
  head["map"] = {{"file", "map/map.pcd"},
                 {"points", map.size()},
                 {"scans", built.scans.size()},
                 {"scans_skipped", built.skipped.size()},
                 {"deskewed", built.deskewed}};
  if (built.consistency) head["map"]["median_nn_m"] = built.consistency->median;
  head["detect"] = {{"method", detected.method},
                    {"clusters", detected.segmentation.clusters.size()},
                    {"landmarks", detected.landmarks.landmarks.size()},
                    {"landmarks_per_class", result.landmarks_per_class}};
  for (auto it = j.begin(); it != j.end(); ++it) head[it.key()] = it.value();
  result.summary = output / "run_summary.json";
  WriteFileAtomic(result.summary, head.dump(2) + "\n");
  return result;
}

}  // namespace landmarker
