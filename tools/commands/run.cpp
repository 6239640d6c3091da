// landmarker run: one drive end to end (build-map -> detect -> label) into one folder.
#include "cli.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/core/staged_directory.h"
#include "landmarker/dataset/frame_range.h"
#include "landmarker/pipeline/run.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

namespace landmarker::cli {
namespace {

namespace fs = std::filesystem;

int RunRun(Invocation& invocation) {
  const fs::path input = invocation.Require("--input");
  // Checked first: an existing non-empty folder is refused before any work.
  StagedDirectory output(invocation.Require("--output"), invocation.Has("--overwrite"));
  Config& config = invocation.config();
  if (auto v = invocation.Get("--frames")) {
    ParseFrameRange(*v, "--frames");  // a usage error before any work
    config.dataset.frames = *v;
  }
  if (auto v = invocation.Get("--drive")) config.dataset.drive = *v;
  if (auto v = invocation.Get("--poses")) config.dataset.poses_file = *v;
  if (auto v = invocation.Get("--method")) {
    if (*v != "rules" && *v != "forest") {
      throw UsageError(fmt::format("--method must be rules or forest, got '{}'", *v));
    }
    config.detect.method = *v;
  }
  if (auto v = invocation.Get("--model")) config.detect.model = *v;
  if (auto v = invocation.Get("--cameras")) config.labels.cameras = SplitCommaList(*v);
  if (auto v = invocation.Get("--mask-format")) {
    if (*v != "polygon" && *v != "rle") {
      throw UsageError(fmt::format("--mask-format must be polygon or rle, got '{}'", *v));
    }
    config.labels.mask_format = *v;
  }
  if (invocation.Has("--yolo")) config.labels.yolo = true;
  if (invocation.Has("--overlay-points")) config.labels.overlay_points = true;
  if (invocation.Has("--no-overlays")) config.labels.overlays = false;

  RunResult result = RunDrive(input, output.path(), config);
  WriteEffectiveConfig(config, output.path());
  output.Commit();
  result.summary = output.target() / result.summary.filename();

  double total = 0.0;
  for (const auto& [stage, seconds] : result.seconds) total += seconds;
  LogInfo("{}: {} map points, {} landmarks, {} annotations in {} frames ({} skipped), {:.1f} s",
          output.target().string(), result.map_points, [&] {
            int n = 0;
            for (const auto& [name, count] : result.landmarks_per_class) n += count;
            return n;
          }(),
          result.annotations, result.frames_processed, result.frames_skipped, total);
  nlohmann::ordered_json out = {{"output", output.target().string()},
                                {"map_points", result.map_points},
                                {"clusters", result.clusters},
                                {"landmarks_per_class", result.landmarks_per_class},
                                {"frames_processed", result.frames_processed},
                                {"frames_skipped", result.frames_skipped},
                                {"annotations", result.annotations},
                                {"seconds", total},
                                {"run_summary", result.summary.string()}};
  std::fputs((out.dump() + "\n").c_str(), stdout);
  return 0;
}

const bool kRegistered = Register({
    .name = "run",
    .summary = "one drive end to end: build-map -> detect -> label (COCO, overlays)",
    .description =
        "Builds the map of DRIVE, detects the landmarks on it and labels them in every camera\n"
        "image, into one folder DIR:\n"
        "  map/map.pcd, map/map.json        the map (as build-map)\n"
        "  detect/                          landmarks.json, .geojson, clusters.pcd, clusters.csv\n"
        "  coco/<camera>.json               COCO instance segmentation per camera (file_name\n"
        "                                   relative to the drive folder: info.image_root)\n"
        "  overlays/<camera>/<frame>.png    images with masks, boxes, class, id and distance\n"
        "  yolo/                            with --yolo\n"
        "  run_summary.json, config.yaml    what happened (stages, seconds, skipped frames)\n"
        "DRIVE is anything build-map reads (KITTI raw, KITTI odometry, rig.yaml); all sections\n"
        "of the configuration apply (see print-config). DIR appears only when the run is\n"
        "complete: a failed or interrupted run leaves nothing behind.",
    .options = {{"--input", "DRIVE", "the drive (KITTI raw/odometry folder or rig.yaml) (required)"},
                {"--output", "DIR", "output folder; must not exist or be empty (required)"},
                {"--overwrite", "", "replace DIR if it exists"},
                {"--frames", "A:B[:S]", "frames A..B inclusive, every S-th (default: all)"},
                {"--drive", "NNNN", "KITTI raw drive when --input is a date folder"},
                {"--poses", "FILE", "KITTI odometry poses file (3x4 per line)"},
                {"--method", "rules|forest", "detector (default: detect.method = forest)"},
                {"--model", "FILE", "forest model (default: the shipped config/models model)"},
                {"--cameras", "A,B", "camera streams to label (default: all)"},
                {"--mask-format", "F", "polygon or rle (labels.mask_format)"},
                {"--yolo", "", "also write Ultralytics YOLO segmentation labels"},
                {"--overlay-points", "", "overlays also show the projected map by depth"},
                {"--no-overlays", "", "do not write overlay images"}},
    .run = RunRun,
});

}  // namespace
}  // namespace landmarker::cli
