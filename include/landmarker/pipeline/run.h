#pragma once
// One drive end to end (`landmarker run`): build the map, detect the landmarks on it, label
// them in every camera image. Everything lands in one output folder:
//   map/map.pcd, map/map.json     the accumulated map and its description (build-map)
//   detect/                       landmarks.json, landmarks.geojson, clusters.pcd/.csv (detect)
//   coco/<camera>.json, overlays/<camera>/*.png, yolo/   the labels (label)
//   run_summary.json              frames processed/skipped, annotations per class, the map and
//                                 detection figures and the seconds of every stage
// The caller writes the effective config.yaml. Each file is written atomically; callers that
// need the whole folder to appear at once (batch) run into a temporary folder and rename it.

#include "landmarker/config/config.h"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace landmarker {

struct RunResult {
  std::size_t map_points = 0;
  int scans_used = 0;
  std::size_t clusters = 0;
  std::map<std::string, int> landmarks_per_class;
  int frames_processed = 0;
  int frames_skipped = 0;
  int annotations = 0;
  std::vector<std::pair<std::string, double>> seconds;  ///< per stage, in order [s]
  std::filesystem::path summary;                         ///< run_summary.json
};

/// Runs build-map -> detect -> label on the drive at `input` (anything OpenDrive reads) with the
/// sections of `config` (detect.method forest needs a model: detect.model or the shipped one).
/// Throws InputError/ConfigError for bad input or settings, IoError when writing fails,
/// Error(kRuntime) when cancelled.
RunResult RunDrive(const std::filesystem::path& input, const std::filesystem::path& output,
                   const Config& config);

/// The detection options of a configuration (its outliers ... detect sections).
DetectionOptions DetectionOptionsFromConfig(const Config& config);

}  // namespace landmarker
