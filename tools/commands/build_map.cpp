// landmarker build-map: accumulate a drive's scans into one point-cloud map (+ map.json).
#include "cli.h"

#include "landmarker/core/atomic_file.h"
#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/io/cloud_io.h"
#include "landmarker/mapping/map_builder.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace landmarker::cli {
namespace {

namespace fs = std::filesystem;

int RunBuildMap(Invocation& invocation) {
  const fs::path input = invocation.Require("--input");
  const fs::path output = invocation.Require("--output");
  const std::string ext = output.extension().string();
  if (ext != ".pcd" && ext != ".ply" && ext != ".bin") {
    throw UsageError(
        fmt::format("--output {}: the map must be a .pcd, .ply or .bin file", output.string()));
  }
  Config& config = invocation.config();
  if (auto frames = invocation.Get("--frames")) config.dataset.frames = *frames;
  if (auto poses = invocation.Get("--poses")) config.dataset.poses_file = *poses;
  if (auto drive_name = invocation.Get("--drive")) config.dataset.drive = *drive_name;

  Drive drive = OpenDrive(input, config.dataset, config.poses);
  drive.lidar.read.shift_threshold = config.io.shift_threshold;
  LogInfo("{}", DescribeDrive(drive));

  const MapBuildResult result = BuildMap(drive, config.mapping);
  const fs::path folder = output.has_parent_path() ? output.parent_path() : fs::path(".");
  CloudWriteOptions write;
  write.pcd_encoding = "binary";
  WriteCloud(output, result.map, write);
  const fs::path json_path = folder / (output.stem().string() + ".json");
  WriteFileAtomic(json_path, MapJson(drive, result, config.mapping, output.filename().string()));
  WriteEffectiveConfig(config, folder);

  LogInfo("map: {} points from {} scans ({} accumulated) in {:.2f} s ({:.3f} s per scan) -> {}",
          result.map.size(), result.scans.size(), result.points_accumulated, result.seconds,
          result.seconds / static_cast<double>(result.scans.size()), output.string());
  nlohmann::ordered_json summary = {
      {"map", output.string()},      {"map_json", json_path.string()}, {"frame", drive.map_frame},
      {"points", result.map.size()}, {"scans", result.scans.size()},   {"deskew", result.deskewed},
      {"seconds", result.seconds}};
  if (result.consistency) summary["median_nn_m"] = result.consistency->median;
  std::fputs((summary.dump() + "\n").c_str(), stdout);
  return 0;
}

const bool kRegistered = Register({
    .name = "build-map",
    .summary = "accumulate a drive's LiDAR scans into a map (deskewed, voxel-downsampled)",
    .description =
        "DRIVE is a KITTI raw _sync folder (or its date folder with --drive), a KITTI odometry\n"
        "sequences/NN folder, or a rig.yaml (see calib/README.md). Scans are cropped (ego box,\n"
        "mapping.max_range), motion-compensated per point when the drive times its points\n"
        "(mapping.deskew), moved into the map frame (KITTI raw: ENU at the first OXTS fix used;\n"
        "odometry: the first scan's LiDAR frame) and voxel-downsampled (mapping.voxel_size,\n"
        "centroid per voxel). Points keep intensity and the frame number of their scan (field\n"
        "'source'). Next to the map: <name>.json (frame, geodetic origin, scans used, point "
        "count,\n"
        "skipped frames, cross-scan consistency) and config.yaml.",
    .options = {{"--input", "DRIVE", "the drive to map (required)"},
                {"--output", "FILE", "map file: .pcd, .ply or .bin (required)"},
                {"--frames", "A:B[:S]", "frames A..B inclusive, every S-th (default: all)"},
                {"--drive", "NNNN", "KITTI raw drive when --input is a date folder"},
                {"--poses", "FILE", "KITTI odometry poses file (3x4 per line)"}},
    .run = RunBuildMap,
});

}  // namespace
}  // namespace landmarker::cli
