// landmarker simulate: writes a synthetic drive in KITTI raw layout with exact ground truth.
#include "cli.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "landmarker/sim/simulate.h"
#include "landmarker/core/staged_directory.h"

#include <fmt/format.h>

#include <cstdio>

namespace landmarker::cli {
namespace {

int RunSimulate(Invocation& invocation) {
  Config& config = invocation.config();
  sim::SimOptions& options = config.sim;
  if (invocation.Has("--seed")) {
    const long long seed = invocation.GetInt("--seed", 0);
    if (seed < 0) throw UsageError(fmt::format("--seed must be >= 0, got {}", seed));
    options.seed = seed;
  }
  if (invocation.Has("--frames")) {
    const long long frames = invocation.GetInt("--frames", 0);
    if (frames < 1 || frames > 100000) {
      throw UsageError(fmt::format("--frames must be in [1, 100000], got {}", frames));
    }
    options.frames = static_cast<int>(frames);
  }
  if (auto scene = invocation.Get("--scene")) options.scene = *scene;
  sim::SceneOptions scene = sim::ResolveScene(options);
  if (invocation.Has("--print-scene")) {
    std::fputs(sim::SceneOptionsToYaml(scene, /*comments=*/true).c_str(), stdout);
    return 0;
  }

  StagedDirectory output(invocation.Require("--output"), invocation.Has("--overwrite"));
  WriteEffectiveConfig(config, output.path());
  const sim::SimSummary summary = sim::SimulateDrive(options, scene, output.path());
  output.Commit();

  const auto drive = output.target() / summary.drive_folder.lexically_relative(output.path());
  LogInfo("simulate: {} frames in {:.1f} s (scene {:.1f}, lidar {:.1f}, cameras {:.1f}, "
          "masks {:.1f}, encode+write {:.1f})",
          summary.frames, summary.times.total, summary.times.scene, summary.times.lidar,
          summary.times.cameras, summary.times.annotations, summary.times.encode_write);
  std::printf("drive: %s\n", drive.string().c_str());
  std::printf("ground_truth: %s\n", (output.target() / "ground_truth").string().c_str());
  std::printf("frames: %d\n", summary.frames);
  std::printf("lidar_points: %zu\n", summary.lidar_points);
  std::printf("landmarks: %d (%d observed)\n", summary.landmarks, summary.landmarks_observed);
  std::printf("annotations: %d\n", summary.annotations);
  return 0;
}

const bool kRegistered = Register({
    .name = "simulate",
    .summary = "write a synthetic drive (KITTI raw layout) with exact ground truth",
    .description =
        "Generates a street from a scene file (default: the built-in street, see\n"
        "datasets/street_default.yaml) and drives through it, recording an HDL-64E-like LiDAR\n"
        "(moving during the sweep), the colour cameras image_02/03, OXTS and KITTI's calibration.\n"
        "Ground truth in DIR/ground_truth: landmarks.json (map frame = ENU at the first OXTS fix),\n"
        "objects.json (exact primitives), per-point labels (velodyne_points/labels), instance\n"
        "masks and COCO files. The same seed and scene give byte-identical output. The folder\n"
        "appears only when complete. Options: config section 'sim'.",
    .options = {{"--output", "DIR", "output folder (must not exist or be empty)"},
                {"--seed", "N", "layout and noise seed (sim.seed)"},
                {"--frames", "N", "frames to record (sim.frames)"},
                {"--scene", "FILE", "scene file (YAML; sim.scene)"},
                {"--overwrite", "", "replace DIR if it exists"},
                {"--print-scene", "", "print the effective scene file (YAML) and exit"}},
    .run = RunSimulate,
});

}  // namespace
}  // namespace landmarker::cli
