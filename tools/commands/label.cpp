// landmarker label: project map landmarks into every camera image of a drive and write COCO
// (per camera), YOLO labels, overlays and a run summary.
#include "cli.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/dataset/frame_range.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/io/landmarks_json.h"
#include "landmarker/mapping/map_builder.h"
#include "landmarker/pipeline/detect_outputs.h"
#include "landmarker/projection/label_run.h"
#include "landmarker/projection/landmark_points.h"
#include "landmarker/projection/map_index.h"
#include "landmarker/projection/scan_positions.h"
#include "landmarker/projection/top_seen.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>

namespace landmarker::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The map.json build-map writes beside a map (same rule as ReadMapOrigin).
fs::path MapJsonOf(const fs::path& map) {
  fs::path meta = map;
  meta.replace_extension(".json");
  if (!fs::exists(meta)) meta = map.parent_path() / "map.json";
  return meta;
}

int RunLabel(Invocation& invocation) {
  const fs::path input = invocation.Require("--input");
  const fs::path landmarks_path = invocation.Require("--landmarks");
  const fs::path output = invocation.Require("--output");
  Config& config = invocation.config();
  if (auto v = invocation.Get("--mask-method")) {
    if (*v != "hull" && *v != "points") throw UsageError("--mask-method must be hull or points, got '" + *v + "'");
    config.projection.mask_method = *v;
  }
  if (auto v = invocation.Get("--mask-format")) {
    if (*v != "polygon" && *v != "rle") throw UsageError("--mask-format must be polygon or rle, got '" + *v + "'");
    config.labels.mask_format = *v;
  }
  if (invocation.Has("--yolo")) config.labels.yolo = true;
  if (invocation.Has("--overlay-points")) config.labels.overlay_points = true;
  if (invocation.Has("--no-overlays")) config.labels.overlays = false;
  if (auto v = invocation.Get("--cameras")) config.labels.cameras = SplitCommaList(*v);
  if (auto v = invocation.Get("--frames")) {
    ParseFrameRange(*v, "--frames");  // a usage error before any work
    config.dataset.frames = *v;
  }
  if (auto v = invocation.Get("--drive")) config.dataset.drive = *v;
  if (const auto problems = config.projection.Check(); !problems.empty()) {
    throw ConfigError(fmt::format("invalid configuration: projection.{}", fmt::join(problems, "; projection.")));
  }
  std::vector<std::pair<std::string, double>> seconds;

  // Inputs: landmarks, the drive, the map (given, beside the landmarks, or built).
  auto start = Clock::now();
  const LandmarkSet landmarks = ReadLandmarksJson(landmarks_path);
  if (landmarks.landmarks.empty()) LogWarn("{}: no landmarks: the outputs will have no annotations", landmarks_path.string());
  fs::path map_path;
  if (auto v = invocation.Get("--map")) {
    map_path = *v;
  } else if (fs::exists(landmarks_path.parent_path() / "map.pcd")) {
    map_path = landmarks_path.parent_path() / "map.pcd";
  }
  std::optional<GeoPoint> map_origin;
  if (!map_path.empty()) map_origin = ReadMapOrigin(map_path);
  // A georeferenced drive's map frame is the ENU plane at its first usable fix, which moves with
  // --frames: put the camera poses in the frame of the map, or of the landmarks when the map
  // is built here or has no origin of its own (a map without its map.json), unless
  // poses.origin fixes it.
  const std::optional<GeoPoint> frame_origin = map_origin ? map_origin : landmarks.origin;
  if (frame_origin && config.poses.origin.empty()) {
    config.poses.origin = {frame_origin->latitude, frame_origin->longitude, frame_origin->altitude};
  }
  const bool origin_guessed = !frame_origin && config.poses.origin.empty();
  Drive drive = OpenDrive(input, config.dataset, config.poses);
  // Without --frames the guess is as much a guess: a map from build-map --frames A:B starts at
  // frame A's fix, not at the drive's first.
  if (origin_guessed && drive.origin && !map_path.empty()) {
    const std::string first_fix = config.dataset.frames.empty()
                                      ? std::string("the drive's first fix")
                                      : "the first fix of --frames " + config.dataset.frames;
    LogWarn("neither {} nor {} has a geodetic origin: the map frame is taken to start at {} (as "
            "build-map does); set poses.origin if the map was built from other frames",
            landmarks_path.string(), map_path.string(), first_fix);
  }
  drive.lidar.read.shift_threshold = config.io.shift_threshold;
  LogInfo("{}", DescribeDrive(drive));
  PointCloud map;
  std::string map_name;
  if (!map_path.empty()) {
    map = ReadCloud(map_path, config.io);
    if (map.empty()) throw InputError(map_path.string(), "the map has no (valid) points");
    map_name = fs::exists(MapJsonOf(map_path)) ? MapJsonOf(map_path).string() : map_path.string();
    LogInfo("map {}: {} points", map_path.string(), map.size());
  } else {
    LogInfo("no --map and no map.pcd beside {}: building the map from the drive", landmarks_path.string());
    map = BuildMap(drive, config.mapping).map;
    map_origin = drive.origin;
    map_name = "the map built from " + drive.source.string();
  }
  CheckSameMapFrame(landmarks_path.string(), landmarks.origin, map_name, map_origin);
  std::optional<PointCloud> clusters;
  const fs::path clusters_path = landmarks_path.parent_path() / "clusters.pcd";
  if (fs::exists(clusters_path) &&
      (config.projection.landmark_points == "auto" || config.projection.landmark_points == "clusters")) {
    clusters = ReadCloud(clusters_path, config.io);
    LogInfo("landmark points from {}", clusters_path.string());
  }
  seconds.emplace_back("inputs", SecondsSince(start));

  start = Clock::now();
  const MapIndex index = BuildMapIndex(map, config.projection);
  seconds.emplace_back("map_index", SecondsSince(start));
  start = Clock::now();
  // A given map may hold scans outside --frames (built from the whole drive): their positions
  // set the growth steps too, so a frame range is labelled as in a run over all frames.
  std::optional<Drive> whole;
  if (!map_path.empty() && !config.dataset.frames.empty()) {
    whole = OpenWholeDrive(input, drive, config.dataset, config.poses);
  }
  const Drive& scanned = whole ? *whole : drive;
  LandmarkScene scene =
      BuildLandmarkScene(landmarks, map, index, clusters ? &*clusters : nullptr, config.projection,
                         ScanPositions(scanned, map), ScanPositionsByIndex(scanned, map));
  const std::optional<LidarReach> reach = MarkTopsSeen(scene, map, scanned, TopSeenMarginOf(config.projection));
  seconds.emplace_back("landmark_points", SecondsSince(start));
  LogInfo("map index: {} points in {} cells, median footprint {:.3f} m; {} landmarks ({} points)",
          index.size(), index.cells.size(), index.median_footprint, scene.landmarks.size(), scene.source);

  const LabelJob job = MakeLabelJob(drive, config.labels.cameras);
  if (std::error_code ec; !fs::create_directories(output, ec) && ec) {
    throw IoError(output.string(), "cannot create folder: " + ec.message());
  }
  LabelRunSummary summary = LabelDrive(job, index, scene, output, config.projection, config.labels);
  summary.seconds.insert(summary.seconds.begin(), seconds.begin(), seconds.end());
  summary.lidar_reach = reach;
  WriteRunSummary(output, summary);
  WriteEffectiveConfig(config, output);
  for (const auto& line : SummarizeSkipped(summary.skipped)) LogInfo("skipped: {}", line);

  nlohmann::ordered_json out = {{"output", output.string()},
                                {"frames_processed", summary.frames_processed()},
                                {"frames_skipped", summary.skipped.size()},
                                {"annotations", summary.annotations()},
                                {"run_summary", (output / "run_summary.json").string()}};
  std::fputs((out.dump() + "\n").c_str(), stdout);
  return 0;
}

