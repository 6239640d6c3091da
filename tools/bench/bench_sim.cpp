// bench_sim: time of a simulated drive per stage and the ray-casting rate.
// usage: bench_sim [FRAMES=100] [OUTPUT_DIR=/tmp/landmarker_bench_sim]
// Writes a full default drive (two colour cameras, 4000-step LiDAR) and prints seconds per
// stage, rays per second and the output size. The folder is removed afterwards.
#include "landmarker/core/log.h"
#include "landmarker/core/progress.h"
#include "landmarker/sim/scene.h"
#include "landmarker/sim/simulate.h"

#include <fmt/format.h>
#include <omp.h>

#include <cstdlib>
#include <filesystem>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace landmarker;
  const int frames = argc > 1 ? std::atoi(argv[1]) : 100;
  const fs::path out = argc > 2 ? fs::path(argv[2]) : fs::temp_directory_path() / "landmarker_bench_sim";
  SetLogLevel(LogLevel::kWarn);
  SetProgressMode(ProgressMode::kNone);
  fs::remove_all(out);

  sim::SimOptions options;
  options.frames = frames;
  const sim::SceneOptions scene = sim::ResolveScene(options);
  const sim::SimSummary s = sim::SimulateDrive(options, scene, out);

  std::uintmax_t bytes = 0;
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.is_regular_file()) bytes += e.file_size(), ++files;
  }
  fmt::print("bench_sim: {} frames, {} threads, {}x{} cameras x2, {} LiDAR steps\n", s.frames,
             omp_get_max_threads(), static_cast<int>(1242 * options.cameras.scale),
             static_cast<int>(375 * options.cameras.scale), options.lidar.azimuth_steps);
  fmt::print("  scene + BVH     {:8.2f} s\n", s.times.scene);
  fmt::print("  lidar           {:8.2f} s  {:6.2f} Mrays/s  ({} beams, {} points, {:.0f} points/scan)\n",
             s.times.lidar, s.lidar_beams / s.times.lidar * 1e-6, s.lidar_beams, s.lidar_points,
             static_cast<double>(s.lidar_points) / s.frames);
  fmt::print("  cameras         {:8.2f} s  {:6.2f} Mrays/s  ({} primary rays)\n", s.times.cameras,
             s.camera_rays / s.times.cameras * 1e-6, s.camera_rays);
  fmt::print("  COCO masks      {:8.2f} s  ({} annotations)\n", s.times.annotations, s.annotations);
  fmt::print("  encode + write  {:8.2f} s\n", s.times.encode_write);
  fmt::print("  total           {:8.2f} s  ({:.2f} s per frame)\n", s.times.total, s.times.total / s.frames);
  fmt::print("  output          {:8.1f} MB in {} files\n", bytes / 1e6, files);
  fmt::print("  landmarks       {} in the scene, {} observed\n", s.landmarks, s.landmarks_observed);
  fs::remove_all(out);
  return 0;
}