const bool kRegistered = Register({
    .name = "label",
    .summary = "project map landmarks into the camera images: COCO, YOLO, overlays",
    .description =
        "For every image of the selected cameras with a pose at its exposure time, renders a depth\n"
        "buffer of the whole map, keeps the visible part of each landmark and writes its mask\n"
        "(COCO polygons or RLE), box, distance and visibility. The map is --map, else map.pcd beside\n"
        "the landmarks file, else built from the drive; landmark points come from clusters.pcd\n"
        "beside the landmarks (detect's output), else from the map (see projection.landmark_points).\n"
        "Outputs in DIR: coco/<camera>.json (file_name relative to the drive folder),\n"
        "overlays/<camera>/*.png, yolo/ (with --yolo), run_summary.json, config.yaml.\n"
        "Images whose size differs from the calibration stop the run (dataset.check_image_size;\n"
        "with the check off they are skipped and listed). Options: config sections 'projection'\n"
        "and 'labels'.",
    .options = {{"--input", "DRIVE", "the drive (KITTI raw/odometry folder or rig.yaml) (required)"},
                {"--landmarks", "FILE", "landmarks.json from detect or ground truth (required)"},
                {"--output", "DIR", "output folder (required)"},
                {"--map", "FILE", "the map the landmarks were found in (default: map.pcd beside them)"},
                {"--cameras", "A,B", "camera streams to label (default: all; labels.cameras)"},
                {"--frames", "A:B[:S]", "frames A..B inclusive, every S-th (default: all)"},
                {"--drive", "NNNN", "KITTI raw drive when --input is a date folder"},
                {"--mask-method", "M", "hull or points (projection.mask_method)"},
                {"--mask-format", "F", "polygon or rle (labels.mask_format)"},
                {"--yolo", "", "also write Ultralytics YOLO segmentation labels"},
                {"--overlay-points", "", "overlays also show the projected map by depth"},
                {"--no-overlays", "", "do not write overlay images"}},
    .run = RunLabel,
});

}  // namespace
}  // namespace landmarker::cli
